#include "controller/controller_component.h"

#include <cmath>

#include "aerocosim/event_t.hpp"

#include "cosim/channels.h"

namespace aerocosim {

Schedule ControllerComponent::scheduleFor(const Scenario& s) { return Schedule{s.controllerPeriodTicks(), 0}; }

ControllerComponent::ControllerComponent(BusRef bus, const Scenario& scenario, RunMode mode)
    : LockstepParticipant(bus, "controller", scheduleFor(scenario), scenario, Listen::Subscribed, mode),
      core_(scenario.vehiclePackage().makeController(scenario)) {
  core_->subscribe(inbox());  // the floor too: its inputs are received and decoded as usual
  floor_ = RecordedOutputs::fromEnvironment("controller");
}

void ControllerComponent::onTick(const tick_t& tick) {
  if (floor_) return floor_->publishAt(tick.header.tick, tick.header.sim_time_ns, publisher());
  ControllerContext ctx{publisher(), [&](const std::string& kind, const std::string& detail, double value) {
                          event_t e;
                          e.source = name();
                          e.kind = kind;
                          e.detail = detail;
                          e.value = value;
                          publisher().publish(channels::forParticipant(channels::kEventPrefix, name()), e,
                                              tick.header.tick, tick.header.sim_time_ns);
                        }};
  core_->act(tick, ctx);
}

}  // namespace aerocosim
