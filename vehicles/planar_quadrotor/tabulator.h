#pragma once
/// @file
/// The planar quadrotor's columns for `aerocosim export` and `report` (cosim/log_tabulator.h):
/// configuration and rates, the reference of the flat outputs and the attitude the flatness map
/// asks for (held between the controller's samples), and the tracking errors (reference minus
/// truth); its two sensor channels as tables.

#include <array>

#include "cosim/log_tabulator.h"
#include "cosim/reference_sample.h"
#include "vehicles/planar_quadrotor/config.h"

namespace aerocosim::planar_quadrotor {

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
  ReferenceSample reference_;  ///< x, z, theta: the latest reference, at each row's own time
};

}  // namespace aerocosim::planar_quadrotor
