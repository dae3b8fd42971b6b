#include "vehicles/pvtol_arm/tabulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "aerocosim/event_t.hpp"
#include "aerocosim/reference_t.hpp"
#include "aerocosim/sensor_attitude_t.hpp"
#include "aerocosim/sensor_joint_t.hpp"
#include "aerocosim/sensor_position_t.hpp"

#include "cosim/channels.h"
#include "cosim/run_log.h"  // decodeChecked: logged bytes are not trusted
#include "models/pvtol_arm/grasp.h"
#include "models/pvtol_arm/model.h"
#include "vehicles/pvtol_arm/channels.h"
#include "vehicles/pvtol_arm/elastic_mode.h"
#include "vehicles/pvtol_arm/true_parameters.h"

namespace aerocosim::pvtol_arm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The row's layout (columns() says the same, in this order).
enum Col {
  kXm,
  kZm,
  kTheta1,
  kTheta12,
  kTheta1m,
  kXmDot,
  kZmDot,
  kTheta1Dot,
  kTheta12Dot,
  kTheta1mDot,
  kXc,
  kZc,
  kXe,
  kZe,
  kDeflection,
  kSpringTorque,
  kObjectHeld,
  kRefPoint,
  kXRef,
  kZRef,
  kTheta12Ref,
  kXRefDot,
  kZRefDot,
  kTheta12RefDot,
  kEx,
  kEz,
  kETheta12,
  kEp,
  kXo,
  kZo,
  kXc1,
  kZc1,
  kTheta2,
  kColumns
};

/// Half the PVTOL body's span drawn in the sketch [m] (Table III gives no size; the paper's Fig. 9 scale).
constexpr double kBodyHalfSpan = 0.15;

}  // namespace

Tabulator::Tabulator(const Scenario& s)
    : config_(configOf(s)),
      truth_(trueParameters(s)),
      grasped_(pvtol_arm::withGraspedObject(truth_, config_.grasp.object_mass_kg)),
      step_s_(s.stepSeconds()) {}

std::vector<LogTabulator::Column> Tabulator::columns() const {
  const std::vector<Column> c = {
      {"x_m", "m", "joint point P_M, x (NED plane x-z)"},
      {"z_m", "m", "joint point P_M, z (down)"},
      {"theta1", "rad", "PVTOL attitude (absolute)"},
      {"theta12", "rad", "link angle (absolute)"},
      {"theta1m", "rad", "motor angle (absolute); elastic joint only"},
      {"x_m_dot", "m/s", "rate of x_m"},
      {"z_m_dot", "m/s", "rate of z_m"},
      {"theta1_dot", "rad/s", "PVTOL angular velocity"},
      {"theta12_dot", "rad/s", "link angular velocity"},
      {"theta1m_dot", "rad/s", "motor angular velocity; elastic joint only"},
      {"x_c", "m", "system centre of mass p_c, x (true parameters, the object once held)"},
      {"z_c", "m", "system centre of mass p_c, z"},
      {"x_e", "m", "end effector P_E, x"},
      {"z_e", "m", "end effector P_E, z"},
      {"spring_deflection", "rad", "theta12 - theta1m; elastic joint only"},
      {"spring_torque", "Nm", "k_e (theta12 - theta1m), on the link with a minus sign; elastic joint only"},
      {"object_held", "-", "1 once the end effector holds the grasped object"},
      {"ref_point", "-", "which point the reference is of: 0 the joint P_M (RC, EC laws), 1 the system CoM (RG, EG)"},
      {"x_ref", "m",
       "reference of the flat output x (of ref_point), at the row's time (between the controller's samples: the latest "
       "one's Taylor polynomial)"},
      {"z_ref", "m", "reference of the flat output z"},
      {"theta12_ref", "rad", "reference of the link angle"},
      {"x_ref_dot", "m/s", "its first derivative"},
      {"z_ref_dot", "m/s", "its first derivative"},
      {"theta12_ref_dot", "rad/s", "its first derivative"},
      {"e_x", "m", "x_ref minus the true x of ref_point"},
      {"e_z", "m", "z_ref minus the true z of ref_point"},
      {"e_theta12", "rad", "theta12_ref - theta12"},
      {"e_p", "m", "position error norm sqrt(e_x^2 + e_z^2)"},
      {"x_o", "m", "the thrown object, x: at the end effector until the release, then its ballistic flight"},
      {"z_o", "m", "the thrown object, z (down), to the ground z_g where it stays; empty without a throw"},
      {"x_c1", "m", "PVTOL body origin P_C1, x: what the camera measures"},
      {"z_c1", "m", "P_C1, z (down)"},
      {"theta2", "rad", "link angle relative to the PVTOL, theta12 - theta1: what the encoder measures"},
  };
  return c;
}

