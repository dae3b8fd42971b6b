#include "vehicles/omni_mav/initial_state.h"

#include "models/omni_mav/model.h"

namespace aerocosim::omni_mav {

Start startOf(const InitialState& in, const Params& P) {
  omni_mav::State s;
  s.p = in.p;
  s.R = rotationXyzDeg(in.rpy_deg);
  s.qt.setConstant(in.q_t_rad);
  s.qtd.setConstant(in.q_t_dot_radps);
  s.q5.setConstant(in.q5_rad);
  Start st;
  Eigen::Map<Eigen::Vector3d>(st.x.data()) = s.p;
  Eigen::Map<Eigen::Vector4d>(st.x.data() + 3) = omni_mav::quaternionFromRotation(s.R);
  Eigen::Map<Eigen::Matrix<double, 6, 1>>(st.x.data() + 13) = s.qt;
  Eigen::Map<Eigen::Matrix<double, 6, 1>>(st.x.data() + 19) = s.qtd;
  Eigen::Map<Eigen::Vector2d>(st.x.data() + 25) = s.q5;
  for (int i = 0; i < 4; ++i) st.u[i] = in.thrust_scale * P.fbar();  // Sec. V: f(0) = 1.05 f_e (49)
  return st;
}

}  // namespace aerocosim::omni_mav
