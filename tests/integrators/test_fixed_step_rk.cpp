// The plant's own fixed-step Runge-Kutta (integrators/fixed_step_rk.h): erk8 and erk4 compute what
// ARKODE 5.4's ERKStep computes, bit for bit (its tables, its order of operations, its
// restarts), on the PVTOL model with inputs and a model switch held piecewise as the plant
// holds them; rk6 is sixth order, and its error against erk8 and tight CVODE is stated.
#include <cmath>
#include <cstring>
#include <functional>
#include <vector>

#include <Eigen/Core>
#include <arkode/arkode_butcher_erk.h>
#include <arkode/arkode_erkstep.h>
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include "integrators/fixed_step_rk.h"
#include "integrators/ode_integrator.h"
#include "models/pvtol_arm/grasp.h"
#include "models/pvtol_arm/model.h"
#include "tests/integrators/integrate_on_a_grid.h"

namespace aerocosim {
namespace {

/// The PVTOL with a held input and, from switch_tick on, a grasped object (a model switch).
struct Arm {
  pvtol_arm::Params p, loaded;
  bool grasped = false;
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  static void rhs(double, const double* x, double* xdot, void* self) {
    auto* me = static_cast<Arm*>(self);
    const pvtol_arm::Params& p = me->grasped ? me->loaded : me->p;
    const int n = p.nq();
    for (int i = 0; i < n; ++i) xdot[i] = x[n + i];
    pvtol_arm::forwardDynamics(p, x, x + n, me->u.data(), xdot + n);
  }
};

Eigen::VectorXd initialState(int n) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * n);
  x[1] = -1.0;
  x[2] = 0.3;
  x[3] = -0.8;
  x[n + 0] = 0.4;
  x[n + 2] = 2.0;
  x[n + 3] = -3.0;
  if (n == 5) {
    x[4] = -0.5;
    x[n + 4] = 1.0;
  }
  return x;
}

/// ARKODE's ERKStep at a fixed step, set up as the plant set it up before it had its own RK.
class ArkodeErk {
 public:
  ArkodeErk(int n, FixedStepRk::Rhs rhs, void* user, ARKODE_ERKTableID table, double h)
      : rhs_(rhs), user_(user), h_(h) {
    SUNContext_Create(nullptr, &ctx_);
    y_ = N_VNew_Serial(n, ctx_);
    N_VConst(0.0, y_);
    mem_ = ERKStepCreate(&ArkodeErk::f, 0.0, y_, ctx_);
    ERKStepSetTableNum(mem_, table);
    ERKStepSetFixedStep(mem_, h);
    ERKStepSetUserData(mem_, this);
    ERKStepSetMaxNumSteps(mem_, 100000);
    ERKStepSetInterpolantDegree(mem_, 1);
  }
  ~ArkodeErk() {
    ERKStepFree(&mem_);
    N_VDestroy(y_);
    SUNContext_Free(&ctx_);
  }
  void reset(double t, const double* x) {
    std::memcpy(N_VGetArrayPointer(y_), x, sizeof(double) * N_VGetLength(y_));
    ERKStepReset(mem_, t, y_);
  }
  void advanceTo(double t_out, double* x) {
    double t = 0.0;
    do {
      ERKStepEvolve(mem_, t_out, y_, &t, ARK_ONE_STEP);
    } while (t < t_out - 0.5 * h_);
    std::memcpy(x, N_VGetArrayPointer(y_), sizeof(double) * N_VGetLength(y_));
  }
  long evaluations = 0;

 private:
  static int f(double t, N_Vector y, N_Vector ydot, void* self) {
    auto* me = static_cast<ArkodeErk*>(self);
    ++me->evaluations;
    me->rhs_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), me->user_);
    return 0;
  }
  FixedStepRk::Rhs rhs_;
  void* user_;
  double h_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  void* mem_ = nullptr;
};

bool bitwiseEqual(const double* a, const double* b, int n) { return std::memcmp(a, b, sizeof(double) * n) == 0; }

