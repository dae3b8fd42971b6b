#include "cosim/vehicle_commands.h"

#include <map>
#include <mutex>
#include <stdexcept>

namespace aerocosim {
namespace {

std::mutex& commandsMutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, std::unique_ptr<VehicleCommands>>& commandsByType() {
  static std::map<std::string, std::unique_ptr<VehicleCommands>> r;
  return r;
}

}  // namespace

void registerVehicleCommands(const std::string& type, std::unique_ptr<VehicleCommands> commands) {
  std::lock_guard<std::mutex> lock(commandsMutex());
  if (!commandsByType().emplace(type, std::move(commands)).second)
    throw std::logic_error("vehicle commands registered twice: " + type);
}

const VehicleCommands* findVehicleCommands(const std::string& type) {
  std::lock_guard<std::mutex> lock(commandsMutex());
  const auto it = commandsByType().find(type);
  return it == commandsByType().end() ? nullptr : it->second.get();
}

}  // namespace aerocosim
