#include "vehicles/builtin_vehicles.h"

#include <memory>
#include <mutex>

#include "cosim/vehicle_registry.h"
#include "vehicles/omni_mav/omni_vehicle.h"
#include "vehicles/pvtol_arm/pvtol_vehicle.h"

namespace aerocosim {

void registerBuiltinVehicles() {
  static std::once_flag once;
  std::call_once(once, [] {
    // One line per vehicle package.
    registerVehicle(std::make_unique<PvtolVehicle>());
    registerVehicle(std::make_unique<OmniVehicle>());
  });
}

}  // namespace aerocosim
