#pragma once
/// @file
/// The PVTOL's own commands (cosim/vehicle_commands.h): `aerocosim model pvtol_arm accel|energy`,
/// `aerocosim plan throw`, `compare`'s side-by-side table and `compare --table table-vi`.

#include "cosim/vehicle_commands.h"

namespace aerocosim::pvtol_arm {

class CommandHooks : public VehicleCommands {
 public:
  std::vector<VehicleCommand> addModelProbes(CLI::App& vehicle_model) const override;
  std::vector<VehicleCommand> addPlanners(CLI::App& plan) const override;
  std::vector<CompareTableInfo> compareTables() const override;
  std::optional<int> printCompareTable(const std::string& table, const std::vector<nlohmann::json>& runs,
                                       bool json) const override;
};

}  // namespace aerocosim::pvtol_arm
