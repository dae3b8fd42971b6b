#include "vehicles/omni_mav/omni_initial_state.h"

#include "models/omni_mav/omni_mav_model.h"

namespace aerocosim {

OmniStart omniStart(const OmniInitialState& in, const omni::OmniMavParams& P) {
  omni::State s;
  s.p = in.p;
  s.R = rotationXyzDeg(in.rpy_deg);
  s.qt.setConstant(in.q_t_rad);
  s.qtd.setConstant(in.q_t_dot_radps);
  s.q5.setConstant(in.q5_rad);
  OmniStart st;
  Eigen::Map<Eigen::Vector3d>(st.x.data()) = s.p;
  Eigen::Map<Eigen::Vector4d>(st.x.data() + 3) = omni::quaternionFromRotation(s.R);
  Eigen::Map<Eigen::Matrix<double, 6, 1>>(st.x.data() + 13) = s.qt;
  Eigen::Map<Eigen::Matrix<double, 6, 1>>(st.x.data() + 19) = s.qtd;
  Eigen::Map<Eigen::Vector2d>(st.x.data() + 25) = s.q5;
  for (int i = 0; i < 4; ++i) st.u[i] = in.thrust_scale * P.fbar();  // Sec. V: f(0) = 1.05 f_e (49)
  return st;
}

}  // namespace aerocosim
