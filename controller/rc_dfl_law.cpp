#include "controller/rc_dfl_law.h"

#include <Eigen/LU>

#include "controller/taylor_expansion.h"
#include "models/pvtol_arm/pvtol_arm_dynamics.h"

namespace aerocosim {
namespace {

using J4 = Jet<4>;

/// Taylor coefficients (order 4) of q(s) along the extended dynamics with ubar held.
void expand(const PvtolArmParams& p, const Eigen::Vector4d& q, const Eigen::Vector4d& qd, const RcExtension& e,
            const Eigen::Vector3d& ubar, J4 (&qj)[pvtol::kMaxQ]) {
  // Inputs along the extended dynamics: u_t and tau are double integrators of ubar_1, ubar_3.
  J4 u[3];
  u[0] = J4::variable(e.ut, e.ut_dot);
  u[0].c[2] = 0.5 * ubar[0];
  u[1] = J4(ubar[1]);
  u[2] = J4::variable(e.tau, e.tau_dot);
  u[2].c[2] = 0.5 * ubar[2];
  expandConfiguration<4>(4, q.data(), qd.data(),
                         [&](const J4* qq, const J4* qqd, J4* qqdd) { pvtol::forwardDynamics(p, qq, qqd, u, qqdd); }, qj);
}

/// y^(0..4) of y = [x_m z_m theta12] for a constant new input ubar.
std::array<Eigen::Vector3d, 5> outputDerivatives(const PvtolArmParams& p, const Eigen::Vector4d& q,
                                                 const Eigen::Vector4d& qd, const RcExtension& e,
                                                 const Eigen::Vector3d& ubar) {
  J4 qj[pvtol::kMaxQ];
  expand(p, q, qd, e, ubar, qj);
  std::array<Eigen::Vector3d, 5> y;
  const int idx[3] = {0, 1, 3};
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i < 3; ++i) y[j][i] = qj[idx[i]].derivative(j);
  return y;
}

}  // namespace

RcDflLaw::RcDflLaw(const PvtolArmParams& nominal, const std::array<ChannelLoop, 3>& loops)
    : model_(nominal), loops_(loops) {
  model_.joint = JointType::Rigid;
  model_.d1.setZero();  // the RC controller assumes the joint at the PVTOL CoM
}

RcLinearization RcDflLaw::linearize(const Eigen::Vector4d& q, const Eigen::Vector4d& qd,
                                    const RcExtension& ext) const {
  RcLinearization lin;
  const auto base = outputDerivatives(model_, q, qd, ext, Eigen::Vector3d::Zero());
  for (int j = 0; j < 4; ++j) lin.y[j] = base[j];
  lin.h = base[4];
  // y^(4) is affine in ubar: each column of Gbar is the response to a unit input.
  for (int c = 0; c < 3; ++c) lin.Gbar.col(c) = outputDerivatives(model_, q, qd, ext, Eigen::Vector3d::Unit(c))[4] - lin.h;
  return lin;
}

RcDflLaw::Result RcDflLaw::compute(const Eigen::Vector4d& q, const Eigen::Vector4d& qd, const RcExtension& ext,
                                   const FlatOutputReference& ref, const Eigen::Vector3d& integral_e) const {
  Result r;
  r.lin = linearize(q, qd, ext);
  for (int i = 0; i < 3; ++i) {
    std::array<double, 4> e;
    for (int j = 0; j < 4; ++j) e[j] = ref.d[j][i] - r.lin.y[j][i];
    r.v[i] = outerLoop(loops_[i], ref.d[4][i], e, integral_e[i]);
  }
  r.ubar = r.lin.Gbar.partialPivLu().solve(r.v - r.lin.h);
  return r;
}

void RcDflLaw::predict(const Eigen::Vector4d& q, const Eigen::Vector4d& qd, const RcExtension& ext,
                       const Eigen::Vector3d& ubar, double s, Eigen::Vector4d& q_out, Eigen::Vector4d& qd_out) const {
  J4 qj[pvtol::kMaxQ];
  expand(model_, q, qd, ext, ubar, qj);
  for (int i = 0; i < 4; ++i) {
    double x = 0.0, v = 0.0;
    for (int k = 4; k >= 0; --k) x = x * s + qj[i].c[k];
    for (int k = 4; k >= 1; --k) v = v * s + k * qj[i].c[k];
    q_out[i] = x;
    qd_out[i] = v;
  }
}

RcExtension RcExtension::advanced(double s, const Eigen::Vector3d& ubar) const {
  RcExtension e = *this;
  e.ut += ut_dot * s + 0.5 * ubar[0] * s * s;
  e.ut_dot += ubar[0] * s;
  e.tau += tau_dot * s + 0.5 * ubar[2] * s * s;
  e.tau_dot += ubar[2] * s;
  return e;
}

double RcDflLaw::decouplingDeterminant(double ut) const {
  const PvtolArmParams& p = model_;
  const double ms = p.ms();
  return -ut / (p.J1 * ms * ((p.J2 + p.Jm) * ms + p.m2 * (p.m1 + p.mm) * p.d2.squaredNorm()));
}

}  // namespace aerocosim
