#include "vehicles/builtin_vehicle_commands.h"

#include <memory>
#include <mutex>

#include "cosim/vehicle_commands.h"
#include "vehicles/omni_mav/cli/commands.h"
#include "vehicles/omni_mav/config.h"
#include "vehicles/pvtol_arm/cli/commands.h"
#include "vehicles/pvtol_arm/config.h"

namespace aerocosim {

void registerBuiltinVehicleCommands() {
  static std::once_flag once;
  std::call_once(once, [] {
    // One line per vehicle that has commands of its own (a vehicle without any has none here).
    registerVehicleCommands(pvtol_arm::Config::kType, std::make_unique<pvtol_arm::CommandHooks>());
    registerVehicleCommands(omni_mav::Config::kType, std::make_unique<omni_mav::CommandHooks>());
  });
}

}  // namespace aerocosim
