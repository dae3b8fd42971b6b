#pragma once
/// @file
/// A fixed-step explicit Runge-Kutta integrator of our own for the plant (erk8, erk4, rk6; see
/// integrators/explicit_tableaus.h). It replaces ARKODE's ERKStep at a fixed step, whose per-step
/// machinery (vector operations through N_Vector function pointers, step bookkeeping) cost
/// three times the model itself. For erk8 and erk4 it computes what ARKODE 5.4 computes, bit
/// for bit: the same coefficients, each stage and the solution summed in ARKODE's order
/// (w_0 F_0 + w_1 F_1 + ... + x, like N_VLinearCombination), the stage times t + c_i h, the
/// step's time t + h, and ARKODE's last-stage reuse where the tableau asks for it.
///
/// Two savings ARKODE does not make, neither of which changes a bit. Each sum skips its
/// zero-weight terms: a term 0 * F changes a partial sum only if the sum is a zero (it may
/// flip -0 to +0), and such a difference is wiped out by the next nonzero term; so the skipping
/// sum equals the full one wherever the result is not a zero, and where it is a zero (rare:
/// a component at rest) the component is summed again with every term, signs of zeros and
/// all. And a stage whose every weight is zero (Fehlberg's 11th, Zonneveld's 5th: they serve
/// only the embedded error estimate) is evaluated only if such a re-summation needs it. Both
/// hold for every finite right-hand side.

#include <cstddef>
#include <vector>

#include "integrators/explicit_tableaus.h"

namespace aerocosim {

class FixedStepRk {
 public:
  /// f(t, x, xdot, user): the right-hand side; must not allocate.
  using Rhs = void (*)(double t, const double* x, double* xdot, void* user);
  /// combine()'s sum for one state size: (w, terms, number of terms, stages, x, out); true if
  /// a component of out is a zero.
  using Sum = bool (*)(const double*, const int*, std::size_t, const double*, const double*, double*);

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
  /// out = sum_j w[j] F_j + x over the stages j < stages, in ARKODE's order; terms lists the
  /// stages of the nonzero weights.
  void combine(const double* w, const std::vector<int>& terms, int stages, double* out);
  /// Component i of that sum with every term, zero weights included (dead stages evaluated).
  double combineExactly(const double* w, int stages, int i);
  double* F(int k) { return &stages_[static_cast<std::size_t>(k) * n_]; }

  int n_;
  Rhs rhs_;
  void* user_;
  const ExplicitTableau& tableau_;
  double h_;
  Sum sum_;                                    ///< the sum for this state size, if one is compiled for it
  std::vector<double> hA_, hb_;                ///< h A (row-major), h b: ARKODE's stage coefficients
  std::vector<char> dead_;                     ///< stages with every weight zero
  std::vector<std::vector<int>> stage_terms_;  ///< per stage, the stages of its nonzero weights
  std::vector<int> solution_terms_;            ///< the same for the solution
  std::vector<char> evaluated_;                ///< in the current step
  std::vector<double> stages_, y_, x_;
  std::vector<double> on_demand_;  ///< the Y of dead stages evaluated on demand, one row each
  double t_ = 0.0;
  bool restarted_ = true;
  long evaluations_ = 0;
};

}  // namespace aerocosim
