#include "models/pvtol_arm/grasp.h"

#include <cmath>
#include <stdexcept>

#include "models/pvtol_arm/model.h"

namespace aerocosim::pvtol_arm {

Params withGraspedObject(const Params& p, double m_o) {
  if (!(m_o >= 0.0)) throw std::invalid_argument("grasped mass must be >= 0");
  Params g = p;
  const double share = m_o / (p.m2 + m_o);  // how far the link's CoM moves toward P_E
  g.m2 = p.m2 + m_o;
  g.d2 = p.d2 + share * p.de;
  g.de = (1.0 - share) * p.de;
  g.J2 = p.J2 + p.m2 * share * p.de.squaredNorm();  // = J2 + m2 m_o / (m2 + m_o) |d_e|^2
  return g;
}

Eigen::MatrixXd endEffectorJacobian(const Params& p, const Eigen::VectorXd& q) {
  const int n = p.nq();
  Eigen::MatrixXd J(2, n);
  for (int i = 0; i < n; ++i) J.col(i) = points(p, q, Eigen::VectorXd::Unit(n, i)).v_e;
  return J;
}

Eigen::Vector2d graspImpactForce(double m_o, const Eigen::Vector2d& v_e, const Eigen::Vector2d& v_o, double T_i) {
  if (!(T_i > 0.0)) throw std::invalid_argument("impact time must be > 0");
  return -m_o * (v_e - v_o) / T_i;
}

Eigen::VectorXd generalizedForceAtEndEffector(const Params& p, const Eigen::VectorXd& q, const Eigen::Vector2d& F) {
  return endEffectorJacobian(p, q).transpose() * F;
}

void forwardDynamicsWithEndEffectorForce(const Params& p, const double* q, const double* qd, const double* u,
                                         const Eigen::Vector2d& F, double* qdd) {
  Terms<double> t;
  computeTerms(p, q, qd, u, t);
  // J_E^T F: P_E = P_M + R(theta12) (d2 + de), so F acts on (x_m, z_m) and on theta12 through R'.
  const Rotated<double> e = rotate(std::sin(q[3]), std::cos(q[3]), Eigen::Vector2d(p.d2 + p.de));
  t.rhs[0] += F.x();
  t.rhs[1] += F.y();
  t.rhs[3] += F.x() * e.dx + F.y() * e.dz;
  solveSpdInPlace(t.M, t.rhs, p.nq());
  for (int i = 0; i < p.nq(); ++i) qdd[i] = t.rhs[i];
}

}  // namespace aerocosim::pvtol_arm
