/// @file
/// aerocosim-sensor: the sensor process (undersampling and seeded noise of the truth).
#include "cosim/process_loop.h"
#include "cosim/process_main.h"
#include "sensors/sensor_component.h"
#include "vehicles/builtin_vehicles.h"

int main(int argc, char** argv) {
  aerocosim::registerBuiltinVehicles();
  return aerocosim::processMain(
      argc, argv, "aerocosim-sensor",
      [](aerocosim::Transport& bus, const aerocosim::Scenario& s, const aerocosim::ProcessOptions& o) {
        aerocosim::SensorComponent sensor(bus, s, aerocosim::runModeOf(o));
        aerocosim::runProcessLoop(bus, {"sensor", [&] { sensor.poll(); }, [&] { return sensor.finished(); }},
                                  o.realtime > 0);
      });
}
