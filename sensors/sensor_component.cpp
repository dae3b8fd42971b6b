#include "sensors/sensor_component.h"

#include <algorithm>
#include <cmath>

#include "cosim/channels.h"

namespace aerocosim {

Schedule SensorComponent::scheduleFor(const Scenario& s, const MeasurementMap& sensors) {
  const double fastest = sensors.fastestRateHz();
  return Schedule{std::max<int64_t>(1, static_cast<int64_t>(std::floor(s.rates.plant_hz / fastest + 1e-9))), 0};
}

SensorComponent::SensorComponent(BusRef bus, const Scenario& scenario)
    : SensorComponent(bus, scenario, scenario.vehiclePackage().makeSensors(scenario)) {}

SensorComponent::SensorComponent(BusRef bus, const Scenario& scenario, std::unique_ptr<MeasurementMap> sensors)
    : LockstepParticipant(bus, "sensor", scheduleFor(scenario, *sensors), scenario),
      sensors_(std::move(sensors)),
      floor_(RecordedOutputs::fromEnvironment("sensor")) {
  inbox().on<plant_state_t>(channels::kPlantState, [this](const plant_state_t& m) {
    latest_ = m;
    has_state_ = true;
  });
}

void SensorComponent::onTick(const tick_t& tick) {
  if (!has_state_ || latest_.header.tick != tick.header.tick)
    throw LockstepError("sensor: no plant state for tick " + std::to_string(tick.header.tick));
  if (floor_) return floor_->publishAt(tick.header.tick, tick.header.sim_time_ns, publisher());
  sensors_->sample(latest_, tick.header.tick, tick.header.sim_time_ns, publisher());
}

}  // namespace aerocosim
