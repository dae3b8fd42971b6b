#pragma once
/// @file
/// The PVTOL part of `aerocosim analyze`: tracking errors of the flat outputs (of P_M, or of
/// the system CoM for the RG/EG laws) against the reference, peak link / motor / PVTOL rates,
/// spring deflection and elastic energy; for a throw (vehicle.throw), the distance the object
/// flew past the end effector (the plant's landing event) against the plan's.

#include <array>
#include <vector>

#include "cosim/tick_samples.h"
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
  int nq_ = 0;                                    ///< the states' q size (4 rigid, 5 elastic): the first one's
  TickSamples<std::array<double, 5>> truth_q_;    ///< tick -> q (its first nq_)
  TickSamples<std::array<double, 3>> reference_;  ///< tick -> (y1, y2, theta12) wanted
  bool center_of_mass_ = false;
  int64_t controller_period_ticks_ = 1, last_tick_ = 0;  ///< (the period of REFERENCE)
  double step_s_ = 0.001;
  double peak_link_rate_ = 0, peak_motor_rate_ = 0, peak_pvtol_rate_ = 0;
  double peak_deflection_ = 0, peak_elastic_energy_ = 0;
  std::string task_;  ///< tracking, swing, grasp or throw (Table VI's columns)
  bool throwing_ = false, released_ = false, landed_ = false;
  double planned_throw_m_ = 0, throw_m_ = 0;
};

}  // namespace aerocosim::pvtol_arm
