#pragma once
/// @file
/// The `vehicle:` section of a planar-quadrotor scenario (vehicle.type planar_quadrotor):
/// nominal parameters and limits (the PVTOL paper's Table III body), the true plant's seeded
/// deviations and the sensors' noise (Table IV values), sensor rates, the flatness-based
/// controller's gains and the reference's rest-to-rest moves.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cosim/scenario.h"
#include "cosim/vehicle.h"
#include "models/planar_quadrotor/params.h"

namespace aerocosim::planar_quadrotor {

/// The true plant's deviations from the nominal parameters, each drawn (seeded, stream
/// "plant.deviations") uniformly in [-pct, +pct] % of the nominal value (Table IV's mass and
/// inertia bounds).
struct Deviations {
  bool enabled = false;
  double mass_pct = 2.0;
  double inertia_pct = 10.0;
};

/// 3-sigma values of zero-mean Gaussian sensor noise (Table IV's PVTOL values), seeded
/// (stream "sensor.noise").
struct Noise {
  bool enabled = false;
  double position_m = 0.01;
  double velocity_mps = 0.02;
  double attitude_rad = 0.01;
  double rate_radps = 0.02;
};

/// Camera + IMU position and velocity, IMU attitude and gyro (the PVTOL's Sec. VIII-B rates).
struct SensorRates {
  double position_hz = 30.0;
  double attitude_hz = 500.0;
};

/// One output's outer loop: every closed-loop pole at -pole_radps (controller/outer_loop.h).
struct OutputLoop {
  double pole_radps = 5.0;
  bool integral = true;
};

struct ControllerConfig {
  OutputLoop x, z;
  double thrust_guard_n = 0.5;  ///< [N] u_t used in G^-1 is kept above this (det G = -u_t / (m^2 J))
};

/// A rest-to-rest move of one flat output (controller/planar_quadrotor/reference.h).
struct MoveConfig {
  std::string output = "x";  ///< x or z
  double t0_s = 0.0;
  double t1_s = 1.0;
  double delta = 0.0;  ///< [m] (z down: a negative delta climbs)
};

struct TrajectoryConfig {
  Eigen::Vector2d start{0.0, -1.0};  ///< [m] (x, z): where the plant starts, hovering
  std::vector<MoveConfig> moves;
};

class Config : public VehicleConfig {
 public:
  static constexpr const char* kType = "planar_quadrotor";

  Params params;  ///< nominal parameters; the controller knows only these
  Limits limits;
  Deviations deviations;
  Noise noise;
  SensorRates sensor_rates;
  ControllerConfig controller;
  TrajectoryConfig trajectory;

  std::string type() const override { return kType; }
  /// "deviated" when the true plant is off its nominal parameters, else "nominal".
  std::string variant() const override { return deviations.enabled ? "deviated" : "nominal"; }
  void write(FieldWriter& w) const override;

  /// Reads and validates the section; every error names the key.
  static std::shared_ptr<const Config> read(FieldReader& section, const Scenario& run);
};

/// The planar quadrotor's section of a scenario (throws std::logic_error for another vehicle's).
inline const Config& configOf(const Scenario& s) { return s.vehicleAs<Config>(); }

}  // namespace aerocosim::planar_quadrotor