TEST(ExplicitTableaus, AreArkodesToTheBit) {
  const std::pair<const ExplicitTableau*, ARKODE_ERKTableID> pairs[] = {{&fehlberg13_7_8(), ARKODE_FEHLBERG_13_7_8},
                                                                        {&zonneveld5_3_4(), ARKODE_ZONNEVELD_5_3_4}};
  for (const auto& [dut, id] : pairs) {
    ARKodeButcherTable ark = ARKodeButcherTable_LoadERK(id);
    ASSERT_EQ(dut->stages, ark->stages) << dut->name;
    for (int i = 0; i < ark->stages; ++i) {
      EXPECT_TRUE(bitwiseEqual(dut->A[i].data(), ark->A[i], ark->stages)) << dut->name << " row " << i;
      EXPECT_TRUE(bitwiseEqual(&dut->b[i], &ark->b[i], 1)) << dut->name << " b " << i;
      EXPECT_TRUE(bitwiseEqual(&dut->c[i], &ark->c[i], 1)) << dut->name << " c " << i;
    }
    ARKodeButcherTable_Free(ark);
  }
}

/// Runs both integrators side by side as the plant drives them: a new input every few steps
/// (restart), a model switch with a restart at switch_tick, irregular restart gaps.
void expectBitIdenticalToArkode(pvtol_arm::Case c, IntegrationMethod method, ARKODE_ERKTableID table) {
  Arm arm;
  arm.p = nominalParams(c);
  arm.loaded = pvtol_arm::withGraspedObject(arm.p, 0.15);
  const int n = 2 * arm.p.nq();
  const double h = 1e-3;
  Eigen::VectorXd x_ours = initialState(arm.p.nq()), x_ark = x_ours;
  FixedStepRk dut(n, &Arm::rhs, &arm, *explicitTableauOf(method), h);
  ArkodeErk ark(n, &Arm::rhs, &arm, table, h);
  dut.reset(0.0, x_ours.data());
  ark.reset(0.0, x_ark.data());
  const int gaps[] = {2, 2, 1, 3, 2, 5};  // steps between restarts
  int next_restart = 0, g = 0;
  for (int k = 0; k < 1500; ++k) {
    if (k == next_restart) {
      arm.u = Eigen::Vector3d(14.0 + std::sin(0.01 * k), 0.05 * std::cos(0.02 * k), 0.3 - 1e-4 * k);
      dut.reset(k * h, x_ours.data());
      ark.reset(k * h, x_ark.data());
      next_restart += gaps[g++ % 6];
    }
    if (k == 700) {  // a grasp: the model switches at a tick, the integrators restart there
      arm.grasped = true;
      dut.reset(k * h, x_ours.data());
      ark.reset(k * h, x_ark.data());
    }
    dut.advanceTo((k + 1) * h, x_ours.data());
    ark.advanceTo((k + 1) * h, x_ark.data());
    ASSERT_TRUE(bitwiseEqual(x_ours.data(), x_ark.data(), n))
        << methodName(method) << " " << caseName(c) << " step " << k << ": " << (x_ours - x_ark).norm();
  }
  EXPECT_GT(std::fabs(x_ours[0] - initialState(arm.p.nq())[0]), 0.1);  // it moved
  // erk8 skips Fehlberg's stage 11 (weight 0 everywhere), erk4 Zonneveld's stage 5.
  EXPECT_LT(dut.rhsEvaluations(), ark.evaluations);
}

TEST(FixedStepRk, Erk8IsArkodesToTheBit) {
  for (pvtol_arm::Case c : {pvtol_arm::Case::RC, pvtol_arm::Case::EC, pvtol_arm::Case::RG, pvtol_arm::Case::EG})
    expectBitIdenticalToArkode(c, IntegrationMethod::Erk8, ARKODE_FEHLBERG_13_7_8);
}

