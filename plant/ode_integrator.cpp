#include "plant/ode_integrator.h"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <stdexcept>

namespace aerocosim {
namespace {

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("SUNDIALS: ") + what + " failed with flag " + std::to_string(flag));
}

int sundialsRhs(realtype t, N_Vector y, N_Vector ydot, void* self) {
  static_cast<OdeIntegrator*>(self)->evaluate(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

}  // namespace

OdeIntegrator::OdeIntegrator(int n, Rhs rhs, void* user, const std::string& method, double fixed_step_s,
                             double rtol, double atol)
    : n_(n), rhs_(rhs), user_(user), cvode_(method == "cvode"), step_(fixed_step_s) {
  if (method != "erk8" && method != "erk4" && method != "cvode")
    throw std::invalid_argument("integrator method must be erk8, erk4 or cvode: " + method);
  SUNContext ctx = nullptr;
  check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  ctx_ = ctx;
  N_Vector y = N_VNew_Serial(n, ctx);
  N_VConst(0.0, y);
  y_ = y;
  if (cvode_) {
    mem_ = CVodeCreate(CV_BDF, ctx);
    if (!mem_) throw std::runtime_error("SUNDIALS: CVodeCreate failed");
    check(CVodeInit(mem_, sundialsRhs, 0.0, y), "CVodeInit");
    check(CVodeSStolerances(mem_, rtol, atol), "CVodeSStolerances");
    check(CVodeSetUserData(mem_, this), "CVodeSetUserData");
    check(CVodeSetMaxNumSteps(mem_, 100000), "CVodeSetMaxNumSteps");
    SUNMatrix A = SUNDenseMatrix(n, n, ctx);
    SUNLinearSolver LS = SUNLinSol_Dense(y, A, ctx);
    A_ = A;
    LS_ = LS;
    check(CVodeSetLinearSolver(mem_, LS, A), "CVodeSetLinearSolver");
  } else {
    mem_ = ERKStepCreate(sundialsRhs, 0.0, y, ctx);
    if (!mem_) throw std::runtime_error("SUNDIALS: ERKStepCreate failed");
    // erk4: Zonneveld 5-3-4, the classical fourth-order Runge-Kutta plus one stage for its
    // embedding (unused at a fixed step). Not a 4-stage table of our own: ARKODE 5.4 takes the
    // last stage of a table with c_s = 1 for the next step's first (3 evaluations a step for
    // the classical table, which then converges at third order only).
    check(ERKStepSetTableNum(mem_, method == "erk4" ? ARKODE_ZONNEVELD_5_3_4 : ARKODE_FEHLBERG_13_7_8),
          "ERKStepSetTableNum");
    check(ERKStepSetFixedStep(mem_, fixed_step_s), "ERKStepSetFixedStep");
    check(ERKStepSetUserData(mem_, this), "ERKStepSetUserData");
    check(ERKStepSetMaxNumSteps(mem_, 100000), "ERKStepSetMaxNumSteps");
    // Steps land on the communication times, so the dense-output interpolant is never
    // evaluated: keep it as cheap as ARKODE allows.
    check(ERKStepSetInterpolantDegree(mem_, 1), "ERKStepSetInterpolantDegree");
  }
}

OdeIntegrator::~OdeIntegrator() {
  if (cvode_) {
    CVodeFree(&mem_);
    SUNLinSolFree(static_cast<SUNLinearSolver>(LS_));
    SUNMatDestroy(static_cast<SUNMatrix>(A_));
  } else {
    ERKStepFree(&mem_);
  }
  N_VDestroy(static_cast<N_Vector>(y_));
  SUNContext ctx = static_cast<SUNContext>(ctx_);
  SUNContext_Free(&ctx);
}

void OdeIntegrator::reset(double t, const double* x) {
  N_Vector y = static_cast<N_Vector>(y_);
  double* d = N_VGetArrayPointer(y);
  for (int i = 0; i < n_; ++i) d[i] = x[i];
  if (cvode_)
    check(CVodeReInit(mem_, t, y), "CVodeReInit");
  else
    check(ERKStepReset(mem_, t, y), "ERKStepReset");
}

void OdeIntegrator::advanceTo(double t_out, double* x) {
  N_Vector y = static_cast<N_Vector>(y_);
  double t_reached = 0.0;
  if (cvode_) {
    check(CVodeSetStopTime(mem_, t_out), "CVodeSetStopTime");
    check(CVode(mem_, t_out, y, &t_reached, CV_NORMAL), "CVode");
  } else {
    // Fixed steps that land on the communication times: one internal step each, no
    // interpolation of the output (ARK_NORMAL with a stop time would interpolate).
    do {
      check(ERKStepEvolve(mem_, t_out, y, &t_reached, ARK_ONE_STEP), "ERKStepEvolve");
    } while (t_reached < t_out - 0.5 * step_);
    if (std::fabs(t_reached - t_out) > 1e-6 * step_)  // rounding of the summed steps aside
      throw std::logic_error("OdeIntegrator: a fixed-step method reaches only multiples of its step; asked for " +
                             std::to_string(t_out) + ", reached " + std::to_string(t_reached));
  }
  const double* d = N_VGetArrayPointer(y);
  for (int i = 0; i < n_; ++i) x[i] = d[i];
}

}  // namespace aerocosim
