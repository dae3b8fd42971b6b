#include "controller/pvtol_arm/flatness_map.h"

#include "controller/pvtol_arm/flatness_jets.h"

namespace aerocosim::pvtol_arm {

FlatState flatnessMap(const DflLaw& law, const std::array<TrajectoryJet, 3>& y) {
  const Params& p = law.model();
  const DflStructure& st = law.structure();
  const FlatJets<TrajectoryJet> jets = flatJets(p, st.com_output, y);
  const TrajectoryJet* q = jets.q;
  const int n = p.nq();
  const TrajectoryJet& th1 = q[2];
  const TrajectoryJet& ur_minus_tau = jets.ur_minus_tau;
  FlatState out;
  for (int i = 0; i < n; ++i) {
    out.x.q[i] = q[i].value();
    out.x.qd[i] = q[i].derivative(1);
  }
  const TrajectoryJet inputs[3] = {jets.ut, jets.ur, jets.tau};
  for (int j = 0; j < 3; ++j) {
    const int m = st.integrators[j];
    for (int i = 0; i < m; ++i) out.x.u[j][i] = inputs[j].derivative(i);
    out.ubar[j] = inputs[j].derivative(m);
    out.u[j] = inputs[j].value();
  }
  if (st.compensator) {  // (54): u_r - tau = k_r (th_r - th1);  u_n = J_r th_r'' + k_r (th_r - th1)
    const CompensatorParams& cp = law.compensator();
    const TrajectoryJet th_r = th1 + ur_minus_tau / cp.kr;
    out.x.theta_r = th_r.value();
    out.x.theta_r_dot = th_r.derivative(1);
    out.ubar[1] = cp.Jr * th_r.derivative(2) + ur_minus_tau.value();
  }
  return out;
}

}  // namespace aerocosim::pvtol_arm
