#pragma once
/// @file
/// `aerocosim plan throw`: the optimal throw of the PVTOL paper, Sec. VIII-D, planned through
/// flatness with IPOPT (vehicles/pvtol_arm/planner/), written to a directory.

#include <string>

namespace aerocosim::pvtol_arm {

struct PlanThrowOptions {
  std::string plant_case = "RC";  ///< RC or EC
  double ke = 8.0;                ///< [Nm/rad] EC's spring
  double release_s = 1.0;         ///< t_L
  double end_s = 2.0;             ///< the plan's end (at rest); not used with horizon "release"
  std::string horizon = "rest";   ///< rest (ours: to rest at end_s) or release (the paper's: ends at t_L)
  double object_mass_kg = 0.1;
  bool hold_altitude = false;
  double segment_s = 0.1;
  double grid_s = 0.01;
  int max_iterations = 3000;      ///< IPOPT's, per solve
  std::string hessian = "exact";  ///< exact or limited-memory (IPOPT's quasi-Newton)
  std::string refine = "peaks";   ///< peaks or every-point (what a refinement round adds)
  double psi_max_deg = 20.0;      ///< EC's deflection bound |psi| (Table V: 20 deg)
  std::string warm_start;         ///< a trajectory.json to start from (continuation), or ""
  std::string out;
  bool quiet = false;
};

/// Exit code: 0 solved (files written), 1 the solver failed (only plan.json, with its status),
/// 2 bad options.
int planThrowCommand(const PlanThrowOptions& o);

}  // namespace aerocosim::pvtol_arm
