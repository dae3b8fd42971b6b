#include "models/pvtol_arm/model.h"

#include <cmath>

#include <Eigen/Dense>

namespace aerocosim::pvtol_arm {
namespace {

Eigen::VectorXd rhsOf(const Params& p, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::Vector3d& u) {
  Terms<double> t;
  computeTerms(p, q.data(), qd.data(), u.data(), t);
  Eigen::VectorXd r(p.nq());
  for (int i = 0; i < p.nq(); ++i) r[i] = t.rhs[i];
  return r;
}

}  // namespace

Decomposition decompose(const Params& p, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  // rhs(q, qd, u) = G u - c - g + f_E is affine in u and separable, so each term is a
  // difference of rhs evaluations (one formula in computeTerms, no second copy here).
  const int n = p.nq();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const Eigen::Vector3d u0 = Eigen::Vector3d::Zero();
  Decomposition d;
  Terms<double> t;
  computeTerms(p, q.data(), qd.data(), u0.data(), t);
  d.M.resize(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) d.M(i, j) = t.M[i][j];
  const Eigen::VectorXd atRest = rhsOf(p, q, zero, u0);
  d.G.resize(n, 3);
  for (int j = 0; j < 3; ++j) d.G.col(j) = rhsOf(p, q, zero, Eigen::Vector3d::Unit(j)) - atRest;
  d.c = atRest - rhsOf(p, q, qd, u0);
  Params noGravity = p;
  noGravity.g = 0.0;
  d.g = rhsOf(noGravity, q, zero, u0) - atRest;
  d.fE = Eigen::VectorXd::Zero(n);
  if (p.joint == JointType::Elastic) {
    Params noSpring = p;
    noSpring.ke = 0.0;
    d.fE = atRest - rhsOf(noSpring, q, zero, u0);
  }
  return d;
}

Eigen::VectorXd accelerations(const Params& p, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                              const Eigen::Vector3d& u) {
  Eigen::VectorXd qdd(p.nq());
  forwardDynamics(p, q.data(), qd.data(), u.data(), qdd.data());
  return qdd;
}

Points points(const Params& p, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const Rotated<double> a = rotate(std::sin(q[2]), std::cos(q[2]), Eigen::Vector2d(-p.d1));
  const Rotated<double> l = rotate(std::sin(q[3]), std::cos(q[3]), p.d2);
  const Rotated<double> e = rotate(std::sin(q[3]), std::cos(q[3]), Eigen::Vector2d(p.d2 + p.de));
  Points pt;
  pt.p_m = q.head<2>();
  pt.v_m = qd.head<2>();
  pt.p_c1 = pt.p_m + Eigen::Vector2d(a.x, a.z);
  pt.v_c1 = pt.v_m + Eigen::Vector2d(a.dx, a.dz) * qd[2];
  pt.p_c2 = pt.p_m + Eigen::Vector2d(l.x, l.z);
  pt.v_c2 = pt.v_m + Eigen::Vector2d(l.dx, l.dz) * qd[3];
  pt.p_e = pt.p_m + Eigen::Vector2d(e.x, e.z);  // (24)
  pt.v_e = pt.v_m + Eigen::Vector2d(e.dx, e.dz) * qd[3];
  const double ms = p.ms();
  pt.p_c = (p.m1 * pt.p_c1 + p.mm * pt.p_m + p.m2 * pt.p_c2) / ms;
  pt.v_c = (p.m1 * pt.v_c1 + p.mm * pt.v_m + p.m2 * pt.v_c2) / ms;
  return pt;
}

Eigen::Vector2d comAcceleration(const Params& p, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& qdd) {
  // d2/dt2 (R r) = R' r thetadd - R r thetad^2
  const Rotated<double> a = rotate(std::sin(q[2]), std::cos(q[2]), Eigen::Vector2d(-p.d1));
  const Rotated<double> l = rotate(std::sin(q[3]), std::cos(q[3]), p.d2);
  const Eigen::Vector2d pvtol = Eigen::Vector2d(a.dx, a.dz) * qdd[2] - Eigen::Vector2d(a.x, a.z) * qd[2] * qd[2];
  const Eigen::Vector2d link = Eigen::Vector2d(l.dx, l.dz) * qdd[3] - Eigen::Vector2d(l.x, l.z) * qd[3] * qd[3];
  return qdd.head<2>() + (p.m1 * pvtol + p.m2 * link) / p.ms();
}

// The energies are evaluated every plant step (PLANT_STATE): no allocation here.
double kineticEnergy(const Params& p, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd) {
  return kineticEnergy(p, anglesOf(q.data()), q, qd);
}

double kineticEnergy(const Params& p, const Angles<double>& an, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd) {
  Terms<double> t;
  const double u0[3] = {0.0, 0.0, 0.0};
  computeTerms(p, an, q.data(), qd.data(), u0, t);
  double twice = 0.0;
  for (int i = 0; i < p.nq(); ++i)
    for (int j = 0; j < p.nq(); ++j) twice += qd[i] * t.M[i][j] * qd[j];
  return 0.5 * twice;
}

double potentialEnergy(const Params& p, const Eigen::Ref<const Eigen::VectorXd>& q) {
  return potentialEnergy(p, anglesOf(q.data()), q);
}

double potentialEnergy(const Params& p, const Angles<double>& an, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const Rotated<double> a = rotate(an.s1, an.c1, Eigen::Vector2d(-p.d1));
  const Rotated<double> l = rotate(an.s12, an.c12, p.d2);
  // -g sum m_i z_i with z_c1 = z_m + (R1 (-d1))_z, z_c2 = z_m + (R12 d2)_z, the motor at z_m.
  double v = -p.g * (p.ms() * q[1] + p.m1 * a.z + p.m2 * l.z);
  if (p.joint == JointType::Elastic) v += 0.5 * p.ke * (q[3] - q[4]) * (q[3] - q[4]);
  return v;
}

double totalEnergy(const Params& p, const Eigen::Ref<const Eigen::VectorXd>& q,
                   const Eigen::Ref<const Eigen::VectorXd>& qd) {
  return kineticEnergy(p, q, qd) + potentialEnergy(p, q);
}

Equilibrium hoverEquilibrium(const Params& p, double x_m, double z_m, double theta12) {
  Equilibrium e;
  e.q = Eigen::VectorXd::Zero(p.nq());
  e.q[0] = x_m;
  e.q[1] = z_m;
  e.q[3] = theta12;
  // At rest with theta1 = 0 the rows of (1) read: u_t = m_s g; tau = g_4(theta12);
  // u_r = tau - (dGx - d1x) u_t + g_3(0).
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(p.nq());
  const Decomposition d = decompose(p, e.q, zero);
  const double ut = p.ms() * p.g;
  const double tau = d.g[3];
  e.u = Eigen::Vector3d(ut, tau - (p.dG.x() - p.d1.x()) * ut + d.g[2], tau);
  if (p.joint == JointType::Elastic) e.q[4] = theta12 + tau / p.ke;  // spring holds the link
  return e;
}

Equilibrium hoverEquilibriumAtCenterOfMass(const Params& p, double x_c, double z_c, double theta12) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(p.nq());
  q[3] = theta12;
  // With theta1 = 0 and P_M at the origin, p_c is the CoM's offset from P_M.
  const Eigen::Vector2d offset = points(p, q, Eigen::VectorXd::Zero(p.nq())).p_c;
  return hoverEquilibrium(p, x_c - offset.x(), z_c - offset.y(), theta12);
}

Equilibrium hoverEquilibrium(const Params& p, const Eigen::Vector3d& y0, bool center_of_mass) {
  return center_of_mass ? hoverEquilibriumAtCenterOfMass(p, y0[0], y0[1], y0[2])
                        : hoverEquilibrium(p, y0[0], y0[1], y0[2]);
}

}  // namespace aerocosim::pvtol_arm
