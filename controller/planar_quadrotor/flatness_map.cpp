#include "controller/planar_quadrotor/flatness_map.h"

namespace aerocosim::planar_quadrotor {

ReferenceJet attitudeOf(const Params& p, const std::array<ReferenceJet, 2>& y) {
  const ReferenceJet wx = y[0].timeDerivative().timeDerivative();
  const ReferenceJet wz = y[1].timeDerivative().timeDerivative() - ReferenceJet(p.g);
  return atan2(-wx, -wz);
}

FlatState flatnessMap(const Params& p, const std::array<ReferenceJet, 2>& y) {
  const ReferenceJet wx = y[0].timeDerivative().timeDerivative();
  const ReferenceJet wz = y[1].timeDerivative().timeDerivative() - ReferenceJet(p.g);
  const ReferenceJet theta = attitudeOf(p, y);
  const ReferenceJet ut = p.m * sqrt(wx * wx + wz * wz);
  FlatState out;
  out.x.q << y[0].value(), y[1].value(), theta.value();
  out.x.v << y[0].derivative(1), y[1].derivative(1), theta.derivative(1);
  out.x.ut = ut.value();
  out.x.ut_dot = ut.derivative(1);
  const double ur = p.J * theta.derivative(2);
  out.u << ut.value(), ur;
  out.ubar << ut.derivative(2), ur;
  return out;
}

}  // namespace aerocosim::planar_quadrotor
