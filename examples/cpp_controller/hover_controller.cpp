/// @file
/// A controller process of your own, built against the installed aerocosim SDK
/// (find_package(aerocosim), docs/vehicles.md "Add a controller"): it takes aerocosim-controller's
/// place in a run of a PVTOL case RC scenario,
///
///   aerocosim run rc_hover --netns --controller-cmd 'PREFIX/bin/hover_controller'
///
/// reads SENSOR_POSITION, SENSOR_ATTITUDE and SENSOR_JOINT, and at each of its ticks publishes
/// ACTUATOR_CMD (hover_law.h on the newest samples) and REFERENCE (its set-point, so `aerocosim
/// analyze` gives its tracking error). The SDK's LockstepParticipant keeps the message contract
/// (headers, hellos, the barrier, resends: docs/messages.md); processMain reads the run from the
/// environment `aerocosim run --controller-cmd` sets. Prints what it did on stderr at the end.
#include <cstdio>
#include <optional>

#include "aerocosim/actuator_cmd_t.hpp"
#include "aerocosim/reference_t.hpp"
#include "aerocosim/sensor_attitude_t.hpp"
#include "aerocosim/sensor_joint_t.hpp"
#include "aerocosim/sensor_position_t.hpp"

#include "cosim/channels.h"
#include "cosim/lockstep.h"
#include "cosim/process_loop.h"
#include "cosim/process_main.h"
#include "hover_law.h"
#include "vehicles/builtin_vehicles.h"
#include "vehicles/pvtol_arm/channels.h"

namespace {

namespace channels = aerocosim::channels;
namespace pvtol = aerocosim::pvtol_arm::vehicle_channels;

struct Options {
  double x = 0.0, z = -1.0, theta12 = 0.0;  // the set-point: where the RC scenarios start
  long skip_one_in = 0;                     // no command at one tick in N (the plant holds the last one)
};

class HoverController : public aerocosim::LockstepParticipant {
 public:
  HoverController(aerocosim::BusRef bus, const aerocosim::Scenario& s, aerocosim::RunMode mode, const Options& o)
      : LockstepParticipant(bus, "controller", aerocosim::Schedule{s.controllerPeriodTicks(), 0}, s, Listen::Subscribed,
                            mode),
        law_(o.x, o.z, o.theta12),
        step_s_(1.0 / s.rates.plant_hz),
        skip_one_in_(o.skip_one_in) {
    inbox().on<aerocosim::sensor_position_t>(pvtol::kSensorPosition, [this](const auto& m) { position_ = m; });
    inbox().on<aerocosim::sensor_attitude_t>(pvtol::kSensorAttitude, [this](const auto& m) { attitude_ = m; });
    inbox().on<aerocosim::sensor_joint_t>(pvtol::kSensorJoint, [this](const auto& m) { joint_ = m; });
  }

  long commands = 0, skipped = 0;

 protected:
  void onTick(const aerocosim::tick_t& tick) override {
    ++ticks_;
    if (!position_ || !attitude_ || !joint_) return;  // nothing measured yet: the plant holds
    const int64_t k = tick.header.tick;
    const double dt = last_act_tick_ < 0 ? 0.0 : static_cast<double>(k - last_act_tick_) * step_s_;
    last_act_tick_ = k;
    const hover::Measured m{{position_->p[0], position_->p[1]},
                            {position_->v[0], position_->v[1]},
                            attitude_->theta1,
                            attitude_->theta1_dot,
                            joint_->theta2,
                            joint_->theta2_dot};
    const auto u = law_.inputs(m, dt);
    if (skip_one_in_ > 0 && ticks_ % skip_one_in_ == 0 && tick.final_tick == 0) {
      ++skipped;  // this tick's command is never sent
    } else {
      aerocosim::actuator_cmd_t cmd;
      cmd.nu = 3;
      cmd.u.assign(u.begin(), u.end());
      publisher().publish(channels::kActuatorCmd, cmd, k, tick.header.sim_time_ns);
      ++commands;
    }
    aerocosim::reference_t ref{};
    ref.center_of_mass = 0;  // y is P_M
    ref.y[0] = law_.xRef();
    ref.y[1] = law_.zRef();
    ref.y[2] = law_.theta12Ref();
    publisher().publish(pvtol::kReference, ref, k, tick.header.sim_time_ns);
  }

 private:
  hover::HoverLaw law_;
  double step_s_;
  long skip_one_in_, ticks_ = 0;
  int64_t last_act_tick_ = -1;
  std::optional<aerocosim::sensor_position_t> position_;
  std::optional<aerocosim::sensor_attitude_t> attitude_;
  std::optional<aerocosim::sensor_joint_t> joint_;
};

}  // namespace

int main(int argc, char** argv) {
  aerocosim::registerBuiltinVehicles();  // the scenario's vehicle section is read by its package
  Options o;
  return aerocosim::processMain(
      argc, argv, "hover_controller",
      [&](aerocosim::Transport& bus, const aerocosim::Scenario& s, const aerocosim::ProcessOptions& po) {
        HoverController c(bus, s, aerocosim::runModeOf(po), o);
        aerocosim::runProcessLoop(bus, {"controller", [&] { c.poll(); }, [&] { return c.finished(); }},
                                  po.realtime > 0);
        std::fprintf(stderr, "hover_controller: %ld commands sent, %ld skipped (--skip-one-in), %s\n", c.commands,
                     c.skipped, c.realtime() ? "real time" : "lockstep");
      },
      [&](CLI::App& app) {
        app.add_option("--x", o.x, "set-point of P_M, x [m] (default 0)");
        app.add_option("--z", o.z, "set-point of P_M, z [m], NED (default -1)");
        app.add_option("--theta12", o.theta12, "set-point of the link angle [rad] (default 0)");
        app.add_option("--skip-one-in", o.skip_one_in, "no command at one tick in N (the plant counts a miss)");
      });
}
