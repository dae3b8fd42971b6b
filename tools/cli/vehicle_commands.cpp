#include "tools/cli/vehicle_commands.h"

#include "cosim/vehicle_commands.h"
#include "cosim/vehicle_registry.h"

namespace aerocosim {

void registerVehicleHookCommands(CLI::App& app, Commands& commands) {
  auto* plan = app.add_subcommand("plan", "optimal trajectories of a vehicle (each vehicle's planners)");
  plan->require_subcommand(1);
  auto* model = app.add_subcommand("model", "probe a vehicle's model: `aerocosim model TYPE --help` lists its probes");
  model->require_subcommand(1);
  for (const auto& type : vehicleTypes()) {
    const VehicleCommands* vehicle = findVehicleCommands(type);
    if (!vehicle) continue;
    for (auto& c : vehicle->addPlanners(*plan)) commands.push_back({c.command, std::move(c.run)});
    auto* vehicle_model = model->add_subcommand(type, findVehicle(type)->description());
    vehicle_model->require_subcommand(1);
    auto probes = vehicle->addModelProbes(*vehicle_model);
    if (probes.empty()) model->remove_subcommand(vehicle_model);
    for (auto& c : probes) commands.push_back({c.command, std::move(c.run)});
  }
}

}  // namespace aerocosim
