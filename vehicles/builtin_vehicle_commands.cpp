#include "vehicles/builtin_vehicle_commands.h"

#include <memory>
#include <mutex>

#include "cosim/vehicle_commands.h"
#include "vehicles/omni_mav/cli/commands.h"
#include "vehicles/pvtol_arm/cli/commands.h"

namespace aerocosim {

void registerBuiltinVehicleCommands() {
  static std::once_flag once;
  std::call_once(once, [] {
    // One line per vehicle that has commands of its own (a vehicle without any has none here).
    registerVehicleCommands("pvtol_arm", std::make_unique<pvtol_arm::Commands>());
    registerVehicleCommands("omni_mav", std::make_unique<omni_mav::Commands>());
  });
}

}  // namespace aerocosim
