#include "vehicles/builtin_vehicles.h"

#include <memory>
#include <mutex>

#include "cosim/vehicle_registry.h"
#include "vehicles/omni_mav/package.h"
#include "vehicles/planar_quadrotor/package.h"
#include "vehicles/pvtol_arm/package.h"

namespace aerocosim {

void registerBuiltinVehicles() {
  static std::once_flag once;
  std::call_once(once, [] {
    // One line per vehicle package.
    registerVehicle(std::make_unique<pvtol_arm::Package>());
    registerVehicle(std::make_unique<omni_mav::Package>());
    registerVehicle(std::make_unique<planar_quadrotor::Package>());
  });
}

}  // namespace aerocosim
