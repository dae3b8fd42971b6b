#pragma once
/// @file
/// The structure of each case's dynamic feedback linearization (paper Table II): the
/// output, the dynamic extension (integrators per input), the new input and the relative
/// degrees, plus the EG dynamic compensator (54).
///   RC  y = [p_m th12]  ext (u_t,u_t',tau,tau')  ubar = [u_t'', u_r, tau'']  r = (4,4,4)  Prop. 2
///   EC  y = [p_m th12]  ext (u_t,u_t')           ubar = [u_t'', u_r, tau]    r = (4,4,4)  Prop. 4
///   RG  y = [p_c th12]  ext (u_t,u_t')           ubar = [u_t'', u_r, tau]    r = (4,4,2)  Prop. 1
///   EG  y = [p_c th12]  ext (u_t..u_t''')        ubar = [u_t'''', u_n, tau]  r = (6,6,4)  Prop. 3
///       with u_r = tau + k_r (th_r - th1),  J_r th_r'' + k_r (th_r - th1) = u_n.

#include <algorithm>
#include <array>

#include "models/pvtol_arm/params.h"

namespace aerocosim::pvtol_arm {

struct DflStructure {
  Case model_case = Case::RC;            ///< the model the law is derived for
  std::array<int, 3> integrators{};      ///< per input u_t, u_r, tau
  std::array<int, 3> relative_degree{};  ///< of y_1, y_2, y_3
  bool compensator = false;              ///< EG: u_r through the compensator (54)
  bool com_output = false;               ///< y = [p_c th12] (generic cases) instead of [p_m th12]
  int order() const { return *std::max_element(relative_degree.begin(), relative_degree.end()); }
};

DflStructure dflStructure(Case c);

/// Design parameters of the EG compensator (54).
struct CompensatorParams {
  double Jr = 0.01;  ///< [kg m^2]
  double kr = 2.0;   ///< [Nm/rad]
};

}  // namespace aerocosim::pvtol_arm
