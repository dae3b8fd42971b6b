#include "sensors/sensor_component.h"

#include <algorithm>
#include <cmath>

#include "cosim/channels.h"

namespace aerocosim {

Schedule SensorComponent::scheduleFor(const Scenario& s, const MeasurementMap& sensors) {
  const double fastest = sensors.fastestRateHz();
  return Schedule{std::max<int64_t>(1, static_cast<int64_t>(std::floor(s.rates.plant_hz / fastest + 1e-9))), 0};
}

SensorComponent::SensorComponent(BusRef bus, const Scenario& scenario, RunMode mode)
    : SensorComponent(bus, scenario, mode, scenario.vehiclePackage().makeSensors(scenario)) {}

SensorComponent::SensorComponent(BusRef bus, const Scenario& scenario, RunMode mode,
                                 std::unique_ptr<MeasurementMap> sensors)
    : LockstepParticipant(bus, "sensor", scheduleFor(scenario, *sensors), scenario, Listen::Subscribed, mode),
      sensors_(std::move(sensors)),
      floor_(RecordedOutputs::fromEnvironment("sensor")) {
  inbox().on<plant_state_t>(channels::kPlantState, [this](const plant_state_t& m) {
    latest_ = m;
    has_state_ = true;
    // Real time: the truth of a sensor tick is sampled as it arrives (a lost one is skipped).
    if (realtime() && schedule().at(m.header.tick) && !finished()) sample(m.header.tick, m.header.sim_time_ns);
  });
}

void SensorComponent::onTick(const tick_t& tick) {
  if (realtime()) return;  // sampled on PLANT_STATE
  if (!has_state_ || latest_.header.tick != tick.header.tick)
    throw LockstepError("sensor: no plant state for tick " + std::to_string(tick.header.tick));
  sample(tick.header.tick, tick.header.sim_time_ns);
}

void SensorComponent::sample(int64_t tick, int64_t sim_time_ns) {
  if (floor_) return floor_->publishAt(tick, sim_time_ns, publisher());
  sensors_->sample(latest_, tick, sim_time_ns, publisher());
}

}  // namespace aerocosim
