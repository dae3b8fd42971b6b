#pragma once
/// @file
/// `aerocosim model pvtol_arm accel|energy`: evaluates the model at a given state, for debugging and
/// for cross-checks against other tools.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace aerocosim::pvtol_arm {

struct ModelProbeOptions {
  std::string case_name = "RC";
  std::vector<double> d1;    ///< x,z [m]; generic cases only
  std::optional<double> ke;  ///< [Nm/rad]; elastic cases only
  std::vector<double> q, qd, u;
  bool json = false;
};

/// "accel" prints qdd, "energy" the kinetic, potential and total energy; returns the exit code.
int modelProbe(const std::string& what, const ModelProbeOptions& o);

}  // namespace aerocosim::pvtol_arm
