#pragma once
/// @file
/// A fixed-step explicit Runge-Kutta integrator of our own for the plant (erk8, erk4, rk6; see
/// plant/explicit_tableaus.h). It replaces ARKODE's ERKStep at a fixed step, whose per-step
/// machinery (vector operations through N_Vector function pointers, step bookkeeping) cost
/// three times the model itself. For erk8 and erk4 it computes what ARKODE 5.4 computes, bit
/// for bit: the same coefficients, each stage and the solution summed in ARKODE's order
/// (w_0 F_0 + w_1 F_1 + ... + x, like N_VLinearCombination), the stage times t + c_i h, the
/// step's time t + h, and ARKODE's last-stage reuse where the tableau asks for it.
///
/// One saving ARKODE does not make: a stage whose every weight is zero (Fehlberg's stage 11,
/// Zonneveld's stage 5: they serve only the embedded error estimate) is not evaluated. Adding
/// its term 0 * F_k to a partial sum z leaves z unchanged unless z is -0 (the sign of F_k then
/// decides the sign of the zero), so in that one case the stage is evaluated after all and the
/// term added: the results stay ARKODE's for every finite right-hand side.

#include <vector>

#include "plant/explicit_tableaus.h"

namespace aerocosim {

class FixedStepRk {
 public:
  /// f(t, x, xdot, user): the right-hand side; must not allocate.
  using Rhs = void (*)(double t, const double* x, double* xdot, void* user);

  FixedStepRk(int n, Rhs rhs, void* user, const ExplicitTableau& tableau, double step_s);

  /// Restarts at (t, x): the next step evaluates f at its start.
  void reset(double t, const double* x);
  /// Takes whole steps up to t_out (which must be a whole number of steps away, up to the
  /// rounding of the summed steps); x receives the state there.
  void advanceTo(double t_out, double* x);
  long rhsEvaluations() const { return evaluations_; }
  const ExplicitTableau& tableau() const { return tableau_; }

 private:
  void step();
  /// F_k = f(t + c_k h, Y_k), Y_k from the stages before it.
  void evaluateStage(int k);
  /// out = sum_j w[j] F_j + x over the stages j < stages, in ARKODE's order.
  void combine(const double* w, int stages, double* out);
  double* F(int k) { return &stages_[static_cast<std::size_t>(k) * n_]; }

  int n_;
  Rhs rhs_;
  void* user_;
  const ExplicitTableau& tableau_;
  double h_;
  std::vector<double> hA_, hb_;    ///< h A (row-major), h b: ARKODE's stage coefficients
  std::vector<char> dead_;         ///< stages with every weight zero
  std::vector<char> evaluated_;    ///< in the current step
  std::vector<double> stages_, y_, x_;
  std::vector<double> on_demand_;  ///< the Y of dead stages evaluated on demand, one row each
  double t_ = 0.0;
  bool restarted_ = true;
  long evaluations_ = 0;
};

}  // namespace aerocosim
