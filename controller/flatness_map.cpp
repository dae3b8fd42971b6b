#include "controller/flatness_map.h"

#include "models/pvtol_arm/pvtol_arm_dynamics.h"

namespace aerocosim {

FlatState flatnessMap(const DflLaw& law, const std::array<TrajectoryJet, 3>& y) {
  using J = TrajectoryJet;
  const PvtolArmParams& p = law.model();
  const DflStructure& st = law.structure();
  const double ms = p.ms();
  J s12, c12;
  sincos(y[2], s12, c12);
  const auto link = pvtol::rotate(s12, c12, p.d2);  // R12 d2
  // System CoM. Coinciding cases: p_c = p_m + (m2/m_s) R12 d2 (44).
  J pcx = y[0], pcz = y[1];
  if (!st.com_output) {
    pcx = y[0] + p.m2 / ms * link.x;
    pcz = y[1] + p.m2 / ms * link.z;
  }
  // (20)-(22): m_s p_c'' = -u_t [sin th1, cos th1] + [0, m_s g].
  const J wx = pcx.timeDerivative().timeDerivative();
  const J wz = pcz.timeDerivative().timeDerivative() - p.g;
  const J th1 = atan2(-1.0 * wx, -1.0 * wz);  // erratum 6
  const J ut = ms * sqrt(wx * wx + wz * wz);
  // P_M: the generic cases subtract the CoM offset (m1 R1 (-d1) + m2 R12 d2) / m_s.
  J q[pvtol::kMaxQ];
  q[0] = y[0];
  q[1] = y[1];
  if (st.com_output) {
    J s1, c1;
    sincos(th1, s1, c1);
    const auto body = pvtol::rotate(s1, c1, Eigen::Vector2d(-p.d1));
    q[0] = pcx - (p.m1 * body.x + p.m2 * link.x) / ms;
    q[1] = pcz - (p.m1 * body.z + p.m2 * link.z) / ms;
  }
  q[2] = th1;
  q[3] = y[2];
  const bool elastic = p.joint == JointType::Elastic;
  const int n = p.nq();
  // Generalized forces needed for the motion: M qdd - rhs(u = 0) = G u. With theta1m = theta12
  // the spring is slack, so the theta12 row reads off the spring torque it must provide.
  auto forces = [&](J (&out)[pvtol::kMaxQ]) {
    J qd[pvtol::kMaxQ], qdd[pvtol::kMaxQ];
    for (int i = 0; i < n; ++i) {
      qd[i] = q[i].timeDerivative();
      qdd[i] = qd[i].timeDerivative();
    }
    const J zero[3] = {J(0.0), J(0.0), J(0.0)};
    pvtol::Terms<J> t;
    pvtol::computeTerms(p, q, qd, zero, t);
    for (int i = 0; i < n; ++i) {
      J acc(0.0);
      for (int j = 0; j < n; ++j) acc += t.M[i][j] * qdd[j];
      out[i] = acc - t.rhs[i];
    }
  };
  J f[pvtol::kMaxQ];
  J tau;
  if (elastic) {
    q[4] = q[3];
    forces(f);
    q[4] = q[3] + f[3] / p.ke;  // k_e (theta1m - theta12) = the theta12 row, (70)/(89)
    forces(f);
    tau = f[4];  // J_m theta1m'' + k_e (theta1m - theta12), (71)/(91)
  } else {
    forces(f);
    tau = f[3];  // (45)
  }
  const J ur_minus_tau = f[2] - (p.dG.x() - p.d1.x()) * ut;  // theta1 row, (47)/(72)/(92)
  const J ur = ur_minus_tau + tau;

  FlatState out;
  for (int i = 0; i < n; ++i) {
    out.x.q[i] = q[i].value();
    out.x.qd[i] = q[i].derivative(1);
  }
  const J inputs[3] = {ut, ur, tau};
  for (int j = 0; j < 3; ++j) {
    const int m = st.integrators[j];
    for (int i = 0; i < m; ++i) out.x.u[j][i] = inputs[j].derivative(i);
    out.ubar[j] = inputs[j].derivative(m);
    out.u[j] = inputs[j].value();
  }
  if (st.compensator) {  // (54): u_r - tau = k_r (th_r - th1);  u_n = J_r th_r'' + k_r (th_r - th1)
    const CompensatorParams& cp = law.compensator();
    const J th_r = th1 + ur_minus_tau / cp.kr;
    out.x.theta_r = th_r.value();
    out.x.theta_r_dot = th_r.derivative(1);
    out.ubar[1] = cp.Jr * th_r.derivative(2) + ur_minus_tau.value();
  }
  return out;
}

}  // namespace aerocosim