TEST(FixedStepRk, Erk4IsArkodesToTheBit) {
  for (pvtol_arm::Case c : {pvtol_arm::Case::RC, pvtol_arm::Case::EC})
    expectBitIdenticalToArkode(c, IntegrationMethod::Erk4, ARKODE_ZONNEVELD_5_3_4);
}

// Components at rest whose every stage derivative is a zero of either sign, and the time
// in the right-hand side: the skipped stage is evaluated where its zero weight decides the
// sign of a zero, so even the signs of the zeros are ARKODE's.
struct SignedZeros {
  static void rhs(double t, const double* x, double* xdot, void*) {
    xdot[0] = -0.0;
    xdot[1] = std::sin(3000.0 * t) > 0.0 ? 0.0 : -0.0;
    xdot[2] = -x[2] + std::cos(t) * x[0];
    xdot[3] = x[1] * 0.0 - 0.0;
  }
};

TEST(FixedStepRk, SignedZerosAreArkodes) {
  for (const auto& [method, table] : {std::pair{IntegrationMethod::Erk8, ARKODE_FEHLBERG_13_7_8},
                                      {IntegrationMethod::Erk4, ARKODE_ZONNEVELD_5_3_4}}) {
    double ours[4] = {-0.0, -0.0, 1.0, 0.0}, theirs[4];
    std::memcpy(theirs, ours, sizeof ours);
    FixedStepRk dut(4, &SignedZeros::rhs, nullptr, *explicitTableauOf(method), 1e-3);
    ArkodeErk ark(4, &SignedZeros::rhs, nullptr, table, 1e-3);
    dut.reset(0.0, ours);
    ark.reset(0.0, theirs);
    for (int k = 0; k < 200; ++k) {
      if (k % 3 == 0) {
        dut.reset(k * 1e-3, ours);
        ark.reset(k * 1e-3, theirs);
      }
      dut.advanceTo((k + 1) * 1e-3, ours);
      ark.advanceTo((k + 1) * 1e-3, theirs);
      ASSERT_TRUE(bitwiseEqual(ours, theirs, 4)) << methodName(method) << " step " << k;
    }
    EXPECT_TRUE(std::signbit(ours[0]));
  }
}

std::vector<Eigen::VectorXd> integrate(Arm& arm, IntegrationMethod method, double T, double step) {
  return integrateOnAGrid(arm, initialState(arm.p.nq()), method, T, step, 1e-13);
}

// ARKODE 5.4's last-stage reuse in erk8: a step that follows a step starts from the previous
// step's last stage, f(t + h, Y_13), not from f at its solution; Fehlberg 13-7-8 is not FSAL,
// so this is an error of ARKODE's, which erk8 keeps for its payloads' sake. At the plant's
// 1 ms step it moves nothing (below 1e-13 over 1 s of the elastic arm); at 10 ms it is most
// of erk8's error, which evaluating f at the solution (12 evaluations a step instead of 11)
// would cut tenfold.
TEST(FixedStepRk, Erk8sLastStageReuseMattersOnlyAtLongSteps) {
  Arm arm;
  arm.p = nominalParams(pvtol_arm::Case::EC);
  arm.u = Eigen::Vector3d(14.0, 0.05, 0.3);
  ExplicitTableau fresh = fehlberg13_7_8();
  fresh.last_stage_starts_next_step = false;
  for (double h : {1e-3, 1e-2}) {
    const int n = 2 * arm.p.nq();
    Eigen::VectorXd a = initialState(arm.p.nq()), b = a;
    FixedStepRk reuse(n, &Arm::rhs, &arm, fehlberg13_7_8(), h), recompute(n, &Arm::rhs, &arm, fresh, h);
    reuse.reset(0.0, a.data());
    recompute.reset(0.0, b.data());
    reuse.advanceTo(1.0, a.data());
    recompute.advanceTo(1.0, b.data());
    const Eigen::VectorXd tight = integrate(arm, IntegrationMethod::Cvode, 1.0, h).back();
    std::printf("h %g: |reuse - recompute| = %.2e, |reuse - cvode| = %.2e, |recompute - cvode| = %.2e\n", h,
                (a - b).norm(), (a - tight).norm(), (b - tight).norm());
    if (h == 1e-3) {
      EXPECT_LT((a - b).norm(), 1e-13);
    } else {
      EXPECT_GT((a - tight).norm(), 5.0 * (b - tight).norm());
    }
  }
}

