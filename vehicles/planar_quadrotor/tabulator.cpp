#include "vehicles/planar_quadrotor/tabulator.h"

#include <cmath>
#include <limits>

#include "aerocosim/reference_t.hpp"
#include "aerocosim/sensor_attitude_t.hpp"
#include "aerocosim/sensor_position_t.hpp"

#include "cosim/run_log.h"  // decodeChecked: logged bytes are not trusted
#include "vehicles/planar_quadrotor/channels.h"

namespace aerocosim::planar_quadrotor {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The row's layout (columns() says the same, in this order).
enum Col {
  kX,
  kZ,
  kTheta,
  kXDot,
  kZDot,
  kThetaDot,
  kXRef,
  kZRef,
  kThetaRef,
  kXRefDot,
  kZRefDot,
  kEx,
  kEz,
  kEp,
  kETheta,
  kColumns
};

/// Half the body's span drawn in the sketch [m] (Table III gives no size; the PVTOL sketch's).
constexpr double kBodyHalfSpan = 0.15;
/// Length of the thrust axis drawn from the CoM [m].
constexpr double kThrustAxis = 0.1;

}  // namespace

Tabulator::Tabulator(const Scenario& s) : config_(configOf(s)) {}

std::vector<LogTabulator::Column> Tabulator::columns() const {
  return {
      {"x", "m", "body CoM, x (NED plane x-z)"},
      {"z", "m", "body CoM, z (down)"},
      {"theta", "rad", "attitude; the thrust points along -[sin theta, cos theta]"},
      {"x_dot", "m/s", "rate of x"},
      {"z_dot", "m/s", "rate of z"},
      {"theta_dot", "rad/s", "angular velocity"},
      {"x_ref", "m",
       "reference of the flat output x, at the row's time (between the controller's samples: the latest one's Taylor "
       "polynomial)"},
      {"z_ref", "m", "reference of the flat output z"},
      {"theta_ref", "rad", "the attitude the flatness map asks for along the reference"},
      {"x_ref_dot", "m/s", "first derivative of x_ref"},
      {"z_ref_dot", "m/s", "first derivative of z_ref"},
      {"e_x", "m", "x_ref - x"},
      {"e_z", "m", "z_ref - z"},
      {"e_p", "m", "position error norm sqrt(e_x^2 + e_z^2)"},
      {"e_theta", "rad", "theta_ref - theta"},
  };
}

std::vector<LogTabulator::SensorChannel> Tabulator::sensorChannels() const {
  const SensorRates& r = config_.sensor_rates;
  return {
      {vehicle_channels::kPosition,
       r.position_hz,
       {{"x", "m", "body CoM, x (camera + IMU)"},
        {"z", "m", "body CoM, z (down)"},
        {"x_dot", "m/s", "its velocity, x"},
        {"z_dot", "m/s", "its velocity, z"}}},
      {vehicle_channels::kAttitude,
       r.attitude_hz,
       {{"theta", "rad", "attitude (IMU)"}, {"theta_dot", "rad/s", "angular velocity (gyro)"}}},
  };
}

void Tabulator::onMessage(const std::string& channel, const void* data, int size) {
  if (channel != vehicle_channels::kReference) return;
  reference_t r;
  if (!decodeChecked(data, size, r)) return;
  reference_.set(r);
}

void Tabulator::fillRow(const plant_state_t& s, double* row) {
  for (int i = 0; i < kColumns; ++i) row[i] = kNaN;
  if (s.nq != 3 || s.nv != 3) return;  // not this vehicle's state: every column empty
  for (int i = 0; i < 3; ++i) {
    row[kX + i] = s.q[i];
    row[kXDot + i] = s.v[i];
  }
  if (!reference_.valid()) return;
  const int64_t t_ns = s.header.sim_time_ns;
  for (int i = 0; i < 3; ++i) row[kXRef + i] = reference_.at(i, t_ns);  // x, z, theta
  for (int i = 0; i < 2; ++i) row[kXRef + 3 + i] = reference_.rateAt(i, t_ns);
  row[kEx] = row[kXRef] - s.q[0];
  row[kEz] = row[kXRef + 1] - s.q[1];
  row[kEp] = std::hypot(row[kEx], row[kEz]);
  row[kETheta] = row[kXRef + 2] - s.q[2];
}

bool Tabulator::sensorRow(const std::string& channel, const void* data, int size, double* row) const {
  if (channel == vehicle_channels::kPosition) {
    sensor_position_t m;
    if (!decodeChecked(data, size, m)) return false;
    row[0] = m.p[0], row[1] = m.p[1], row[2] = m.v[0], row[3] = m.v[1];
    return true;
  }
  if (channel == vehicle_channels::kAttitude) {
    sensor_attitude_t m;
    if (!decodeChecked(data, size, m)) return false;
    row[0] = m.theta1, row[1] = m.theta1_dot;
    return true;
  }
  return false;
}

std::vector<LogTabulator::Panel> Tabulator::panels() const {
  return {
      {"outputs", "x of the body CoM and its reference", "m", {"x", "x_ref"}},
      {"outputs", "z of the body CoM and its reference (down)", "m", {"z", "z_ref"}},
      {"outputs", "attitude and the flatness map's", "rad", {"theta", "theta_ref"}},
      {"errors", "position errors (reference minus truth)", "m", {"e_x", "e_z", "e_p"}},
      {"rates", "angular velocity", "rad/s", {"theta_dot"}},
  };
}

std::vector<LogTabulator::Limit> Tabulator::inputLimits() const {
  const Limits& L = config_.limits;
  return {{"u_t", L.thrust_min_n, L.thrust_max_n}, {"u_r", -L.torque_max_nm, L.torque_max_nm}};
}

std::vector<LogTabulator::Mode> Tabulator::modes() const { return {}; }  // a rigid body: no vibration mode

LogTabulator::SketchPlane Tabulator::sketchPlane() const { return {"x [m]", "z [m] (down)", true}; }

std::vector<LogTabulator::Segment> Tabulator::sketch(const double* row) const {
  if (std::isnan(row[kX])) return {};
  const double x = row[kX], z = row[kZ], s = std::sin(row[kTheta]), c = std::cos(row[kTheta]);
  // The thrust axis first: it starts at the CoM, whose path the report draws under the sketch
  // (the start of the first segment). The thrust acts along -R e2 = -(s, c); the body along R e1 = (c, -s).
  return {{x, z, x - kThrustAxis * s, z - kThrustAxis * c, 2},
          {x - kBodyHalfSpan * c, z + kBodyHalfSpan * s, x + kBodyHalfSpan * c, z - kBodyHalfSpan * s, 0}};
}

}  // namespace aerocosim::planar_quadrotor
