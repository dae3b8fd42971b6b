#include "controller/controller_component.h"

#include <cmath>
#include <stdexcept>

#include "aerocosim/event_t.hpp"

#include "cosim/channels.h"

namespace aerocosim {

namespace {

std::string nameOf(const Scenario& s, ControllerPart part) {
  if (part == ControllerPart::Law) return "controller";
  if (!s.splitController())
    throw std::runtime_error(
        "scenario " + s.name +
        " runs its controller in one process (controller.processes: single): it has no stage to run");
  return s.stageName();
}

}  // namespace

Schedule ControllerComponent::scheduleFor(const Scenario& s, ControllerPart part) {
  if (part == ControllerPart::Law) return Schedule{s.controllerPeriodTicks(), 0};
  return Schedule{s.stagePeriodTicks(), s.stageFirstTick()};
}

ControllerComponent::ControllerComponent(BusRef bus, const Scenario& scenario, RunMode mode, ControllerPart part)
    : LockstepParticipant(bus, nameOf(scenario, part), scheduleFor(scenario, part), scenario, Listen::Subscribed, mode),
      stage_(part == ControllerPart::Stage),
      core_(part == ControllerPart::Law ? scenario.vehiclePackage().makeController(scenario)
                                        : scenario.vehiclePackage().makeControllerStage(scenario)) {
  if (!core_) throw std::logic_error(scenario.vehicle->type() + " declares a controller stage but makes none");
  core_->subscribe(inbox());  // the floor too: its inputs are received and decoded as usual
  floor_ = RecordedOutputs::fromEnvironment(name());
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
  const int64_t channels_before = publisher().version();
  core_->act(tick, ctx);
  has_published_ = has_published_ || publisher().version() > channels_before;
}

}  // namespace aerocosim
