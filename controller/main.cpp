/// @file
/// aerocosim-controller: the controller process (RC DFL on measured states).
#include "controller/controller_component.h"
#include "cosim/process_loop.h"
#include "cosim/process_main.h"

int main(int argc, char** argv) {
  return aerocosim::processMain(argc, argv, "aerocosim-controller", [](lcm::LCM& lcm, const aerocosim::Scenario& s,
                                                                        const aerocosim::ProcessOptions&) {
    aerocosim::ControllerComponent controller(lcm, s);
    aerocosim::runProcessLoop(lcm, {"controller", [&] { controller.poll(); }, [&] { return controller.finished(); }});
  });
}
