#pragma once
/// @file
/// What `aerocosim plan throw --out DIR` writes: DIR/plan.json (solver status and figures),
/// DIR/trajectory.json (the flat-output spline to follow, controller/pvtol_arm/flat_output_plan.h) and
/// DIR/trajectory.csv (the planned states and inputs every millisecond). Text only; the tool
/// writes the files.

#include <ostream>
#include <string>

#include "controller/pvtol_arm/flat_output_plan.h"
#include "vehicles/pvtol_arm/planner/throw_planner.h"

namespace aerocosim::pvtol_arm {

FlatOutputPlan throwFlatOutputPlan(const ThrowSpec& spec, const ThrowPlan& plan);
/// plan.json: status, iterations, solve_time_s, max_violation, distance_m, distance_past_ee_m, ...,
/// and the problem solved (with `warm_start`, the trajectory.json IPOPT started from, null: from rest).
std::string throwPlanJson(const ThrowSpec& spec, const ThrowPlan& plan, const std::string& warm_start = "");
/// Every `spacing_s` from 0 to the end (t_L twice: holding, then released).
void writeThrowTrajectoryCsv(const ThrowSpec& spec, const ThrowPlan& plan, double spacing_s, std::ostream& out);

}  // namespace aerocosim::pvtol_arm
