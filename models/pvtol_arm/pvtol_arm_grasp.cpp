#include "models/pvtol_arm/pvtol_arm_grasp.h"

#include <stdexcept>

#include "models/pvtol_arm/pvtol_arm_model.h"

namespace aerocosim::pvtol {

PvtolArmParams withGraspedObject(const PvtolArmParams& p, double m_o) {
  if (!(m_o >= 0.0)) throw std::invalid_argument("grasped mass must be >= 0");
  PvtolArmParams g = p;
  const double share = m_o / (p.m2 + m_o);  // how far the link's CoM moves toward P_E
  g.m2 = p.m2 + m_o;
  g.d2 = p.d2 + share * p.de;
  g.de = (1.0 - share) * p.de;
  g.J2 = p.J2 + p.m2 * share * p.de.squaredNorm();  // = J2 + m2 m_o / (m2 + m_o) |d_e|^2
  return g;
}

Eigen::MatrixXd endEffectorJacobian(const PvtolArmParams& p, const Eigen::VectorXd& q) {
  const int n = p.nq();
  Eigen::MatrixXd J(2, n);
  for (int i = 0; i < n; ++i) J.col(i) = points(p, q, Eigen::VectorXd::Unit(n, i)).v_e;
  return J;
}

Eigen::Vector2d graspImpactForce(double m_o, const Eigen::Vector2d& v_e, const Eigen::Vector2d& v_o, double T_i) {
  if (!(T_i > 0.0)) throw std::invalid_argument("impact time must be > 0");
  return -m_o * (v_e - v_o) / T_i;
}

Eigen::VectorXd generalizedForceAtEndEffector(const PvtolArmParams& p, const Eigen::VectorXd& q,
                                              const Eigen::Vector2d& F) {
  return endEffectorJacobian(p, q).transpose() * F;
}

}  // namespace aerocosim::pvtol
