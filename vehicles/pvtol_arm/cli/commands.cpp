#include "vehicles/pvtol_arm/cli/commands.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "vehicles/pvtol_arm/cli/compare_table.h"
#include "vehicles/pvtol_arm/cli/model_probe.h"
#include "vehicles/pvtol_arm/cli/plan_command.h"
#include "vehicles/pvtol_arm/cli/table_vi.h"

namespace aerocosim::pvtol_arm {

std::vector<VehicleCommand> CommandHooks::addModelProbes(CLI::App& vehicle_model) const {
  std::vector<VehicleCommand> commands;
  for (const char* what : {"accel", "energy"}) {
    const bool accel = std::string(what) == "accel";
    auto o = std::make_shared<ModelProbeOptions>();
    auto* sub = vehicle_model.add_subcommand(
        what, accel ? "accelerations qdd of (1) at (q, qd, u)" : "kinetic, potential and total energy at (q, qd)");
    sub->add_option("--case", o->case_name, "RC, RG, EC or EG")->capture_default_str();
    sub->add_option("--d1", o->d1, "x,z of P_M in F1 [m] (generic cases)")->delimiter(',');
    sub->add_option("--ke", o->ke, "joint stiffness [Nm/rad] (elastic cases)");
    sub->add_option("--q", o->q, "configuration x_m,z_m,theta1,theta12[,theta1m] [m, rad]")->delimiter(',');
    sub->add_option("--qd", o->qd, "velocities, in the order of --q (default 0)")->delimiter(',');
    if (accel) sub->add_option("--u", o->u, "u_t,u_r,tau [N, N m, N m]")->delimiter(',');
    sub->add_flag("--json", o->json, "print JSON");
    commands.push_back({sub, [what, o] { return modelProbe(what, *o); }});
  }
  return commands;
}

std::vector<VehicleCommand> CommandHooks::addPlanners(CLI::App& plan) const {
  auto o = std::make_shared<PlanThrowOptions>();
  auto* sub = plan.add_subcommand(
      "throw", "the farthest throw (97)-(100) for RC or EC, with IPOPT; writes plan.json and the trajectory");
  sub->add_option("--case", o->plant_case, "RC or EC")->required();
  sub->add_option("--ke", o->ke, "[Nm/rad] EC's spring stiffness (Table III: 3..30)")->capture_default_str();
  sub->add_option("--tL", o->release_s, "[s] release time t_L")->capture_default_str();
  sub->add_option("--end", o->end_s, "[s] the plan comes to rest here, after the release")->capture_default_str();
  sub->add_option("--horizon", o->horizon,
                  "rest: the plan goes on to rest at --end (flyable); release: the paper's problem, [0, t_L] only, "
                  "cost integrated to t_L, nothing constrained after it (no trajectory.json: it ends moving)")
      ->capture_default_str()
      ->check(CLI::IsMember({"rest", "release"}));
  sub->add_option("--object-mass", o->object_mass_kg, "[kg] the object carried until t_L (0: the paper's point object)")
      ->capture_default_str();
  sub->add_flag("--hold-altitude", o->hold_altitude, "keep z_m at z_m* = -1 m throughout");
  sub->add_option("--segment", o->segment_s, "[s] spline knot spacing")->capture_default_str();
  sub->add_option("--grid", o->grid_s, "[s] spacing of the points where bounds are enforced")->capture_default_str();
  sub->add_option("--out", o->out, "directory for plan.json, trajectory.json, trajectory.csv")->required();
  sub->add_option("--max-iter", o->max_iterations, "IPOPT's iteration limit for each solve")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--hessian", o->hessian,
                  "exact: the Lagrangian's Hessian, exact (few iterations); limited-memory: IPOPT's quasi-Newton "
                  "approximation (how the committed plans were made)")
      ->capture_default_str()
      ->check(CLI::IsMember({"exact", "limited-memory"}));
  sub->add_option("--psi-max", o->psi_max_deg, "[deg] EC's spring deflection bound |psi| (Table V: 20)")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 90.0));
  sub->add_option("--refine", o->refine,
                  "peaks: a refinement round adds the first, worst and last point of each overshoot of a bound; "
                  "every-point: every overshooting point (with --hessian limited-memory: how the committed plans "
                  "were made, byte for byte)")
      ->capture_default_str()
      ->check(CLI::IsMember({"peaks", "every-point"}));
  sub->add_flag("--quiet", o->quiet, "no per-round progress on stderr");
  sub->add_option("--warm-start", o->warm_start,
                  "start from this trajectory.json (a neighbouring plan: continuation in k_e)");
  sub->footer("Exit 0: solved, files written; 1: IPOPT failed (plan.json says how); 2: bad options.");
  return {{sub, [o] { return planThrowCommand(*o); }}};
}

std::vector<CompareTableInfo> CommandHooks::compareTables() const {
  return {{"table-vi", "the PVTOL paper's Table VI (which joint suits tracking, swing, grasp, throw) from the runs"}};
}

std::optional<int> CommandHooks::printCompareTable(const std::string& table, const std::vector<nlohmann::json>& runs,
                                                   bool json) const {
  if (table == "table-vi") {
    const nlohmann::json t = tableVi(runs);
    if (json)
      std::cout << t.dump(2) << "\n";
    else
      std::cout << tableViText(t);
    return 0;
  }
  if (!table.empty() || json) return std::nullopt;
  printSideBySide(runs);
  return 0;
}

}  // namespace aerocosim::pvtol_arm
