#pragma once
/// @file
/// The vehicle part of `aerocosim export` and `aerocosim report` (cosim/vehicle.h): a vehicle's
/// logs as tables. It names its columns of the per-tick table (the same for every case of the
/// vehicle, NaN where a quantity does not apply, so files of a rigid and an elastic run line up),
/// fills one row per PLANT_STATE from the truth and from what its controller published last
/// (references held between their samples), names its sensor channels and their columns, and
/// tells the report what to draw: which columns share a panel, the inputs' limits, the modes the
/// sampling must resolve, and a sketch of the vehicle at one instant.
/// The vehicle-free columns (time, inputs, energies, work) are the tools' own (tools/analysis/run_series.h).

#include <string>
#include <vector>

#include "aerocosim/plant_state_t.hpp"

namespace aerocosim {

class LogTabulator {
 public:
  /// A column: name without unit ("x_m"), SI unit ("m", "rad/s", "-" for none), one line of meaning.
  struct Column {
    std::string name, unit, description;
  };
  struct SensorChannel {
    std::string channel;          ///< e.g. "SENSOR_POSITION"
    double rate_hz;               ///< configured sampling rate
    std::vector<Column> columns;  ///< after the tools' t and tick columns
  };
  /// A panel of the report: columns of this table drawn against time, in one unit.
  struct Panel {
    /// The report's section: "outputs", "errors" or "rates" (the tools' own sections), or the
    /// heading of a section of the vehicle's own ("Spring deflection and energy").
    std::string key;
    std::string title;
    std::string unit;
    /// Names of columns (the vehicle's or the tools' own), or "CHANNEL/column": a sensor
    /// channel's samples, drawn as points beside the truth.
    std::vector<std::string> columns;
  };
  /// An input's hard limits, drawn with it.
  struct Limit {
    std::string input;  ///< the input's name without unit ("u_t")
    double lo, hi;
  };
  /// A vibration mode the sensors and the controller must resolve (e.g. the elastic joint's).
  struct Mode {
    std::string name;
    double frequency_hz;
    std::string how;  ///< how it was obtained, for the reader
  };
  /// One line of the stroboscopic sketch, in the sketch's plane [m].
  struct Segment {
    double x0, y0, x1, y1;
    int part;  ///< 0 body, 1 arm or link, 2 end effector / propeller axis, 3 a free body (a thrown object)
  };

  virtual ~LogTabulator() = default;
  virtual std::vector<Column> columns() const = 0;
  virtual std::vector<SensorChannel> sensorChannels() const = 0;
  /// Every logged message but PLANT_STATE, in log order (references, set-points).
  virtual void onMessage(const std::string& channel, const void* data, int size) = 0;
  /// The row of this state: columns().size() values, NaN where a quantity does not apply or
  /// is not known yet (no reference published before this tick).
  virtual void fillRow(const plant_state_t& state, double* row) = 0;
  /// A sensor message as a row of its channel's columns; false if it cannot be decoded.
  virtual bool sensorRow(const std::string& channel, const void* data, int size, double* row) const = 0;

  virtual std::vector<Panel> panels() const = 0;
  virtual std::vector<Limit> inputLimits() const = 0;
  virtual std::vector<Mode> modes() const = 0;
  /// Axis labels of the sketch's plane, e.g. {"x [m]", "z [m], down"}; the y axis points down when flip_y.
  struct SketchPlane {
    std::string x_label, y_label;
    bool flip_y;
  };
  virtual SketchPlane sketchPlane() const = 0;
  /// The vehicle at one tick, from a row of this table (as fillRow wrote it).
  virtual std::vector<Segment> sketch(const double* row) const = 0;
};

}  // namespace aerocosim
