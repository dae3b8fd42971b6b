#pragma once
/// @file
/// The vehicles a build knows, by `vehicle.type`. Each vehicle package adds one line to
/// vehicles/builtin_vehicles.cpp; nothing in the runtime names a vehicle.

#include <memory>
#include <string>
#include <vector>

#include "cosim/vehicle.h"

namespace aerocosim {

/// Adds a vehicle (a second one with the same type is a logic error).
void registerVehicle(std::unique_ptr<Vehicle> vehicle);
/// The vehicle of a type, or nullptr.
const Vehicle* findVehicle(const std::string& type);
/// Registered types, sorted.
std::vector<std::string> vehicleTypes();

}  // namespace aerocosim
