#pragma once
/// @file
/// The planar quadrotor's part of `aerocosim analyze`: tracking errors of the flat outputs
/// (x, z) and of the position against the reference of the same tick, RMS and max; the effort
/// beyond the generic integral of u^2 (peak and lowest thrust, peak torque, each with its ratio
/// to the limit) and the peak attitude and rate the manoeuvre took.

#include <array>

#include "cosim/tick_samples.h"
#include "cosim/vehicle.h"
#include "models/planar_quadrotor/params.h"

namespace aerocosim::planar_quadrotor {

class Analyzer : public LogAnalyzer {
 public:
  explicit Analyzer(const Scenario& s);
  void onPlantState(const plant_state_t& state) override;
  void onMessage(const std::string& channel, const void* data, int size) override;
  void finish(nlohmann::json& metrics) override;
  std::string humanSummary(const nlohmann::json& metrics) const override;

 private:
  Limits limits_;
  int64_t controller_period_ticks_ = 1, last_tick_ = 0;
  double step_s_ = 0.001;
  TickSamples<std::array<double, 3>> truth_;      ///< tick -> (x, z, theta)
  TickSamples<std::array<double, 2>> reference_;  ///< tick -> (x_ref, z_ref)
  double peak_thrust_ = 0.0, lowest_thrust_ = 0.0, peak_torque_ = 0.0;
  double peak_theta_ = 0.0, peak_theta_dot_ = 0.0;
  bool any_state_ = false;
};

}  // namespace aerocosim::planar_quadrotor
