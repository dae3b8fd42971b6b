#include "integrators/ode_integrator.h"

#include <cmath>
#include <stdexcept>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace aerocosim {
namespace {

void check(int flag, const char* what) {
  if (flag < 0)
    throw std::runtime_error(std::string("SUNDIALS: ") + what + " failed with flag " + std::to_string(flag));
}

int sundialsRhs(realtype t, N_Vector y, N_Vector ydot, void* self) {
  static_cast<OdeIntegrator*>(self)->evaluate(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

}  // namespace

OdeIntegrator::OdeIntegrator(int n, Rhs rhs, void* user, IntegrationMethod method, double fixed_step_s, double rtol,
                             double atol)
    : n_(n), rhs_(rhs), user_(user) {
  if (const ExplicitTableau* tableau = explicitTableauOf(method)) {
    rk_ = std::make_unique<FixedStepRk>(n, rhs, user, *tableau, fixed_step_s);
    return;
  }
  SUNContext ctx = nullptr;
  check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  ctx_ = ctx;
  N_Vector y = N_VNew_Serial(n, ctx);
  N_VConst(0.0, y);
  y_ = y;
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
}

OdeIntegrator::~OdeIntegrator() {
  if (rk_) return;
  CVodeFree(&mem_);
  SUNLinSolFree(static_cast<SUNLinearSolver>(LS_));
  SUNMatDestroy(static_cast<SUNMatrix>(A_));
  N_VDestroy(static_cast<N_Vector>(y_));
  SUNContext ctx = static_cast<SUNContext>(ctx_);
  SUNContext_Free(&ctx);
}

void OdeIntegrator::reset(double t, const double* x) {
  if (rk_) {
    rk_->reset(t, x);
    return;
  }
  N_Vector y = static_cast<N_Vector>(y_);
  double* d = N_VGetArrayPointer(y);
  for (int i = 0; i < n_; ++i) d[i] = x[i];
  check(CVodeReInit(mem_, t, y), "CVodeReInit");
}

void OdeIntegrator::advanceTo(double t_out, double* x) {
  if (rk_) {
    rk_->advanceTo(t_out, x);
    return;
  }
  N_Vector y = static_cast<N_Vector>(y_);
  double t_reached = 0.0;
  check(CVodeSetStopTime(mem_, t_out), "CVodeSetStopTime");
  check(CVode(mem_, t_out, y, &t_reached, CV_NORMAL), "CVode");
  const double* d = N_VGetArrayPointer(y);
  for (int i = 0; i < n_; ++i) x[i] = d[i];
}

}  // namespace aerocosim