std::vector<LogTabulator::SensorChannel> Tabulator::sensorChannels() const {
  const SensorRates& r = config_.sensor_rates;
  return {
      {vehicle_channels::kSensorPosition,
       r.position_hz,
       {{"x_c1", "m", "PVTOL body origin P_C1, x (camera + IMU)"},
        {"z_c1", "m", "P_C1, z (down)"},
        {"x_c1_dot", "m/s", "its velocity, x"},
        {"z_c1_dot", "m/s", "its velocity, z"}}},
      {vehicle_channels::kSensorAttitude,
       r.attitude_hz,
       {{"theta1", "rad", "PVTOL attitude (IMU)"}, {"theta1_dot", "rad/s", "PVTOL angular velocity (gyro)"}}},
      {vehicle_channels::kSensorJoint,
       r.joint_hz,
       {{"theta2", "rad", "link angle relative to the PVTOL (encoder)"},
        {"theta2_dot", "rad/s", "its rate"},
        {"theta_m", "rad", "motor angle relative to the PVTOL; elastic joint only"},
        {"theta_m_dot", "rad/s", "its rate; elastic joint only"}}},
  };
}

void Tabulator::onMessage(const std::string& channel, const void* data, int size) {
  if (channel == vehicle_channels::kReference) {
    reference_t r;
    if (!decodeChecked(data, size, r)) return;
    reference_.set(r);
  } else if (channels::startsWith(channel, channels::kEventPrefix)) {
    event_t e;
    if (!decodeChecked(data, size, e)) return;
    if (e.kind == "grasp" && grasp_tick_ < 0) grasp_tick_ = e.header.tick;
    if (e.kind == "release" && release_tick_ < 0 && config_.throwing.enabled) {
      release_tick_ = e.header.tick;
      // The plant releases after the step that ends on this tick, from the state logged on it:
      // the row of that tick, if it came before the event.
      if (last_tick_ == release_tick_) release_ = last_end_effector_;
    }
  }
}

void Tabulator::fillObject(int64_t tick, const Points& pts, double* row) {
  last_tick_ = tick;
  last_end_effector_ = {pts.p_e, pts.v_e};
  if (release_tick_ >= 0 && tick == release_tick_ && !release_) release_ = last_end_effector_;
  if (release_tick_ < 0 || tick <= release_tick_ || !release_) {
    row[kXo] = pts.p_e.x();
    row[kZo] = pts.p_e.y();
    return;
  }
  // The plant's flight (NED, z down, no drag): z_e + vz s + g s^2 / 2 until z reaches z_g.
  const Eigen::Vector2d p0 = release_->first, v0 = release_->second;
  const double g = truth_.g, z_ground = config_.throwing.loaded->z_ground_m;
  const double landing_s = (-v0.y() + std::sqrt(v0.y() * v0.y() + 2.0 * g * (z_ground - p0.y()))) / g;
  const double s = std::min(static_cast<double>(tick - release_tick_) * step_s_, landing_s);
  row[kXo] = p0.x() + v0.x() * s;
  row[kZo] = p0.y() + v0.y() * s + 0.5 * g * s * s;
}

