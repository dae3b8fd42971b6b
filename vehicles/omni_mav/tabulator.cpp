#include "vehicles/omni_mav/tabulator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "aerocosim/omni_attitude_t.hpp"
#include "aerocosim/omni_joints_t.hpp"
#include "aerocosim/omni_position_t.hpp"
#include "aerocosim/pose_setpoint_t.hpp"

#include "cosim/run_log.h"  // decodeChecked: logged bytes are not trusted
#include "models/omni_mav/model.h"
#include "vehicles/omni_mav/channels.h"

namespace aerocosim::omni_mav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The row's layout (columns() says the same, in this order).
enum Col {
  kX = 0,
  kQuatW = 3,
  kRoll = 7,
  kQt = 10,
  kQ5 = 16,
  kV = 18,
  kW = 21,
  kQtDot = 24,
  kTilt = 30,
  kThrustRatio = 34,
  kBeta = 35,
  kPhase = 41,
  kXRef = 42,
  kRollRef = 45,
  kDetD2 = 48,
  kGuard = 49,
  kEx = 50,
  kEp = 53,
  kEAtt = 54,
  kColumns = 55
};

Eigen::Matrix3d rotationOf(double w, double x, double y, double z) {
  return Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
}

/// Length of the propeller axes drawn in the sketch [m].
constexpr double kAxisLength = 0.15;

}  // namespace

Tabulator::Tabulator(const Scenario& s) : config_(configOf(s)), truth_(trueParameters(config_)) {}

std::vector<LogTabulator::Column> Tabulator::columns() const {
  std::vector<Column> c = {{"x", "m", "base CoM, world (z up)"}, {"y", "m", "base CoM"}, {"z", "m", "base CoM (up)"}};
  for (const char* n : {"w", "x", "y", "z"})
    c.push_back({std::string("quat_") + n, "-", "attitude quaternion (w, x, y, z), base -> world"});
  c.push_back({"roll", "rad", "attitude, R = Rx(roll) Ry(pitch) Rz(yaw) (Sec. V)"});
  c.push_back({"pitch", "rad", "attitude"});
  c.push_back({"yaw", "rad", "attitude"});
  for (const char* n : {"q21", "q22", "q31", "q32", "q41", "q42"})
    c.push_back({n, "rad", "passive joint angle of a propeller link"});
  c.push_back({"q51", "rad", "servo joint angle of the tilted propeller"});
  c.push_back({"q52", "rad", "servo joint angle of the tilted propeller"});
  for (const char* n : {"vx", "vy", "vz"}) c.push_back({n, "m/s", "base CoM velocity, world"});
  for (const char* n : {"wx", "wy", "wz"}) c.push_back({n, "rad/s", "base angular velocity, world"});
  for (const char* n : {"q21_dot", "q22_dot", "q31_dot", "q32_dot", "q41_dot", "q42_dot"})
    c.push_back({n, "rad/s", "passive joint rate"});
  for (const char* n : {"tilt2", "tilt3", "tilt4", "tilt5"})
    c.push_back({n, "rad", "propeller axis from the vertical"});
  c.push_back({"thrust_ratio", "-", "sum f / (m_tot g): 1 = no internal force (Def. 1)"});
  for (const char* n : {"beta_f2", "beta_f3", "beta_f4", "beta_f5"})
    c.push_back({n, "N", "actuator noise (27) on a thrust"});
  for (const char* n : {"beta_uv1", "beta_uv2"}) c.push_back({n, "rad/s", "actuator noise (27) on a servo rate"});
  c.push_back({"phase", "-", "set-point phase of the scenario, from 0, held between the controller's samples"});
  for (const char* n : {"x_ref", "y_ref", "z_ref"}) c.push_back({n, "m", "set-point of the base CoM"});
  for (const char* n : {"roll_ref", "pitch_ref", "yaw_ref"}) c.push_back({n, "rad", "set-point attitude"});
  c.push_back({"det_d2", "-", "determinant of the decoupling matrix D2 (0: singular)"});
  c.push_back({"guard_active", "-", "1 while the singularity guard holds the command"});
  for (const char* n : {"e_x", "e_y", "e_z"}) c.push_back({n, "m", "set-point minus true position"});
  c.push_back({"e_p", "m", "position error norm"});
  c.push_back({"e_att", "rad", "angle of the rotation from the set-point attitude to the true one"});
  return c;
}

