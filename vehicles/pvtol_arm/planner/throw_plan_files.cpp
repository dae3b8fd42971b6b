#include "vehicles/pvtol_arm/planner/throw_plan_files.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "cosim/number_text.h"

namespace aerocosim::pvtol_arm {

FlatOutputPlan throwFlatOutputPlan(const ThrowSpec& spec, const ThrowPlan& plan) {
  const ThrowProblem problem(spec);
  FlatOutputPlan p;
  p.plant_case = caseName(spec.plant_case);
  p.ke = spec.plant_case == Case::EC ? spec.params.ke : 0.0;
  p.spline = problem.spline(plan.x);
  p.release_time_s = spec.release_s;
  p.object_mass_kg = spec.object_mass_kg;
  p.z_ground_m = spec.z_ground_m;
  p.planned_distance_past_ee_m = plan.release.distance_past_ee_m;
  return p;
}

std::string throwPlanJson(const ThrowSpec& spec, const ThrowPlan& plan, const std::string& warm_start) {
  nlohmann::ordered_json j;
  j["status"] = plan.status;
  j["succeeded"] = plan.succeeded;
  j["iterations"] = plan.iterations;
  j["solve_time_s"] = plan.solve_time_s;
  j["max_violation"] = plan.violation.amount;
  j["max_violation_quantity"] = quantityName(plan.violation.quantity);
  j["max_violation_at_s"] = plan.violation.t;
  j["check_spacing_s"] = plan.check_spacing_s;
  j["max_violation_100x"] = plan.violation_fine.amount;
  j["refinements"] = plan.refinements;
  j["refinement_points"] = plan.extra_points;
  j["objective"] = plan.objective;
  j["distance_m"] = plan.release.distance_m;
  j["distance_past_ee_m"] = plan.release.distance_past_ee_m;
  j["flight_time_s"] = plan.release.flight_time_s;
  j["release"] = {{"t_s", spec.release_s},
                  {"x_e_m", plan.release.p_e.x()},
                  {"z_e_m", plan.release.p_e.y()},
                  {"vx_e_mps", plan.release.v_e.x()},
                  {"vz_e_mps", plan.release.v_e.y()}};
  nlohmann::ordered_json problem;
  problem["case"] = caseName(spec.plant_case);
  if (spec.plant_case == Case::EC) problem["ke_nm_per_rad"] = spec.params.ke;
  problem["horizon"] = spec.horizon == ThrowHorizon::ToRelease ? "release" : "rest";
  problem["hold_altitude"] = spec.hold_altitude;
  problem["object_mass_kg"] = spec.object_mass_kg;
  problem["release_time_s"] = spec.release_s;
  problem["end_s"] = spec.end_s;
  problem["segment_s"] = spec.segment_s;
  problem["grid_s"] = spec.grid_s;
  problem["z_star_m"] = spec.z_star_m;
  problem["z_ground_m"] = spec.z_ground_m;
  problem["max_iterations"] = spec.max_iterations;
  problem["hessian"] = spec.exact_hessian ? "exact" : "limited-memory";
  problem["refine"] = spec.refine_every_point ? "every-point" : "peaks";
  // Where IPOPT started: a plan made from a neighbour's is re-made only from the same start.
  problem["warm_start"] = warm_start.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(warm_start);
  const ThrowBounds& b = spec.bounds;
  problem["bounds"] = {{"x_m_m", {b.x_m[0], b.x_m[1]}},
                       {"z_m_m", {b.z_m[0], b.z_m[1]}},
                       {"theta1_rad", {b.theta1[0], b.theta1[1]}},
                       {"theta12_rad", {b.theta12[0], b.theta12[1]}},
                       {"psi_rad", {b.psi[0], b.psi[1]}},
                       {"u_min", {b.u_min[0], b.u_min[1], b.u_min[2]}},
                       {"u_max", {b.u_max[0], b.u_max[1], b.u_max[2]}}};
  j["problem"] = problem;
  return j.dump(1) + "\n";
}

void writeThrowTrajectoryCsv(const ThrowSpec& spec, const ThrowPlan& plan, double spacing_s, std::ostream& out) {
  const ThrowProblem problem(spec);
  const FlatOutputSpline s = problem.spline(plan.x);
  const bool elastic = spec.plant_case == Case::EC;
  out << "t_s,holding";
  const char* names[3] = {"x_m", "z_m", "theta12"};
  const char* units[3] = {"m", "m", "rad"};
  for (int i = 0; i < 3; ++i) {
    out << "," << names[i] << "[" << units[i] << "]";
    for (int r = 1; r <= 4; ++r) out << "," << names[i] << "_d" << r << "[" << units[i] << "/s^" << r << "]";
  }
  out << ",theta1[rad]" << (elastic ? ",theta1m[rad]" : "") << ",x_m_dot[m/s],z_m_dot[m/s],theta1_dot[rad/s]"
      << ",theta12_dot[rad/s]" << (elastic ? ",theta1m_dot[rad/s]" : "") << ",u_t[N],u_r[Nm],tau[Nm]"
      << (elastic ? ",psi[rad]" : "") << "\n";
  auto row = [&](double t, bool holding) {
    const ThrowSample smp = problem.sample(s, t, holding);
    out << shortestNumber(t) << "," << (holding ? 1 : 0);
    for (int i = 0; i < 3; ++i)
      for (int r = 0; r <= 4; ++r) out << "," << shortestNumber(smp.y[r][i]);
    const int nq = elastic ? 5 : 4;
    for (int i = 2; i < nq; ++i)
      if (i != 3) out << "," << shortestNumber(smp.q[i]);
    for (int i = 0; i < nq; ++i) out << "," << shortestNumber(smp.qd[i]);
    for (int j = 0; j < 3; ++j) out << "," << shortestNumber(smp.u[j]);
    if (elastic) out << "," << shortestNumber(smp.psi);
    out << "\n";
  };
  const long n = std::lround(spec.end_s / spacing_s);
  for (long k = 0; k <= n; ++k) {
    const double t = k * spacing_s;
    const bool at_release = std::abs(t - spec.release_s) < 1e-12;
    row(t, t < spec.release_s || at_release);
    if (at_release) row(t, false);
  }
}

}  // namespace aerocosim::pvtol_arm
