#include "models/omni_mav/model.h"

namespace aerocosim::omni_mav {

Accel accelerations(const Params& P, const State& s, const Input& u, DynamicsMethod method) {
  return method == DynamicsMethod::MassMatrix ? accelerationsEom<double>(P, s, u) : accelerationsAba<double>(P, s, u);
}

StateDot<double> stateDerivative(const Params& P, const State& s, const Input& u, DynamicsMethod method) {
  const Accel a = accelerations(P, s, u, method);
  StateDot<double> d;
  d.p_d = s.v;
  d.R_d = skew<double>(s.w) * s.R;
  d.v_d = a.p_dd;
  d.w_d = a.w_d;
  d.qt_d = s.qtd;
  d.qtd_d = a.qt_dd;
  d.q5_d = u.uv;
  return d;
}

EomTerms<double> eomTerms(const Params& P, const State& s, const Eigen::Vector4d& f, const Eigen::Vector3d& origin) {
  Terms<double> t;
  computeTerms<double>(P, s, f, t, origin);
  EomTerms<double> e;
  computeEomTerms<double>(t, e);
  return e;
}

Eigen::Matrix<double, 12, 12> massMatrix(const Params& P, const State& s, const Eigen::Vector3d& origin) {
  return eomTerms(P, s, Eigen::Vector4d::Zero(), origin).M;
}

double kineticEnergy(const Params& P, const State& s) {
  Terms<double> t;
  computeTerms<double>(P, s, Eigen::Vector4d::Zero(), t, s.p);
  double T = 0.5 * t.V1.dot(t.M1 * t.V1);
  for (const auto& L : t.link) T += 0.5 * L.V.dot(L.M * L.V);
  return T;
}

double potentialEnergy(const Params& P, const State& s) {
  Terms<double> t;
  computeTerms<double>(P, s, Eigen::Vector4d::Zero(), t, Eigen::Vector3d::Zero());
  double V = P.g * (P.m_b * t.x_base.z() + P.m_a * t.centre5.z());
  for (const auto& L : t.link) V += P.g * P.m_p * L.com.z();
  return V;
}

double totalEnergy(const Params& P, const State& s) { return kineticEnergy(P, s) + potentialEnergy(P, s); }

Eigen::Vector3d centerOfMass(const Params& P, const State& s) {
  Terms<double> t;
  computeTerms<double>(P, s, Eigen::Vector4d::Zero(), t, Eigen::Vector3d::Zero());
  Eigen::Vector3d c = P.m_b * t.x_base + P.m_a * t.centre5;
  for (const auto& L : t.link) c += P.m_p * L.com;
  return c / P.m_tot();
}

Eigen::Vector3d linearMomentum(const Params& P, const State& s) {
  Terms<double> t;
  computeTerms<double>(P, s, Eigen::Vector4d::Zero(), t, s.p);
  Eigen::Vector3d L = (t.M1 * t.V1).tail<3>();
  for (const auto& link : t.link) L += (link.M * link.V).tail<3>();
  return L;
}

Eigen::Vector3d externalForce(const Params& P, const State& s, const Eigen::Vector4d& f) {
  Eigen::Vector3d F(0.0, 0.0, -P.m_tot() * P.g);
  const auto props = propellers(P, s);
  for (int i = 0; i < 4; ++i) F += f(i) * props[i].axis;
  return F;
}

std::array<PropellerPose, 4> propellers(const Params& P, const State& s) {
  Terms<double> t;
  computeTerms<double>(P, s, Eigen::Vector4d::Zero(), t, Eigen::Vector3d::Zero());
  std::array<PropellerPose, 4> out;
  for (int l = 0; l < 3; ++l) out[l] = {t.link[l].centre, t.link[l].R.col(2)};
  out[3] = {t.centre5, t.R5.col(2)};
  return out;
}

}  // namespace aerocosim::omni_mav
