/// @file
/// aerocosim-logger: the logger process (every channel to an LCM event log).
#include <stdexcept>

#include "cosim/process_loop.h"
#include "cosim/process_main.h"
#include "logger/logger_component.h"
#include "vehicles/builtin_vehicles.h"

int main(int argc, char** argv) {
  aerocosim::registerBuiltinVehicles();
  return aerocosim::processMain(
      argc, argv, "aerocosim-logger",
      [](aerocosim::Transport& bus, const aerocosim::Scenario& s, const aerocosim::ProcessOptions& o) {
        if (o.log_path.empty()) throw std::runtime_error("--log is required");
        aerocosim::LoggerComponent logger(bus, s, o.log_path, aerocosim::runModeOf(o));
        aerocosim::runProcessLoop(bus, {"logger", [&] { logger.poll(); }, [&] { return logger.finished(); }},
                                  o.realtime > 0);
      });
}
