#pragma once
/// @file
/// What only one vehicle offers on the command line, behind the seam: probes of its model
/// (`aerocosim model <type> ...`), its planners (`aerocosim plan ...`) and its comparison tables
/// (`aerocosim compare`). Every part is optional (the defaults offer nothing), so `tools/` names
/// no vehicle: it asks the registry (cosim/vehicle_registry.h) for each vehicle's commands.
/// The commands live apart from the package (vehicles/<type>/cli/, a library only the
/// `aerocosim` tool links), so the processes never link what only a command needs (IPOPT).

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace CLI {
class App;
}

namespace aerocosim {

/// A subcommand a vehicle added, and what runs it once the command line is parsed: the exit
/// code (0 done, 1 failed, 2 bad input).
struct VehicleCommand {
  CLI::App* command = nullptr;
  std::function<int()> run;
};

/// A table of `aerocosim compare --table NAME`.
struct CompareTableInfo {
  std::string name;         ///< e.g. "table-vi"
  std::string description;  ///< one line for --help
};

class VehicleCommands {
 public:
  virtual ~VehicleCommands() = default;
  /// The vehicle's probes, each a subcommand of `vehicle_model` (`aerocosim model <type>`).
  virtual std::vector<VehicleCommand> addModelProbes(CLI::App& vehicle_model) const { return {}; }
  /// The vehicle's planners, each a subcommand of `aerocosim plan`.
  virtual std::vector<VehicleCommand> addPlanners(CLI::App& plan) const { return {}; }
  /// The named tables `compare --table NAME` offers for this vehicle's runs.
  virtual std::vector<CompareTableInfo> compareTables() const { return {}; }
  /// Prints the comparison of runs of this vehicle (analyze's metrics, each with "run" = its
  /// directory): table "" is the side-by-side table `compare` prints by default, others are
  /// those of compareTables(). Returns the exit code, or nullopt where the vehicle has no such
  /// table (the tool then prints its generic one).
  virtual std::optional<int> printCompareTable(const std::string& table, const std::vector<nlohmann::json>& runs,
                                               bool json) const {
    return std::nullopt;
  }
};

/// Adds a vehicle's commands (a second set for the same type is a logic error).
void registerVehicleCommands(const std::string& type, std::unique_ptr<VehicleCommands> commands);
/// The commands of a vehicle type, or nullptr (a vehicle without any).
const VehicleCommands* findVehicleCommands(const std::string& type);

}  // namespace aerocosim
