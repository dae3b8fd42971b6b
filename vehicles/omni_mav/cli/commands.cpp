#include "vehicles/omni_mav/cli/commands.h"

#include <cmath>
#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>

#include "cosim/metrics_json.h"
#include "vehicles/omni_mav/cli/model_probe.h"

namespace aerocosim::omni_mav {
namespace {

void addParams(CLI::App& sub, ProbeOptions& o) {
  sub.add_option("--param", o.params, "NAME=VALUE: a parameter of Table II changed (a vehicle.params key, e.g. c=0.3)");
}

void addDesignAndAttitude(CLI::App& sub, ProbeOptions& o) {
  addParams(sub, o);
  sub.add_option("--design", o.design, "PJD1 or PJD2")->required();
  sub.add_option("--rpy", o.rpy_deg, "roll,pitch,yaw [deg], R = Rx(roll) Ry(pitch) Rz(yaw) (as a scenario's rpy_deg)")
      ->delimiter(',')
      ->required();
}

/// PJD1 and PJD2 side by side, phase by phase: errors, thrust excess over m_tot g (internal
/// force, Def. 1), propeller tilt from the vertical, joint angles at the phase's end.
void printPhaseTable(const std::vector<nlohmann::json>& runs) {
  std::printf("%-28s %-5s %5s %10s %10s %13s %10s %10s  %s\n", "run", "design", "phase", "pos err mm", "att err deg",
              "thrust excess %", "tilt deg", "wander deg", "q_t at the end [deg]");
  for (const nlohmann::json& run : runs) {
    const std::string name = shortRunName(run.value("run", ""));
    for (const auto& ph : run["phases"]) {
      std::string joints;
      for (const auto& q : ph["q_t_rad"]) {
        char b[16];
        std::snprintf(b, sizeof(b), "%s%.2f", joints.empty() ? "" : " ", q.get<double>() * 180 / M_PI);
        joints += b;
      }
      std::printf("%-28s %-5s %5d %10.2f %11.3f %15.3f %10.3f %10.3f  %s\n", name.c_str(),
                  run["case"].get<std::string>().c_str(), ph["phase"].get<int>(),
                  ph["position_error_m"].get<double>() * 1000, ph["attitude_error_rad"].get<double>() * 180 / M_PI,
                  (ph["thrust_ratio"].get<double>() - 1.0) * 100,
                  ph["steady_propeller_tilt_rad"].get<double>() * 180 / M_PI,
                  ph["max_propeller_tilt_rad"].get<double>() * 180 / M_PI, joints.c_str());
    }
  }
  std::printf(
      "(each phase at its end; over its last %.0f s: mean thrust excess, tilt of the mean propeller axes "
      "from the vertical, mean of the largest instantaneous tilt (wander))\n",
      5.0);
  // The whole run's time at each actuator limit.
  for (const nlohmann::json& run : runs) {
    std::printf("%-28s saturated [s]:", shortRunName(run.value("run", "")).c_str());
    for (auto it = run["saturation_s"].begin(); it != run["saturation_s"].end(); ++it)
      std::printf(" %s %.2f", it.key().c_str(), it.value().get<double>());
    std::printf("\n");
  }
}

}  // namespace

std::vector<VehicleCommand> CommandHooks::addModelProbes(CLI::App& vehicle_model) const {
  std::vector<VehicleCommand> commands;
  {
    auto o = std::make_shared<ProbeOptions>();
    auto* sub = vehicle_model.add_subcommand("accel", "accelerations p_dd, w_d, qt_dd at a state and input");
    sub->add_option("--design", o->design, "PJD1 or PJD2")->capture_default_str();
    addParams(*sub, *o);
    sub->add_option("--p", o->p, "base CoM x,y,z [m], world (z up)")->delimiter(',');
    sub->add_option("--quat", o->quat, "attitude w,x,y,z, base -> world")->delimiter(',');
    sub->add_option("--v", o->v, "base CoM velocity [m/s], world")->delimiter(',');
    sub->add_option("--w", o->w, "base angular velocity [rad/s], world")->delimiter(',');
    sub->add_option("--qt", o->qt, "q21,q22,q31,q32,q41,q42 [rad]")->delimiter(',');
    sub->add_option("--qtd", o->qtd, "their rates [rad/s]")->delimiter(',');
    sub->add_option("--q5", o->q5, "q51,q52 [rad]")->delimiter(',');
    sub->add_option("--f", o->f, "thrusts f2,f3,f4,f5 [N]")->delimiter(',');
    sub->add_option("--uv", o->uv, "servo rates u_v1,u_v2 [rad/s]")->delimiter(',');
    sub->add_flag("--json", o->json, "print JSON");
    commands.push_back({sub, [o] { return modelProbe("accel", *o); }});
  }
  {
    auto o = std::make_shared<ProbeOptions>();
    auto* sub = vehicle_model.add_subcommand("equilibrium", "the equilibrium of a design at a base attitude");
    addDesignAndAttitude(*sub, *o);
    sub->add_flag("--json", o->json, "print JSON");
    commands.push_back({sub, [o] { return modelProbe("equilibrium", *o); }});
  }
  {
    auto o = std::make_shared<ProbeOptions>();
    auto* sub = vehicle_model.add_subcommand(
        "closed-loop", "modes of the closed loop at an equilibrium and its spread under actuator noise");
    addDesignAndAttitude(*sub, *o);
    sub->add_option("--kp", o->kp, "K_p (92) [1/s]")->capture_default_str();
    sub->add_option("--kd", o->kd, "Kbar_d (105) [1/s]")->capture_default_str();
    sub->add_option("--ka", o->ka, "Kbar_a (105) [1/s^2]")->capture_default_str();
    sub->add_option("--ki", o->ki, "K_I (108) [1/s^3] (the shipped scenarios' 15)")->capture_default_str();
    sub->add_option("--noise", o->noise, "reading of (27)'s mu: per_step or white")->capture_default_str();
    sub->add_option("--noise-l", o->noise_l, "l of (27)")->capture_default_str();
    sub->add_option("--noise-k", o->noise_k, "k of (27) [1/s]")->capture_default_str();
    sub->add_option("--step", o->step_s, "plant step for the per_step reading [s]")->capture_default_str();
    sub->add_flag("--json", o->json, "print JSON");
    commands.push_back({sub, [o] { return modelProbe("closed-loop", *o); }});
  }
  return commands;
}

std::optional<int> CommandHooks::printCompareTable(const std::string& table, const std::vector<nlohmann::json>& runs,
                                                   bool json) const {
  if (!table.empty() || json) return std::nullopt;
  printPhaseTable(runs);
  return 0;
}

}  // namespace aerocosim::omni_mav
