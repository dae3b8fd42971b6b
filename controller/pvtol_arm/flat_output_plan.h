#pragma once
/// @file
/// A planned flat-output trajectory as a file (the throw planner writes it, the PVTOL vehicle
/// follows it): the spline of controller/pvtol_arm/flat_output_spline.h and the task's events.
///
///   {"format": "aerocosim-flat-output-plan", "version": 1, "case": "RC", "ke_nm_per_rad": 8,
///    "degree": 7, "t0_s": 0, "segment_s": 0.05, "segments": 40,
///    "outputs": ["x_m", "z_m", "theta12"], "coefficients": [[...], [...], [...]],
///    "release_time_s": 1, "object_mass_kg": 0.1, "z_ground_m": 0,
///    "planned_distance_past_ee_m": 1.9}

#include <string>

#include "controller/pvtol_arm/flat_output_spline.h"

namespace aerocosim::pvtol_arm {

struct FlatOutputPlan {
  std::string plant_case = "RC";  ///< the model planned for
  double ke = 0.0;                ///< [Nm/rad] its spring (EC)
  FlatOutputSpline spline{
      0.0, 1.0, 1, {std::vector<double>(8, 0.0), std::vector<double>(8, 0.0), std::vector<double>(8, 0.0)}};
  double release_time_s = 0.0;  ///< t_L: the object leaves P_E here
  double object_mass_kg = 0.0;  ///< carried until t_L
  double z_ground_m = 0.0;      ///< [m, NED] where the planner's ballistic flight ends
  double planned_distance_past_ee_m = 0.0;
};

/// Deterministic text (same plan, same bytes).
std::string flatOutputPlanJson(const FlatOutputPlan& plan);
/// The same on one line (a scenario carries a plan in it this way).
std::string flatOutputPlanJsonLine(const FlatOutputPlan& plan);
/// Throws std::runtime_error naming `origin` and the key at fault.
FlatOutputPlan parseFlatOutputPlan(const std::string& text, const std::string& origin);
FlatOutputPlan readFlatOutputPlan(const std::string& path);

}  // namespace aerocosim::pvtol_arm
