#pragma once
/// @file
/// The PVTOL's columns for `aerocosim export` and `report` (cosim/log_tabulator.h): the
/// canonical coordinates and rates of every case (theta1m and the spring empty for a rigid
/// joint), the system CoM and the end effector, the reference of the flat outputs held
/// between the controller's samples, and the tracking errors (reference minus truth, of P_M or
/// of the CoM as the law tracks). docs/export.md lists them.

#include <array>
#include <optional>
#include <utility>

#include <Eigen/Core>

#include "cosim/log_tabulator.h"
#include "cosim/reference_sample.h"
#include "models/pvtol_arm/model.h"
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
  /// x_o, z_o of a throw: the end effector until the release, then the object's flight.
  void fillObject(int64_t tick, const Points& pts, double* row);

  const Config& config_;
  Params truth_, grasped_;
  int64_t grasp_tick_ = -1;    ///< from the plant's grasp event: the link carries the object from here on
  ReferenceSample reference_;  ///< the latest REFERENCE, at each row's own time (cosim/reference_sample.h)
  double step_s_;
  int64_t release_tick_ = -1;  ///< from the plant's release event
  int64_t last_tick_ = -1;
  std::pair<Eigen::Vector2d, Eigen::Vector2d> last_end_effector_;       ///< P_E and its velocity at last_tick_
  std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> release_;  ///< ... at the release
};

}  // namespace aerocosim::pvtol_arm