// rk6, Butcher's seven-stage sixth-order method: at the plant's 1 ms step over 1 s of forced
// motion it agrees with erk8 to 1e-14 for the rigid arm and 1e-10 for the elastic one (erk4:
// 1e-9 and 2e-5), closer than tight CVODE (1e-13) is to either; its error falls 64-fold when
// the step halves.
TEST(FixedStepRk, Rk6IsSixthOrderAndCloseToErk8AndCvode) {
  for (pvtol_arm::Case c : {pvtol_arm::Case::RC, pvtol_arm::Case::EC}) {
    Arm arm;
    arm.p = nominalParams(c);
    arm.u = Eigen::Vector3d(14.0, 0.05, 0.3);
    const bool elastic = isElastic(c);
    const Eigen::VectorXd erk8 = integrate(arm, IntegrationMethod::Erk8, 1.0, 1e-3).back();
    const Eigen::VectorXd cvode = integrate(arm, IntegrationMethod::Cvode, 1.0, 1e-3).back();
    const Eigen::VectorXd rk6 = integrate(arm, IntegrationMethod::Rk6, 1.0, 1e-3).back();
    const double vs_erk8 = (rk6 - erk8).norm(), vs_cvode = (rk6 - cvode).norm();
    std::printf("%s at 1 ms over 1 s: |rk6 - erk8| = %.2e, |rk6 - cvode| = %.2e, |erk8 - cvode| = %.2e\n",
                caseName(c).c_str(), vs_erk8, vs_cvode, (erk8 - cvode).norm());
    EXPECT_LT(vs_erk8, elastic ? 1e-10 : 1e-14);
    EXPECT_LT(vs_cvode, 2.0 * (erk8 - cvode).norm() + 1e-14);
  }
  Arm arm;  // the order, where the error stands well above the rounding: the spring mode
  arm.p = nominalParams(pvtol_arm::Case::EC);
  arm.u = Eigen::Vector3d(14.0, 0.05, 0.3);
  const Eigen::VectorXd erk8 = integrate(arm, IntegrationMethod::Erk8, 1.0, 1e-3).back();
  const double e1 = (erk8 - integrate(arm, IntegrationMethod::Rk6, 1.0, 1e-2).back()).norm();
  const double e2 = (erk8 - integrate(arm, IntegrationMethod::Rk6, 1.0, 5e-3).back()).norm();
  EXPECT_GT(e1 / e2, 48.0) << e1 << " " << e2;
  EXPECT_LT(e1 / e2, 80.0) << e1 << " " << e2;
}

// A scenario names a method by its text (an unknown one is refused there, naming the key:
// tests/cosim/test_scenario.cpp); every method's name reads back as that method.
TEST(IntegrationMethod, EveryNameReadsBackAsItsMethodAndNoOtherNameIsOne) {
  for (auto m : {IntegrationMethod::Erk8, IntegrationMethod::Erk4, IntegrationMethod::Rk6, IntegrationMethod::Cvode}) {
    IntegrationMethod read = m == IntegrationMethod::Erk8 ? IntegrationMethod::Cvode : IntegrationMethod::Erk8;
    ASSERT_TRUE(parseIntegrationMethod(methodName(m), read)) << methodName(m);
    EXPECT_EQ(read, m) << methodName(m);
  }
  IntegrationMethod untouched = IntegrationMethod::Rk6;
  EXPECT_FALSE(parseIntegrationMethod("euler", untouched));
  EXPECT_FALSE(parseIntegrationMethod("ERK8", untouched));
  EXPECT_EQ(untouched, IntegrationMethod::Rk6);
}

}  // namespace
}  // namespace aerocosim
