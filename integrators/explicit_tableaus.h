#pragma once
/// @file
/// Butcher tableaus of the explicit Runge-Kutta methods the plant integrates with at a fixed
/// step (integrators/fixed_step_rk.h). Only the solution's weights b are kept: at a fixed step the
/// embedded error estimate is never used.
///   erk8  Fehlberg 13-7-8 (8th order), the paper's ode8; the same doubles as ARKODE's
///         ARKODE_FEHLBERG_13_7_8 (a test compares them bit for bit)
///   erk4  Zonneveld 5-3-4 as ARKODE's ARKODE_ZONNEVELD_5_3_4: the classical fourth-order
///         method plus a stage used only by the embedding (weight 0)
///   rk6   Butcher's 7-stage sixth-order method with rational coefficients (J. C. Butcher,
///         J. Austral. Math. Soc. 4, 1964): 7 right-hand sides a step against erk8's 12

#include <array>
#include <string>

#include "cosim/integration_method.h"

namespace aerocosim {

struct ExplicitTableau {
  static constexpr int kMaxStages = 13;
  const char* name;
  int stages;
  std::array<std::array<double, kMaxStages>, kMaxStages> A{};  ///< strictly lower triangular
  std::array<double, kMaxStages> b{}, c{};
  /// ARKODE 5.4's ERKStep convention where c_s = 1: a step that follows a step (no restart in
  /// between) takes the last stage's right-hand side as its first, without evaluating f at
  /// the step's solution. Exact only for FSAL tables; erk8 keeps it so that its payloads stay
  /// those of ARKODE's (for Fehlberg 13-7-8 at the plant's 1 ms step the last stage and the
  /// solution agree to the rounding: tests/integrators/test_fixed_step_rk.cpp measures it).
  bool last_stage_starts_next_step = false;
};

const ExplicitTableau& fehlberg13_7_8();
const ExplicitTableau& zonneveld5_3_4();
const ExplicitTableau& butcher7_6();

/// The tableau of a fixed-step method (erk8, erk4, rk6), or nullptr (cvode).
const ExplicitTableau* explicitTableauOf(IntegrationMethod method);

}  // namespace aerocosim
