#pragma once
/// @file
/// The omni MAV part of `aerocosim analyze`: for the whole run and for each set-point phase,
/// the position and attitude errors at its end, and over its last 5 s the mean thrust ratio
/// sum f / (m_tot g) (1 = no internal force, Def. 1) and the propellers' tilt from the vertical
/// two ways: the steady tilt (the angle of each propeller's mean thrust axis over the window from
/// the vertical, the largest of the four; what "propellers vertical at steady state" means under
/// actuator noise, which makes the axes wander about their mean) and the mean over the window of
/// the instantaneous largest tilt (which includes that wander).

#include <array>
#include <deque>
#include <vector>

#include <Eigen/Core>

#include "cosim/vehicle.h"
#include "vehicles/omni_mav/config.h"

namespace aerocosim::omni_mav {

class Analyzer : public LogAnalyzer {
 public:
  static constexpr double kWindowS = 5.0;  ///< [s] the "steady state" window at a phase's end
  explicit Analyzer(const Scenario& s);
  void onPlantState(const plant_state_t& state) override;
  void onMessage(const std::string& channel, const void* data, int size) override;
  void finish(nlohmann::json& metrics) override;
  std::string humanSummary(const nlohmann::json& metrics) const override;

 private:
  struct Sample {
    double t, thrust_ratio, max_tilt;
    std::vector<double> q_t, q5;
    std::array<Eigen::Vector3d, 4> axes;  ///< unit thrust directions, world
    Eigen::Vector3d p;
    Eigen::Matrix3d R;
  };
  struct PhaseResult {
    bool seen = false;
    Eigen::Vector3d p0;  ///< where the phase started
    Eigen::Matrix3d R0;
    Sample last;
    std::deque<Sample> window;
    /// Sums of the squared errors against the phase's set-point over its samples (RMS).
    double position_sq = 0.0, attitude_sq = 0.0;
    int64_t samples = 0;
  };
  /// How far past the phase's own step a sample is: the position error beyond the distance from
  /// the phase's start to its set-point [m], the attitude error beyond that rotation [rad]. A
  /// vehicle that converges stays at or below 0; one that diverges grows past the limits.
  struct Excess {
    double t, position_m, attitude_rad;
    int phase;
  };

  const Config& config_;
  std::vector<PhaseResult> phases_;
  std::vector<Excess> excess_;
};

}  // namespace aerocosim::omni_mav
