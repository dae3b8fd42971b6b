#include "vehicles/pvtol_arm/cli/plan_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cosim/number_text.h"
#include "cosim/output_file.h"
#include "vehicles/pvtol_arm/planner/throw_plan_files.h"

namespace aerocosim::pvtol_arm {

int planThrowCommand(const PlanThrowOptions& o) {
  ThrowSpec spec;
  if (!parseCase(o.plant_case, spec.plant_case) || (spec.plant_case != Case::RC && spec.plant_case != Case::EC)) {
    std::cerr << "aerocosim plan throw: --case " << o.plant_case
              << " is not a throwing case; use RC or EC (the coinciding cases of Sec. VII-A)" << std::endl;
    return 2;
  }
  auto positive = [](const char* name, double v) {
    if (std::isfinite(v) && v > 0.0) return true;
    std::cerr << "aerocosim plan throw: " << name << " " << v << " must be a positive number" << std::endl;
    return false;
  };
  if (!positive("--ke", o.ke) || !positive("--tL", o.release_s) || !positive("--end", o.end_s) ||
      !positive("--segment", o.segment_s) || !positive("--grid", o.grid_s))
    return 2;
  if (!(o.object_mass_kg >= 0.0) || !std::isfinite(o.object_mass_kg)) {
    std::cerr << "aerocosim plan throw: --object-mass " << o.object_mass_kg << " must be >= 0 kg" << std::endl;
    return 2;
  }
  // A problem's size grows with end / segment (variables) and end / grid (constraints): refused
  // beyond what a plan of this vehicle needs, before anything is allocated.
  constexpr double kMaxEndS = 60.0, kMaxSegments = 1000.0, kMaxGridPoints = 20000.0;
  const std::pair<bool, std::string> limits[] = {
      {o.end_s > kMaxEndS,
       "--end " + shortestNumber(o.end_s) + " s is over the limit of " + shortestNumber(kMaxEndS) + " s"},
      {o.end_s / o.segment_s > kMaxSegments, "--segment " + shortestNumber(o.segment_s) + " s makes " +
                                                 shortestNumber(std::ceil(o.end_s / o.segment_s)) +
                                                 " spline segments, over the limit of " + shortestNumber(kMaxSegments)},
      {o.end_s / o.grid_s > kMaxGridPoints,
       "--grid " + shortestNumber(o.grid_s) + " s makes " + shortestNumber(std::ceil(o.end_s / o.grid_s)) +
           " constraint points, over the limit of " + shortestNumber(kMaxGridPoints)},
      // The co-simulation releases on a plant tick (1 ms at the 1 kHz of every shipped scenario).
      {std::fabs(o.release_s * 1000.0 - std::round(o.release_s * 1000.0)) > 1e-6,
       "--tL " + shortestNumber(o.release_s) + " s is not on a 1 ms plant tick; `run` would refuse the plan"},
  };
  for (const auto& [over, why] : limits)
    if (over) {
      std::cerr << "aerocosim plan throw: " << why << " (nothing was solved)" << std::endl;
      return 2;
    }
  const bool to_release = o.horizon == "release";
  if (!to_release && o.horizon != "rest") {
    std::cerr << "aerocosim plan throw: --horizon " << o.horizon << " is not a horizon; use rest or release"
              << std::endl;
    return 2;
  }
  if (!to_release && !(o.end_s > o.release_s + 0.2)) {
    std::cerr << "aerocosim plan throw: --end " << o.end_s << " s leaves no time after the release at --tL "
              << o.release_s << " s to come to rest; give --end at least --tL + 0.2 s (default 2)" << std::endl;
    return 2;
  }
  spec.params = nominalParams(spec.plant_case);
  if (spec.plant_case == Case::EC) spec.params.ke = o.ke;
  spec.release_s = o.release_s;
  spec.horizon = to_release ? ThrowHorizon::ToRelease : ThrowHorizon::ToRest;
  spec.end_s = to_release ? o.release_s : o.end_s;
  spec.object_mass_kg = o.object_mass_kg;
  spec.hold_altitude = o.hold_altitude;
  spec.segment_s = o.segment_s;
  spec.grid_s = o.grid_s;
  spec.max_iterations = o.max_iterations;
  spec.exact_hessian = o.hessian != "limited-memory";
  spec.refine_every_point = o.refine == "every-point";
  const double psi_max = o.psi_max_deg * M_PI / 180.0;
  spec.bounds.psi = {-psi_max, psi_max};
  try {
    ThrowProblem check(spec);  // refuses an end that is no whole number of segments, with the reason
  } catch (const std::exception& e) {
    std::cerr << "aerocosim plan throw: " << e.what() << " (" << (to_release ? "--tL " : "--end ") << spec.end_s
              << ", --segment " << o.segment_s << ")" << std::endl;
    return 2;
  }
  try {
    std::optional<FlatOutputPlan> start;
    if (!o.warm_start.empty()) {
      start = readFlatOutputPlan(o.warm_start);
      try {
        ThrowProblem(spec).variablesOf(start->spline);
      } catch (const std::invalid_argument& e) {
        std::cerr << "aerocosim plan throw: --warm-start " << o.warm_start << ": " << e.what() << std::endl;
        return 2;
      }
    }
    std::filesystem::create_directories(o.out);
    const ThrowPlan plan = planThrow(spec, o.quiet ? nullptr : &std::cerr, start ? &start->spline : nullptr);
    const std::filesystem::path dir(o.out);
    OutputFile summary((dir / "plan.json").string());
    summary.stream() << throwPlanJson(spec, plan, o.warm_start);
    if (!plan.succeeded) {
      summary.commit();
      std::cerr << "aerocosim plan throw: IPOPT did not solve the problem (" << plan.status << "); "
                << (dir / "plan.json").string() << " has the figures, no trajectory was written"
                << (spec.exact_hessian ? "; --hessian limited-memory takes other steps and may solve it (slowly)" : "")
                << std::endl;
      return 1;
    }
    // A plan that ends at the release leaves the robot moving at the bounds: only its table is
    // written, not a trajectory to fly.
    std::optional<OutputFile> trajectory;
    if (!to_release) {
      trajectory.emplace((dir / "trajectory.json").string());
      trajectory->stream() << flatOutputPlanJson(throwFlatOutputPlan(spec, plan));
    }
    OutputFile table((dir / "trajectory.csv").string());
    writeThrowTrajectoryCsv(spec, plan, 0.001, table.stream());
    if (trajectory) trajectory->commit();
    table.commit();
    summary.commit();
    std::cout << "plan throw " << caseName(spec.plant_case)
              << (spec.plant_case == Case::EC ? " (k_e " + shortestNumber(spec.params.ke) + " Nm/rad)" : "")
              << (spec.hold_altitude ? ", altitude held" : "") << (to_release ? ", ends at the release" : "") << ": "
              << plan.status << " in " << plan.iterations << " iterations, " << plan.solve_time_s << " s\n"
              << "  distance d = " << plan.release.distance_m
              << " m, past the end effector d_f = " << plan.release.distance_past_ee_m << " m (flight "
              << plan.release.flight_time_s << " s)\n"
              << "  release at t_L = " << spec.release_s << " s: p_e = (" << plan.release.p_e.x() << ", "
              << plan.release.p_e.y() << ") m, v_e = (" << plan.release.v_e.x() << ", " << plan.release.v_e.y()
              << ") m/s\n"
              << "  worst bound violation on a " << plan.check_spacing_s * 1e3 << " ms grid: " << plan.violation.amount
              << " (" << quantityName(plan.violation.quantity) << " at " << plan.violation.t << " s)\n";
    std::cout << "  wrote " << o.out << "/{plan.json," << (trajectory ? "trajectory.json," : "") << "trajectory.csv}"
              << (trajectory ? "" : " (no trajectory.json: the plan ends moving at t_L)") << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "aerocosim plan throw: " << e.what() << std::endl;
    return 1;
  }
}

}  // namespace aerocosim::pvtol_arm