std::vector<LogTabulator::SensorChannel> Tabulator::sensorChannels() const {
  const SensorRates& r = config_.sensor_rates;
  SensorChannel pos{vehicle_channels::kPosition, r.position_hz, {}};
  for (const char* n : {"x", "y", "z"}) pos.columns.push_back({n, "m", "base CoM, world (camera + IMU)"});
  for (const char* n : {"vx", "vy", "vz"}) pos.columns.push_back({n, "m/s", "base CoM velocity, world"});
  SensorChannel att{vehicle_channels::kAttitude, r.attitude_hz, {}};
  for (const char* n : {"quat_w", "quat_x", "quat_y", "quat_z"}) att.columns.push_back({n, "-", "attitude (IMU)"});
  for (const char* n : {"wx_body", "wy_body", "wz_body"})
    att.columns.push_back({n, "rad/s", "base angular velocity, base frame (gyro)"});
  SensorChannel joints{vehicle_channels::kJoints, r.joints_hz, {}};
  for (const char* n : {"q21", "q22", "q31", "q32", "q41", "q42"}) joints.columns.push_back({n, "rad", "encoder"});
  for (const char* n : {"q21_dot", "q22_dot", "q31_dot", "q32_dot", "q41_dot", "q42_dot"})
    joints.columns.push_back({n, "rad/s", "encoder rate"});
  joints.columns.push_back({"q51", "rad", "servo encoder"});
  joints.columns.push_back({"q52", "rad", "servo encoder"});
  return {pos, att, joints};
}

void Tabulator::onMessage(const std::string& channel, const void* data, int size) {
  if (channel != vehicle_channels::kSetpoint) return;
  pose_setpoint_t m;
  if (!decodeChecked(data, size, m)) return;
  phase_ = m.phase;
  for (int i = 0; i < 3; ++i) p_ref_[i] = m.p[i];
  for (int i = 0; i < 4; ++i) quat_ref_[i] = m.quat[i];
  det_d2_ = m.det_d2;
  guard_active_ = m.guard_active != 0;
  have_setpoint_ = true;
}

void Tabulator::fillRow(const plant_state_t& s, double* row) {
  for (int i = 0; i < kColumns; ++i) row[i] = kNaN;
  if (s.nq != 15 || s.nv != 12) return;  // not an omni state
  for (int i = 0; i < 7; ++i) row[kX + i] = s.q[i];
  const Eigen::Matrix3d R = rotationOf(s.q[3], s.q[4], s.q[5], s.q[6]);
  const Eigen::Vector3d rpy = rollPitchYawOf(R);
  for (int i = 0; i < 3; ++i) row[kRoll + i] = rpy[i];
  for (int i = 0; i < 8; ++i) row[kQt + i] = s.q[7 + i];
  for (int i = 0; i < 12; ++i) row[kV + i] = s.v[i];
  for (int i = 0; i < std::min(s.n_extra, 11); ++i) row[kTilt + i] = s.extra[i];
  if (!have_setpoint_) return;
  row[kPhase] = phase_;
  const Eigen::Matrix3d Rd = rotationOf(quat_ref_[0], quat_ref_[1], quat_ref_[2], quat_ref_[3]);
  const Eigen::Vector3d rpy_d = rollPitchYawOf(Rd);
  double e2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    row[kXRef + i] = p_ref_[i];
    row[kRollRef + i] = rpy_d[i];
    row[kEx + i] = p_ref_[i] - s.q[i];
    e2 += row[kEx + i] * row[kEx + i];
  }
  row[kDetD2] = det_d2_;
  row[kGuard] = guard_active_ ? 1.0 : 0.0;
  row[kEp] = std::sqrt(e2);
  row[kEAtt] = Eigen::AngleAxisd(Rd.transpose() * R).angle();
}

bool Tabulator::sensorRow(const std::string& channel, const void* data, int size, double* row) const {
  if (channel == vehicle_channels::kPosition) {
    omni_position_t m;
    if (!decodeChecked(data, size, m)) return false;
    for (int i = 0; i < 3; ++i) row[i] = m.p[i], row[3 + i] = m.v[i];
    return true;
  }
  if (channel == vehicle_channels::kAttitude) {
    omni_attitude_t m;
    if (!decodeChecked(data, size, m)) return false;
    for (int i = 0; i < 4; ++i) row[i] = m.quat[i];
    for (int i = 0; i < 3; ++i) row[4 + i] = m.omega_body[i];
    return true;
  }
  if (channel == vehicle_channels::kJoints) {
    omni_joints_t m;
    if (!decodeChecked(data, size, m)) return false;
    for (int i = 0; i < 6; ++i) row[i] = m.q_t[i], row[6 + i] = m.q_t_dot[i];
    row[12] = m.q5[0], row[13] = m.q5[1];
    return true;
  }
  return false;
}

