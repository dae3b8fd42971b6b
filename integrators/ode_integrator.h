#pragma once
/// @file
/// Advances dx/dt = f(t, x) over one communication step.
/// "erk8": Fehlberg 13-7-8 (8th order) at a fixed step, like the paper's ode8 at 1 kHz (12
/// right-hand sides a step). "erk4": Zonneveld 5-3-4, i.e. the classical fourth-order method
/// (4 a step). Both by integrators/fixed_step_rk.h, bit for bit what ARKODE 5.4's ERKStep computes
/// with these tables (it did before the plant had its own). "rk6": Butcher's sixth-order method (7 a step).
/// "cvode": SUNDIALS CVODE BDF with a dense Newton solver and tolerances.
/// The integrator owns the solver objects; the model stays a pure function.

#include <memory>
#include <string>

#include "cosim/integration_method.h"
#include "integrators/fixed_step_rk.h"

namespace aerocosim {

class OdeIntegrator {
 public:
  /// f(t, x, xdot, user): the right-hand side; must not allocate.
  using Rhs = void (*)(double t, const double* x, double* xdot, void* user);

  OdeIntegrator(int n, Rhs rhs, void* user, IntegrationMethod method, double fixed_step_s, double rtol, double atol);
  ~OdeIntegrator();
  OdeIntegrator(const OdeIntegrator&) = delete;
  OdeIntegrator& operator=(const OdeIntegrator&) = delete;

  /// Restarts at (t, x): call at every input discontinuity.
  void reset(double t, const double* x);
  /// Integrates from the current time to t_out; x receives the state at t_out.
  void advanceTo(double t_out, double* x);
  long rhsEvaluations() const { return rk_ ? rk_->rhsEvaluations() : evaluations_; }
  /// The right-hand side as SUNDIALS calls it.
  void evaluate(double t, const double* x, double* xdot) {
    ++evaluations_;
    rhs_(t, x, xdot, user_);
  }

 private:
  int n_;
  Rhs rhs_;
  void* user_;
  std::unique_ptr<FixedStepRk> rk_;  ///< the fixed-step methods
  void* ctx_ = nullptr;              // SUNContext (cvode)
  void* y_ = nullptr;                // N_Vector (cvode)
  void* mem_ = nullptr;              // CVODE memory
  void* A_ = nullptr;                // SUNMatrix (cvode)
  void* LS_ = nullptr;               // SUNLinearSolver (cvode)
  long evaluations_ = 0;
};

}  // namespace aerocosim
