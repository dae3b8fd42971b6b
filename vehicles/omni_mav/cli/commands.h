#pragma once
/// @file
/// The omni MAV's own commands (cosim/vehicle_commands.h): `aerocosim model omni_mav
/// accel|equilibrium|closed-loop` and `compare`'s phase-by-phase table of PJD1 and PJD2 runs.

#include "cosim/vehicle_commands.h"

namespace aerocosim::omni_mav {

class CommandHooks : public VehicleCommands {
 public:
  std::vector<VehicleCommand> addModelProbes(CLI::App& vehicle_model) const override;
  std::optional<int> printCompareTable(const std::string& table, const std::vector<nlohmann::json>& runs,
                                       bool json) const override;
};

}  // namespace aerocosim::omni_mav