void Tabulator::fillRow(const plant_state_t& s, double* row) {
  for (int i = 0; i < kColumns; ++i) row[i] = kNaN;
  const int n = s.nq;
  if (n < 4 || s.nv != n) return;  // not a PVTOL state: every column empty
  for (int i = 0; i < n; ++i) {
    row[kXm + i] = s.q[i];
    row[kXmDot + i] = s.v[i];
  }
  const bool held = grasp_tick_ >= 0 && s.header.tick >= grasp_tick_;
  const Params& p = held ? grasped_ : truth_;
  const Eigen::Map<const Eigen::VectorXd> q(s.q.data(), n), qd(s.v.data(), n);
  const pvtol_arm::Points pts = pvtol_arm::points(p, q, qd);
  row[kXc] = pts.p_c.x();
  row[kZc] = pts.p_c.y();
  row[kXe] = pts.p_e.x();
  row[kZe] = pts.p_e.y();
  row[kXc1] = pts.p_c1.x();
  row[kZc1] = pts.p_c1.y();
  row[kTheta2] = s.q[3] - s.q[2];
  if (n == 5 && s.n_extra >= 2) {
    row[kDeflection] = s.extra[0];
    row[kSpringTorque] = s.extra[1];
  }
  row[kObjectHeld] = held ? 1.0 : 0.0;
  if (config_.throwing.enabled && config_.throwing.loaded) fillObject(s.header.tick, pts, row);
  if (!reference_.valid()) return;
  row[kRefPoint] = reference_.centerOfMass() ? 1.0 : 0.0;
  const int64_t t_ns = s.header.sim_time_ns;
  for (int i = 0; i < 3; ++i) {
    row[kXRef + i] = reference_.at(i, t_ns);
    row[kXRefDot + i] = reference_.rateAt(i, t_ns);
  }
  const Eigen::Vector2d y = reference_.centerOfMass() ? pts.p_c : pts.p_m;
  row[kEx] = row[kXRef] - y.x();
  row[kEz] = row[kXRef + 1] - y.y();
  row[kETheta12] = row[kXRef + 2] - s.q[3];
  row[kEp] = std::hypot(row[kEx], row[kEz]);
}

bool Tabulator::sensorRow(const std::string& channel, const void* data, int size, double* row) const {
  if (channel == vehicle_channels::kSensorPosition) {
    sensor_position_t m{};
    if (!decodeChecked(data, size, m)) return false;
    row[0] = m.p[0], row[1] = m.p[1], row[2] = m.v[0], row[3] = m.v[1];
    return true;
  }
  if (channel == vehicle_channels::kSensorAttitude) {
    sensor_attitude_t m{};
    if (!decodeChecked(data, size, m)) return false;
    row[0] = m.theta1, row[1] = m.theta1_dot;
    return true;
  }
  if (channel == vehicle_channels::kSensorJoint) {
    sensor_joint_t m{};  // (zeroed: the compiler cannot see that a failed decode returns first)
    if (!decodeChecked(data, size, m)) return false;
    row[0] = m.theta2, row[1] = m.theta2_dot;
    row[2] = m.has_motor ? m.theta_m : kNaN;
    row[3] = m.has_motor ? m.theta_m_dot : kNaN;
    return true;
  }
  return false;
}

std::vector<LogTabulator::Panel> Tabulator::panels() const {
  const bool com = config_.referenceIsCenterOfMass();
  const std::string point = com ? "system CoM p_c" : "joint P_M";
  std::vector<Panel> p = {
      {"outputs", "x of the " + point + " and its reference", "m", {com ? "x_c" : "x_m", "x_ref"}},
      {"outputs", "z of the " + point + " and its reference (down)", "m", {com ? "z_c" : "z_m", "z_ref"}},
      {"outputs", "link angle and its reference", "rad", {"theta12", "theta12_ref"}},
      {"errors", "position errors (reference minus truth)", "m", {"e_x", "e_z", "e_p"}},
      {"errors", "link angle error", "rad", {"e_theta12"}},
      {"Angular velocities (link vs motor)",
       "PVTOL, link and motor angular velocities",
       "rad/s",
       {"theta1_dot", "theta12_dot", "theta1m_dot"}},
      // The PVTOL paper's Fig. 9 draws the joint's velocities and the end effector's path.
      {"Velocities and end effector (the paper's Fig. 9)", "joint P_M velocity", "m/s", {"x_m_dot", "z_m_dot"}},
      {"Velocities and end effector (the paper's Fig. 9)", "end effector P_E (z down)", "m", {"x_e", "z_e"}},
      // The PVTOL paper's Fig. 6 draws the noisy measurements beside the truth.
      {"Measured and true (the paper's Fig. 6)",
       "PVTOL attitude: true, and as the IMU measures it",
       "rad",
       {std::string(vehicle_channels::kSensorAttitude) + "/theta1", "theta1"}},  // the line drawn over the points
      {"Measured and true (the paper's Fig. 6)",
       "PVTOL angular velocity: true, and as the gyro measures it",
       "rad/s",
       {std::string(vehicle_channels::kSensorAttitude) + "/theta1_dot", "theta1_dot"}},
      {"Measured and true (the paper's Fig. 6)",
       "PVTOL body origin x: true, and as the camera measures it",
       "m",
       {std::string(vehicle_channels::kSensorPosition) + "/x_c1", "x_c1"}},
      {"Measured and true (the paper's Fig. 6)",
       "PVTOL body origin z (down): true, and as the camera measures it",
       "m",
       {std::string(vehicle_channels::kSensorPosition) + "/z_c1", "z_c1"}},
      {"Measured and true (the paper's Fig. 6)",
       "link angle relative to the PVTOL: true, and as the encoder measures it",
       "rad",
       {std::string(vehicle_channels::kSensorJoint) + "/theta2", "theta2"}},
  };
  if (config_.throwing.enabled)
    p.push_back({"Velocities and end effector (the paper's Fig. 9)",
                 "the thrown object: held, then its ballistic flight to the ground (z down)",
                 "m",
                 {"x_o", "z_o"}});
  if (isElastic(config_.plant_case)) {
    p.push_back({"Spring deflection and energy", "spring deflection theta12 - theta1m", "rad", {"spring_deflection"}});
    p.push_back({"Spring deflection and energy", "energy stored in the spring", "J", {"elastic_energy"}});
  }
  return p;
}

