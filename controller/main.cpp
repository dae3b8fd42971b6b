/// @file
/// aerocosim-controller: the controller process (the vehicle's control laws on measured states).
#include "controller/controller_component.h"
#include "cosim/process_loop.h"
#include "cosim/process_main.h"
#include "vehicles/builtin_vehicles.h"

int main(int argc, char** argv) {
  aerocosim::registerBuiltinVehicles();
  return aerocosim::processMain(
      argc, argv, "aerocosim-controller",
      [](aerocosim::Transport& bus, const aerocosim::Scenario& s, const aerocosim::ProcessOptions& o) {
        aerocosim::ControllerComponent controller(bus, s, aerocosim::runModeOf(o));
        aerocosim::runProcessLoop(
            bus, {"controller", [&] { controller.poll(); }, [&] { return controller.finished(); }}, o.realtime > 0);
      });
}
