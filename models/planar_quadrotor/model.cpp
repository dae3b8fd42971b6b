#include "models/planar_quadrotor/model.h"

namespace aerocosim::planar_quadrotor {

double kineticEnergy(const Params& p, const Eigen::Vector3d& qd) {
  return 0.5 * p.m * (qd[0] * qd[0] + qd[1] * qd[1]) + 0.5 * p.J * qd[2] * qd[2];
}

double potentialEnergy(const Params& p, const Eigen::Vector3d& q) { return -p.m * p.g * q[1]; }

double totalEnergy(const Params& p, const Eigen::Vector3d& q, const Eigen::Vector3d& qd) {
  return kineticEnergy(p, qd) + potentialEnergy(p, q);
}

Eigen::Vector3d accelerations(const Params& p, const Eigen::Vector3d& q, const Eigen::Vector2d& u) {
  Eigen::Vector3d qdd;
  accelerations(p, q.data(), u.data(), qdd.data());
  return qdd;
}

Eigen::Vector2d hoverInput(const Params& p) { return {p.m * p.g, 0.0}; }

}  // namespace aerocosim::planar_quadrotor