std::vector<LogTabulator::Limit> Tabulator::inputLimits() const {
  const ActuatorLimits& L = config_.limits;
  return {{"u_t", L.ut_min, L.ut_max}, {"u_r", -L.ur_max, L.ur_max}, {"tau", -L.tau_max, L.tau_max}};
}

std::vector<LogTabulator::Mode> Tabulator::modes() const {
  if (!isElastic(config_.plant_case)) return {};
  const ElasticMode m = elasticModeNearHover(truth_, config_.trajectory.start, config_.referenceIsCenterOfMass());
  char how[300];
  std::snprintf(how, sizeof(how),
                "model (1) linearized at hover, fastest eigenvalue of d qdd / d q (k_e = %.3g Nm/rad, true "
                "parameters); with the PVTOL held still: %.2f Hz (J_link = %.4g, J_m = %.4g kg m^2)",
                truth_.ke, m.two_inertia_hz, m.link_inertia, truth_.Jm);
  return {{"elastic joint", m.frequency_hz, how}};
}

LogTabulator::SketchPlane Tabulator::sketchPlane() const { return {"x [m]", "z [m] (down)", true}; }

std::vector<LogTabulator::Segment> Tabulator::sketch(const double* row) const {
  if (std::isnan(row[kXm])) return {};
  const int n = std::isnan(row[kTheta1m]) ? 4 : 5;
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = row[kXm + i];
  const Params& p = row[kObjectHeld] > 0.5 ? grasped_ : truth_;
  Params geometry = p;
  geometry.joint = n == 5 ? JointType::Elastic : JointType::Rigid;
  const pvtol_arm::Points pts = pvtol_arm::points(geometry, q, Eigen::VectorXd::Zero(n));
  const pvtol_arm::Rotated<double> half =
      pvtol_arm::rotate(std::sin(q[2]), std::cos(q[2]), Eigen::Vector2d(kBodyHalfSpan, 0.0));
  const Eigen::Vector2d c1 = pts.p_c1;
  std::vector<Segment> out = {{c1.x() - half.x, c1.y() - half.z, c1.x() + half.x, c1.y() + half.z, 0},
                              {c1.x(), c1.y(), pts.p_m.x(), pts.p_m.y(), 0},
                              {pts.p_m.x(), pts.p_m.y(), pts.p_e.x(), pts.p_e.y(), 1}};
  // The thrown object in its flight, a small cross (the paper's Fig. 9 draws its path).
  const double xo = row[kXo], zo = row[kZo], r = 0.03;
  if (!std::isnan(xo) && std::hypot(xo - pts.p_e.x(), zo - pts.p_e.y()) > 1e-9) {
    out.push_back({xo - r, zo - r, xo + r, zo + r, 3});
    out.push_back({xo - r, zo + r, xo + r, zo - r, 3});
  }
  return out;
}

}  // namespace aerocosim::pvtol_arm
