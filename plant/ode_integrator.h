#pragma once
/// @file
/// SUNDIALS adapter: advances dx/dt = f(t, x) over one communication step.
/// "erk8": ARKODE ERKStep, Fehlberg 13-7-8 (8th order) at a fixed step, like the paper's
/// ode8 at 1 kHz. "erk4": ARKODE's Zonneveld 5-3-4 (fourth order) at the same fixed step
/// (5 right-hand sides a step instead of 13). "cvode": CVODE BDF with a dense Newton solver and tolerances.
/// The adapter owns the solver objects; the model stays a pure function.

#include <string>

namespace aerocosim {

class OdeIntegrator {
 public:
  /// f(t, x, xdot, user): the right-hand side; must not allocate.
  using Rhs = void (*)(double t, const double* x, double* xdot, void* user);

  OdeIntegrator(int n, Rhs rhs, void* user, const std::string& method, double fixed_step_s, double rtol, double atol);
  ~OdeIntegrator();
  OdeIntegrator(const OdeIntegrator&) = delete;
  OdeIntegrator& operator=(const OdeIntegrator&) = delete;

  /// Restarts at (t, x): call at every input discontinuity.
  void reset(double t, const double* x);
  /// Integrates from the current time to t_out; x receives the state at t_out.
  void advanceTo(double t_out, double* x);
  long rhsEvaluations() const { return evaluations_; }
  /// The right-hand side as SUNDIALS calls it.
  void evaluate(double t, const double* x, double* xdot) {
    ++evaluations_;
    rhs_(t, x, xdot, user_);
  }

 private:
  int n_;
  Rhs rhs_;
  void* user_;
  bool cvode_;
  double step_;  ///< [s] fixed step (erk8, erk4)
  void* ctx_ = nullptr;   // SUNContext
  void* y_ = nullptr;     // N_Vector
  void* mem_ = nullptr;   // ERKStep or CVODE memory
  void* A_ = nullptr;     // SUNMatrix (cvode)
  void* LS_ = nullptr;    // SUNLinearSolver (cvode)
  long evaluations_ = 0;
};

}  // namespace aerocosim
