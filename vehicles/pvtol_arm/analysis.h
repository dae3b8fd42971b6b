#pragma once
/// @file
/// The PVTOL part of `aerocosim analyze`: tracking errors of the flat outputs (of P_M, or of
/// the system CoM for the RG/EG laws) against the reference, peak link / motor / PVTOL rates,
/// spring deflection and elastic energy; for a throw (vehicle.throw), the distance the object
/// flew past the end effector (the plant's landing event) against the plan's.

#include <array>
#include <unordered_map>
#include <vector>

#include "cosim/vehicle.h"
#include "models/pvtol_arm/params.h"

namespace aerocosim::pvtol_arm {

class Analyzer : public LogAnalyzer {
 public:
  explicit Analyzer(const Scenario& s);
  void onPlantState(const plant_state_t& state) override;
  void onMessage(const std::string& channel, const void* data, int size) override;
  void finish(nlohmann::json& metrics) override;
  std::string humanSummary(const nlohmann::json& metrics) const override;

 private:
  Params truth_;
  std::unordered_map<int64_t, std::vector<double>> truth_q_;  ///< tick -> q
  std::unordered_map<int64_t, std::array<double, 3>> reference_;
  bool center_of_mass_ = false;
  int64_t controller_period_ticks_ = 1, last_tick_ = 0;
  double step_s_ = 0.001;
  double peak_link_rate_ = 0, peak_motor_rate_ = 0, peak_pvtol_rate_ = 0;
  double peak_deflection_ = 0, peak_elastic_energy_ = 0;
  std::string task_;  ///< tracking, swing, grasp or throw (Table VI's columns)
  bool throwing_ = false, released_ = false, landed_ = false;
  double planned_throw_m_ = 0, throw_m_ = 0;
};

}  // namespace aerocosim::pvtol_arm
