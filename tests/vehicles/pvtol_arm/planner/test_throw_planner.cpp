// The throw planner: the spline it optimises, the exact derivatives it hands IPOPT, the
// flatness map it trusts (its states and inputs satisfy the dynamics), and small solves that
// must meet every bound on a finer grid and repeat bit for bit.
#include <cmath>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "controller/pvtol_arm/flat_output_plan.h"
#include "controller/pvtol_arm/flatness_jets.h"
#include "models/pvtol_arm/grasp.h"
#include "vehicles/pvtol_arm/planner/throw_plan_files.h"
#include "vehicles/pvtol_arm/planner/throw_planner.h"

namespace aerocosim::pvtol_arm {
namespace {

/// A spline of the given span with smooth random-ish coefficients around the hover point.
FlatOutputSpline wigglySpline(int segments, double h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::array<std::vector<double>, 3> c;
  const double y0[3] = {0.0, -1.0, 0.0}, amp[3] = {0.2, 0.1, 0.3};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < FlatOutputSpline::coefficientCount(segments); ++k) c[i].push_back(y0[i] + amp[i] * u(rng));
  return FlatOutputSpline(0.0, h, segments, c);
}

TEST(FlatOutputSpline, BasisIsAPartitionOfUnityAndMatchesItsJets) {
  const auto& basis = uniformBsplineBasis();
  for (double u : {0.0, 0.3, 0.77, 1.0}) {
    double sum = 0.0;
    for (const auto& p : basis) {
      double v = 0.0;
      for (int j = 7; j >= 0; --j) v = v * u + p[j];
      EXPECT_GE(v, -1e-15);
      sum += v;
    }
    EXPECT_NEAR(sum, 1.0, 1e-14);
  }
  const FlatOutputSpline s = wigglySpline(6, 0.2, 1);
  for (double t : {0.05, 0.41, 0.9, 1.13}) {
    const auto b = s.basis(t, 4);
    const FlatOutputReference r = s.at(t);
    for (int order = 0; order <= 4; ++order)
      for (int i = 0; i < 3; ++i) {
        double v = 0.0;
        for (int k = 0; k <= 7; ++k) v += s.coefficients()[i][b.segment + k] * b.w[order][k];
        EXPECT_NEAR(v, r.d[order][i], 1e-9 * (1.0 + std::abs(v))) << "t " << t << " order " << order;
      }
  }
}

TEST(FlatOutputSpline, IsSmoothToTheSixthDerivativeAcrossKnots) {
  const FlatOutputSpline s = wigglySpline(5, 0.25, 2);
  for (double knot : {0.25, 0.5, 0.75}) {
    const FlatOutputReference left = s.at(knot - 1e-9), right = s.at(knot + 1e-9);
    for (int order = 0; order <= 6; ++order)
      for (int i = 0; i < 3; ++i) {
        const double scale =
            1.0 + std::abs(left.d[order][i]) + std::abs(left.d[std::min(order + 1, 6)][i]) * 1e-9 * 1e3;
        EXPECT_NEAR(left.d[order][i], right.d[order][i], 1e-5 * scale) << "knot " << knot << " order " << order;
      }
  }
}

/// The paper's problem (97)-(100): the same, ending at the release.
ThrowSpec toRelease(ThrowSpec spec) {
  spec.horizon = ThrowHorizon::ToRelease;
  spec.end_s = spec.release_s;
  return spec;
}

ThrowSpec smallSpec(Case c, bool hold) {
  ThrowSpec spec;
  spec.plant_case = c;
  spec.params = nominalParams(c);
  spec.hold_altitude = hold;
  spec.segment_s = 0.2;
  spec.grid_s = 0.02;
  return spec;
}

/// The rest point with every coefficient moved by up to 5 cm (or rad).
Eigen::VectorXd nearRest(const ThrowProblem& problem, unsigned seed) {
  Eigen::VectorXd x = problem.restGuess();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (int k = 0; k < x.size(); ++k) x[k] += u(rng);
  return x;
}

// Every derivative IPOPT is given agrees with central differences of the same evaluation.
TEST(ThrowProblem, GradientAndJacobianAreExact) {
  for (Case c : {Case::RC, Case::EC})
    for (ThrowHorizon horizon : {ThrowHorizon::ToRest, ThrowHorizon::ToRelease}) {
      ThrowSpec spec = smallSpec(c, false);
      if (horizon == ThrowHorizon::ToRelease) spec = toRelease(spec);
      const ThrowProblem problem(spec);
      const Eigen::VectorXd x = nearRest(problem, 3);
      ThrowProblem::Evaluation e0;
      problem.evaluate(x, e0);
      std::vector<int> rows, cols;
      problem.jacobianStructure(rows, cols);
      Eigen::MatrixXd J = Eigen::MatrixXd::Zero(problem.constraintCount(), problem.variableCount());
      for (size_t k = 0; k < rows.size(); ++k) J(rows[k], cols[k]) += e0.jacobian[k];
      double worst_g = 0.0, worst_f = 0.0;
      for (int k = 0; k < x.size(); ++k) {
        const double h = 1e-6;
        Eigen::VectorXd xp = x, xm = x;
        xp[k] += h;
        xm[k] -= h;
        ThrowProblem::Evaluation ep, em;
        problem.evaluate(xp, ep);
        problem.evaluate(xm, em);
        const double df = (ep.objective - em.objective) / (2 * h);
        worst_f = std::max(worst_f, std::abs(df - e0.gradient[k]) / (1.0 + std::abs(df)));
        const Eigen::VectorXd dg = (ep.g - em.g) / (2 * h);
        for (int r = 0; r < problem.constraintCount(); ++r)
          worst_g = std::max(worst_g, std::abs(dg[r] - J(r, k)) / (1.0 + std::abs(dg[r])));
      }
      EXPECT_LT(worst_f, 1e-5) << caseName(c);
      EXPECT_LT(worst_g, 1e-5) << caseName(c);
    }
}

// The Hessian of the Lagrangian sigma f + lambda^T g against central differences of its
// gradient (the exact first derivatives above), for each case, horizon and a held altitude;
// every entry outside the structure must be zero in the differences too.
TEST(ThrowProblem, HessianOfTheLagrangianIsExact) {
  for (Case c : {Case::RC, Case::EC})
    for (bool hold : {false, true})
      for (ThrowHorizon horizon : {ThrowHorizon::ToRest, ThrowHorizon::ToRelease}) {
        ThrowSpec spec = smallSpec(c, hold);
        if (horizon == ThrowHorizon::ToRelease) spec = toRelease(spec);
        const ThrowProblem problem(spec);
        const Eigen::VectorXd x = nearRest(problem, 5);
        std::mt19937 rng(6);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        Eigen::VectorXd lambda(problem.constraintCount());
        for (int r = 0; r < lambda.size(); ++r) lambda[r] = u(rng);
        const double sigma = 0.7;
        Eigen::VectorXd values;
        problem.hessian(x, sigma, lambda.data(), values);
        std::vector<int> rows, cols;
        problem.hessianStructure(rows, cols);
        ASSERT_EQ(static_cast<int>(values.size()), problem.hessianNonzeros());
        Eigen::MatrixXd h = Eigen::MatrixXd::Zero(x.size(), x.size());
        for (size_t k = 0; k < rows.size(); ++k) {
          ASSERT_GE(rows[k], cols[k]) << "the lower triangle";
          h(rows[k], cols[k]) = h(cols[k], rows[k]) = values[k];
        }
        // The Lagrangian's gradient from the evaluation: sigma grad f + J^T lambda.
        auto lagrangianGradient = [&](const Eigen::VectorXd& at) {
          ThrowProblem::Evaluation e;
          problem.evaluate(at, e);
          std::vector<int> jr, jc;
          problem.jacobianStructure(jr, jc);
          Eigen::VectorXd grad = sigma * e.gradient;
          for (size_t k = 0; k < jr.size(); ++k) grad[jc[k]] += lambda[jr[k]] * e.jacobian[k];
          return grad;
        };
        double worst = 0.0, scale = 0.0;
        for (int k = 0; k < x.size(); ++k) {
          const double step = 1e-6;
          Eigen::VectorXd xp = x, xm = x;
          xp[k] += step;
          xm[k] -= step;
          const Eigen::VectorXd column = (lagrangianGradient(xp) - lagrangianGradient(xm)) / (2 * step);
          worst = std::max(worst, (column - h.col(k)).cwiseAbs().maxCoeff());
          scale = std::max(scale, column.cwiseAbs().maxCoeff());
        }
        EXPECT_GT(scale, 1.0) << "a Hessian worth checking";
        EXPECT_LT(worst, 1e-5 * scale) << caseName(c) << (hold ? " held" : "") << " worst " << worst << " of " << scale;
      }
}

// The planned states and inputs satisfy the dynamics (1): M(q) qdd = G u - c - g, with qdd
// from the flatness map's own jets, before and after the release.
TEST(ThrowProblem, PlannedStatesAndInputsSatisfyTheDynamics) {
  for (Case c : {Case::RC, Case::EC}) {
    const ThrowSpec spec = smallSpec(c, false);
    const ThrowProblem problem(spec);
    const FlatOutputSpline s = wigglySpline(10, 0.2, 4);
    for (double t : {0.13, 0.77, 1.41}) {
      const bool holding = t < spec.release_s;
      const ThrowSample smp = problem.sample(s, t, holding);
      const Params p = holding ? pvtol_arm::withGraspedObject(spec.params, spec.object_mass_kg) : spec.params;
      double qdd[5];
      const double u[3] = {smp.u[0], smp.u[1], smp.u[2]};
      pvtol_arm::forwardDynamics(p, smp.q.data(), smp.qd.data(), u, qdd);
      // The configuration's second derivatives from jets of the outputs (order 4 suffices).
      std::array<Jet<4>, 3> y;
      const double fact[5] = {1, 1, 2, 6, 24};
      for (int i = 0; i < 3; ++i)
        for (int r = 0; r < 5; ++r) y[i].c[r] = smp.y[r][i] / fact[r];
      const auto f = flatJets(p, false, y);
      for (int i = 0; i < p.nq(); ++i) EXPECT_NEAR(qdd[i], f.q[i].derivative(2), 1e-8) << caseName(c) << " q" << i;
    }
  }
}

TEST(ThrowPlanner, SmallPlanMeetsEveryBoundOnAFinerGridAndRepeatsExactly) {
  ThrowSpec spec = smallSpec(Case::RC, true);
  const ThrowPlan a = planThrow(spec);
  ASSERT_TRUE(a.succeeded) << a.status;
  EXPECT_LT(a.violation.amount, 1e-6);
  // An independent check, 100x finer than the problem's grid.
  const ThrowProblem problem(spec);
  EXPECT_LT(problem.worstViolation(a.x, spec.grid_s / 100.0).amount, 1e-6);
  EXPECT_GT(a.release.distance_past_ee_m, 0.5);  // it throws forward, far
  EXPECT_NEAR(a.release.distance_m, a.release.p_e.x() + a.release.distance_past_ee_m, 1e-12);
  const ThrowPlan b = planThrow(spec);
  EXPECT_EQ(flatOutputPlanJson(throwFlatOutputPlan(spec, a)), flatOutputPlanJson(throwFlatOutputPlan(spec, b)));
  // The file round-trips.
  const FlatOutputPlan back = parseFlatOutputPlan(flatOutputPlanJson(throwFlatOutputPlan(spec, a)), "plan");
  EXPECT_EQ(back.spline.coefficients(), problem.spline(a.x).coefficients());
  EXPECT_THROW(parseFlatOutputPlan("{\"format\": \"other\"}", "x.json"), std::runtime_error);
}

// The exact Hessian and IPOPT's quasi-Newton one (with the refinement the plans before it had)
// reach the same optimum, the exact one in fewer iterations.
TEST(ThrowPlanner, ExactAndQuasiNewtonHessiansReachTheSameThrow) {
  ThrowSpec exact = smallSpec(Case::RC, true), quasi = exact;
  quasi.exact_hessian = false;
  quasi.refine_every_point = true;
  const ThrowPlan a = planThrow(exact), b = planThrow(quasi);
  ASSERT_TRUE(a.succeeded && b.succeeded) << a.status << " " << b.status;
  EXPECT_NEAR(a.release.distance_past_ee_m, b.release.distance_past_ee_m, 1e-4);
  EXPECT_NEAR(a.objective, b.objective, 1e-5 * std::abs(b.objective));
  EXPECT_LT(a.violation.amount, 1e-6);
  EXPECT_LT(a.extra_points, b.extra_points) << "a few points per overshoot, not every one";
}

// The paper's problem ends at t_L: rest rows at the start only, no point after the release, and
// its optimum costs no more than ours (a plan to rest, cut at t_L, is one of its candidates and
// pays the running cost after t_L on top). What it buys is the state it ends in: at the bounds.
TEST(ThrowPlanner, ThePapersProblemEndsAtTheReleaseAndCostsNoMoreThanOurs) {
  for (Case c : {Case::RC}) {  // the small EC plan to rest takes IPOPT's 3000 iterations: a minute
    const ThrowSpec ours = smallSpec(c, true), papers = toRelease(ours);
    const ThrowProblem p_ours(ours), p_papers(papers);
    EXPECT_LT(p_papers.variableCount(), p_ours.variableCount());
    EXPECT_LT(p_papers.constraintCount(), p_ours.constraintCount());
    const ThrowPlan a = planThrow(ours), b = planThrow(papers);
    ASSERT_TRUE(a.succeeded && b.succeeded) << a.status << " " << b.status;
    EXPECT_LT(b.violation.amount, 1e-6);
    EXPECT_LE(b.objective, a.objective + 1e-6) << caseName(c);
    EXPECT_GT(b.release.distance_past_ee_m, 0.5) << caseName(c);
    EXPECT_EQ(p_papers.spline(b.x).t1(), papers.release_s);
    const ThrowSample end = p_papers.sample(p_papers.spline(b.x), papers.release_s, true);
    EXPECT_GT(std::abs(end.y[1][0]), 1.0) << "the paper's optimum is still moving fast at t_L";
  }
  ThrowSpec bad = toRelease(smallSpec(Case::RC, false));
  bad.end_s = 2.0;
  EXPECT_THROW(ThrowProblem{bad}, std::invalid_argument);
}

// Every committed plan that is flown (the rc_throw / ec_throw / ec30_throw scenarios, the design
// curve's k_e; not the plan.json records) meets every bound of Table V on grids 10x and 100x
// finer than the planner's, and starts and ends at rest.
TEST(ThrowPlanner, CommittedPlansMeetEveryBound) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::recursive_directory_iterator(AEROCOSIM_SOURCE_DIR "/scenarios/plans")) {
    const std::string path = e.path().string();
    if (e.is_regular_file() && e.path().extension() == ".json" && path.find(".plan.json") == std::string::npos)
      names.push_back(path);
  }
  EXPECT_GE(names.size(), 8u) << "rc_throw and the design curve's k_e";
  for (const std::string& name : names) {
    const FlatOutputPlan plan = readFlatOutputPlan(name);
    ThrowSpec spec;
    ASSERT_TRUE(parseCase(plan.plant_case, spec.plant_case)) << name;
    spec.params = nominalParams(spec.plant_case);
    if (spec.plant_case == Case::EC) spec.params.ke = plan.ke;
    spec.object_mass_kg = plan.object_mass_kg;
    spec.release_s = plan.release_time_s;
    spec.end_s = plan.spline.t1();
    spec.segment_s = plan.spline.segmentLength();
    spec.hold_altitude = true;
    const ThrowProblem problem(spec);
    for (double z : plan.spline.coefficients()[1]) ASSERT_EQ(z, spec.z_star_m) << name;  // the altitude is held
    Eigen::VectorXd x(problem.variableCount());
    const int n = FlatOutputSpline::coefficientCount(plan.spline.segments());
    for (int k = 0; k < n; ++k) {
      x[k] = plan.spline.coefficients()[0][k];
      x[n + k] = plan.spline.coefficients()[2][k];
    }
    EXPECT_LT(problem.worstViolation(x, spec.grid_s / 10.0).amount, 1e-6) << name;
    EXPECT_LT(problem.worstViolation(x, spec.grid_s / 100.0).amount, 1e-6) << name;
    for (double t : {0.0, spec.end_s}) {
      const FlatOutputReference r = plan.spline.at(t);
      for (int order = 1; order <= 4; ++order)
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.d[order][i], 0.0, 1e-7) << name << " t " << t << " order " << order;
    }
    EXPECT_NEAR(problem.release(x).distance_past_ee_m, plan.planned_distance_past_ee_m, 1e-12) << name;
  }
}

}  // namespace
}  // namespace aerocosim::pvtol_arm
