#include "vehicles/pvtol_arm/elastic_mode.h"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "models/pvtol_arm/model.h"

namespace aerocosim::pvtol_arm {

// How: the model (1) M(q) qdd = G(q) u - c(q, qd) - g(q) + f_E(q) is linearized at the hover
// equilibrium (qd = 0, u = u_e held): qdd = A dq with A = d qdd / d q (central differences of
// pvtol_arm::accelerations, the plant's own right-hand side). A = -M^-1 K, K the stiffness of gravity,
// of the held thrust turning with the PVTOL and of the spring k_e (theta12 - theta1m). Its
// eigenvalues -w^2 are the free modes: x, z and the PVTOL attitude have w ~ 0 (the controller's
// business), the link's pendulum mode is slow, and the one the spring makes is the fastest,
// w^2 ~ k_e (1 / J_link,eff + 1 / J_m,eff) with the effective inertias that M's coupling to the
// floating base leaves (smaller than J2 + m2 |d2|^2 and J_m, so above the two-inertia estimate).
ElasticMode elasticModeNearHover(const Params& p, const Eigen::Vector3d& y0, bool center_of_mass) {
  ElasticMode m;
  m.link_inertia = p.J2 + p.m2 * p.d2.squaredNorm();
  if (p.joint != JointType::Elastic) return m;
  m.two_inertia_hz = std::sqrt(p.ke * (1.0 / m.link_inertia + 1.0 / p.Jm)) / (2 * M_PI);
  const pvtol_arm::Equilibrium eq = pvtol_arm::hoverEquilibrium(p, y0, center_of_mass);
  const int n = p.nq();
  const Eigen::VectorXd qd = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd A(n, n);
  const double h = 1e-6;
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd plus = eq.q, minus = eq.q;
    plus[j] += h;
    minus[j] -= h;
    A.col(j) = (pvtol_arm::accelerations(p, plus, qd, eq.u) - pvtol_arm::accelerations(p, minus, qd, eq.u)) / (2 * h);
  }
  const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
  double w2 = 0.0;
  for (int i = 0; i < n; ++i) w2 = std::max(w2, -lambda[i].real());
  m.frequency_hz = std::sqrt(w2) / (2 * M_PI);
  return m;
}

}  // namespace aerocosim::pvtol_arm
