#pragma once
/// @file
/// The PVTOL's columns for `aerocosim export` and `report` (cosim/log_tabulator.h): the
/// canonical coordinates and rates of every case (theta1m and the spring empty for a rigid
/// joint), the system CoM and the end effector, the reference of the flat outputs held
/// between the controller's samples, and the tracking errors (reference minus truth, of P_M or
/// of the CoM as the law tracks). docs/export.md lists them.

#include <array>

#include <Eigen/Core>

#include "cosim/log_tabulator.h"
#include "models/pvtol_arm/params.h"
#include "vehicles/pvtol_arm/config.h"

namespace aerocosim::pvtol_arm {

class Tabulator : public LogTabulator {
 public:
  explicit Tabulator(const Scenario& s);
  std::vector<Column> columns() const override;
  std::vector<SensorChannel> sensorChannels() const override;
  void onMessage(const std::string& channel, const void* data, int size) override;
  void fillRow(const plant_state_t& state, double* row) override;
  bool sensorRow(const std::string& channel, const void* data, int size, double* row) const override;
  std::vector<Panel> panels() const override;
  std::vector<Limit> inputLimits() const override;
  std::vector<Mode> modes() const override;
  SketchPlane sketchPlane() const override;
  std::vector<Segment> sketch(const double* row) const override;

 private:
  const Config& config_;
  Params truth_, grasped_;
  int64_t grasp_tick_ = -1;  ///< from the plant's grasp event: the link carries the object from here on
  bool have_reference_ = false;
  bool reference_com_ = false;
  std::array<double, 6> reference_{};  ///< y and y' of the latest REFERENCE (zero-order hold)
  double step_s_;
};

}  // namespace aerocosim::pvtol_arm
