#include "cosim/vehicle_registry.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>

namespace aerocosim {
namespace {

std::mutex& registryMutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, std::unique_ptr<Vehicle>>& registry() {
  static std::map<std::string, std::unique_ptr<Vehicle>> r;
  return r;
}

}  // namespace

void registerVehicle(std::unique_ptr<Vehicle> vehicle) {
  std::lock_guard<std::mutex> lock(registryMutex());
  const std::string type = vehicle->type();
  vehicle->declareChannels();
  if (!registry().emplace(type, std::move(vehicle)).second)
    throw std::logic_error("vehicle type registered twice: " + type);
}

const Vehicle* findVehicle(const std::string& type) {
  std::lock_guard<std::mutex> lock(registryMutex());
  const auto it = registry().find(type);
  return it == registry().end() ? nullptr : it->second.get();
}

std::vector<std::string> vehicleTypes() {
  std::lock_guard<std::mutex> lock(registryMutex());
  std::vector<std::string> v;
  for (const auto& [type, _] : registry()) v.push_back(type);
  return v;
}

}  // namespace aerocosim
