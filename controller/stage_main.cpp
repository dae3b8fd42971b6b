/// @file
/// aerocosim-<stage> (aerocosim-reference): the first stage of a split controller
/// (controller.processes: split), the vehicle's reference or outer loop at its own rate.
/// AEROCOSIM_STAGE_NAME, set by the build, is the stage this executable runs.
#include <stdexcept>
#include <string>

#include "controller/controller_component.h"
#include "cosim/process_loop.h"
#include "cosim/process_main.h"
#include "vehicles/builtin_vehicles.h"

int main(int argc, char** argv) {
  aerocosim::registerBuiltinVehicles();
  const std::string stage = AEROCOSIM_STAGE_NAME;
  return aerocosim::processMain(
      argc, argv, "aerocosim-" + stage,
      [&](aerocosim::Transport& bus, const aerocosim::Scenario& s, const aerocosim::ProcessOptions& o) {
        if (s.stageName() != stage)
          throw std::runtime_error("scenario " + s.name +
                                   (s.splitController() ? " splits its controller into the " + s.stageName() +
                                                              " (aerocosim-" + s.stageName() + ") and the law"
                                                        : " runs its controller in one process (controller.processes: "
                                                          "single)") +
                                   ": it has no " + stage + " process");
        aerocosim::ControllerComponent part(bus, s, aerocosim::runModeOf(o), aerocosim::ControllerPart::Stage);
        aerocosim::runProcessLoop(bus, {stage, [&] { part.poll(); }, [&] { return part.finished(); }}, o.realtime > 0);
      });
}