std::vector<LogTabulator::Panel> Tabulator::panels() const {
  return {
      {"outputs", "base position and its set-point", "m", {"x", "y", "z", "x_ref", "y_ref", "z_ref"}},
      {"outputs",
       "base attitude and its set-point (R = Rx Ry Rz)",
       "rad",
       {"roll", "pitch", "yaw", "roll_ref", "pitch_ref", "yaw_ref"}},
      {"errors", "position error (set-point minus truth)", "m", {"e_x", "e_y", "e_z", "e_p"}},
      {"errors", "attitude error", "rad", {"e_att"}},
      {"Propeller tilt and thrust", "propeller tilt from the vertical", "rad", {"tilt2", "tilt3", "tilt4", "tilt5"}},
      {"Propeller tilt and thrust", "thrust ratio sum f / (m_tot g)", "-", {"thrust_ratio"}},
      {"Joints", "servo joint angles", "rad", {"q51", "q52"}},
      // The omni MAV paper's Figs. 3, 4 and 6: the twist (its set-point is zero), the pendula
      // (whose convergence is the zero dynamics) and the actuator noise states of (27).
      {"Twist (the paper's Fig. 3)", "base velocity (set-point 0)", "m/s", {"vx", "vy", "vz"}},
      {"Twist (the paper's Fig. 3)", "base angular velocity (set-point 0)", "rad/s", {"wx", "wy", "wz"}},
      {"Pendula (the paper's Fig. 4)", "pendulum joint angles q_t", "rad", {"q21", "q22", "q31", "q32", "q41", "q42"}},
      {"Pendula (the paper's Fig. 4)",
       "their rates",
       "rad/s",
       {"q21_dot", "q22_dot", "q31_dot", "q32_dot", "q41_dot", "q42_dot"}},
      {"Actuator noise (the paper's Fig. 6)",
       "noise states beta of (27) on the thrusts",
       "N",
       {"beta_f2", "beta_f3", "beta_f4", "beta_f5"}},
      {"Actuator noise (the paper's Fig. 6)", "... on the servo rates", "rad/s", {"beta_uv1", "beta_uv2"}},
  };
}

std::vector<LogTabulator::Limit> Tabulator::inputLimits() const {
  const Limits& L = config_.limits;
  std::vector<Limit> out;
  for (const char* f : {"f2", "f3", "f4", "f5"}) out.push_back({f, L.thrust_min_n, L.thrust_max_n});
  for (const char* u : {"u_v1", "u_v2"}) out.push_back({u, -L.servo_rate_max_radps, L.servo_rate_max_radps});
  return out;
}

std::vector<LogTabulator::Mode> Tabulator::modes() const { return {}; }  // rigid links, no spring

LogTabulator::SketchPlane Tabulator::sketchPlane() const { return {"x [m]", "z [m] (up)", false}; }

std::vector<LogTabulator::Segment> Tabulator::sketch(const double* row) const {
  if (std::isnan(row[kX])) return {};
  omni_mav::State st;
  st.p = Eigen::Vector3d(row[kX], row[kX + 1], row[kX + 2]);
  st.R = rotationOf(row[kQuatW], row[kQuatW + 1], row[kQuatW + 2], row[kQuatW + 3]);
  for (int i = 0; i < 6; ++i) st.qt[i] = row[kQt + i];
  st.q5 = Eigen::Vector2d(row[kQ5], row[kQ5 + 1]);
  std::vector<Segment> out;
  for (const omni_mav::PropellerPose& pp : omni_mav::propellers(truth_, st)) {
    out.push_back({st.p.x(), st.p.z(), pp.centre.x(), pp.centre.z(), 0});
    const Eigen::Vector3d tip = pp.centre + kAxisLength * pp.axis;
    out.push_back({pp.centre.x(), pp.centre.z(), tip.x(), tip.z(), 2});
  }
  return out;
}

}  // namespace aerocosim::omni_mav
