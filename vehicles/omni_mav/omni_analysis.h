#pragma once
/// @file
/// The omni MAV part of `aerocosim analyze`: for the whole run and for each set-point phase,
/// the position and attitude errors at its end, and over its last 5 s the mean thrust ratio
/// sum f / (m_tot g) (1 = no internal force, Def. 1) and the mean propeller tilt from the vertical.

#include <Eigen/Core>
#include <deque>
#include <vector>

#include "cosim/vehicle.h"
#include "vehicles/omni_mav/omni_config.h"

namespace aerocosim {

class OmniAnalyzer : public LogAnalyzer {
 public:
  static constexpr double kWindowS = 5.0;  ///< [s] the "steady state" window at a phase's end
  explicit OmniAnalyzer(const Scenario& s);
  void onPlantState(const plant_state_t& state) override;
  void onMessage(const std::string& channel, const void* data, int size) override;
  void finish(nlohmann::json& metrics) override;
  std::string humanSummary(const nlohmann::json& metrics) const override;

 private:
  struct Sample {
    double t, thrust_ratio, max_tilt;
    std::vector<double> q_t, q5;
    Eigen::Vector3d p;
    Eigen::Matrix3d R;
  };
  struct PhaseResult {
    bool seen = false;
    Sample last;
    std::deque<Sample> window;
  };

  const OmniConfig& config_;
  std::vector<PhaseResult> phases_;
};

}  // namespace aerocosim
