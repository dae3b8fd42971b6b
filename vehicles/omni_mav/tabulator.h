#pragma once
/// @file
/// The omni MAV's columns for `aerocosim export` and `report` (cosim/log_tabulator.h): the base
/// pose (position, quaternion and the Sec. V roll-pitch-yaw angles), the joints, the velocities,
/// the propellers' tilt, the thrust ratio and the actuator noise, the controller's set-point
/// held between its samples, and the position and attitude errors. docs/export.md lists them.

#include <array>

#include "cosim/log_tabulator.h"
#include "models/omni_mav/params.h"
#include "vehicles/omni_mav/config.h"

namespace aerocosim::omni_mav {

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
  Params truth_;
  bool have_setpoint_ = false;
  int phase_ = 0;
  std::array<double, 3> p_ref_{};
  std::array<double, 4> quat_ref_{};
  double det_d2_ = 0.0;
  bool guard_active_ = false;
};

}  // namespace aerocosim::omni_mav
