#include "vehicles/pvtol_arm/planner/throw_planner.h"

#include <chrono>
#include <ostream>
#include <sstream>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

namespace aerocosim::pvtol_arm {

namespace {

using Ipopt::Index;
using Ipopt::Number;

/// A sparse matrix's structure into IPOPT's arrays.
bool copyStructure(const std::vector<int>& r, const std::vector<int>& c, Index nnz, Index* rows, Index* cols) {
  for (Index k = 0; k < nnz; ++k) {
    rows[k] = r[k];
    cols[k] = c[k];
  }
  return true;
}

/// The throw problem as IPOPT's TNLP; evaluations are cached per x (IPOPT asks for f, grad f,
/// g and the Jacobian at the same point).
class ThrowTnlp : public Ipopt::TNLP {
 public:
  ThrowTnlp(const ThrowProblem& problem, Eigen::VectorXd start, bool exact_hessian)
      : problem_(problem), start_(std::move(start)), exact_hessian_(exact_hessian) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = problem_.variableCount();
    m = problem_.constraintCount();
    nnz_jac = problem_.jacobianNonzeros();
    nnz_h = exact_hessian_ ? problem_.hessianNonzeros() : 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = -2e19;
      x_u[i] = 2e19;
    }
    Eigen::VectorXd lo, hi;
    problem_.constraintBounds(lo, hi);
    for (Index r = 0; r < m; ++r) {
      g_l[r] = lo[r];
      g_u[r] = hi[r];
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = start_[i];
    return true;
  }
  bool eval_f(Index n, const Number* x, bool new_x, Number& f) override {
    at(n, x, new_x);
    f = eval_.objective;
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad) override {
    at(n, x, new_x);
    for (Index i = 0; i < n; ++i) grad[i] = eval_.gradient[i];
    return true;
  }
  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override {
    at(n, x, new_x);
    for (Index r = 0; r < m; ++r) g[r] = eval_.g[r];
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index, Index nnz, Index* rows, Index* cols,
                  Number* values) override {
    if (!values) {
      std::vector<int> r, c;
      problem_.jacobianStructure(r, c);
      return copyStructure(r, c, nnz, rows, cols);
    }
    at(n, x, new_x);
    for (Index k = 0; k < nnz; ++k) values[k] = eval_.jacobian[k];
    return true;
  }
  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool, Index nnz,
              Index* rows, Index* cols, Number* values) override {
    if (!values) {
      std::vector<int> r, c;
      problem_.hessianStructure(r, c);
      return copyStructure(r, c, nnz, rows, cols);
    }
    problem_.hessian(Eigen::Map<const Eigen::VectorXd>(x, n), obj_factor, lambda, hessian_);
    for (Index k = 0; k < nnz; ++k) values[k] = hessian_[k];
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    objective_ = obj;
  }

  const Eigen::VectorXd& solution() const { return solution_; }
  double objective() const { return objective_; }

 private:
  void at(Index n, const Number* x, bool new_x) {
    if (!new_x && have_) return;
    problem_.evaluate(Eigen::Map<const Eigen::VectorXd>(x, n), eval_);
    have_ = true;
  }

  const ThrowProblem& problem_;
  Eigen::VectorXd start_, solution_, hessian_;
  bool exact_hessian_;
  ThrowProblem::Evaluation eval_;
  bool have_ = false;
  double objective_ = 0.0;
};

std::string statusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "solve_succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "solved_to_acceptable_level";
    case Ipopt::Infeasible_Problem_Detected:
      return "infeasible_problem_detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "search_direction_becomes_too_small";
    case Ipopt::Diverging_Iterates:
      return "diverging_iterates";
    case Ipopt::User_Requested_Stop:
      return "user_requested_stop";
    case Ipopt::Feasible_Point_Found:
      return "feasible_point_found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "maximum_iterations_exceeded";
    case Ipopt::Restoration_Failed:
      return "restoration_failed";
    case Ipopt::Error_In_Step_Computation:
      return "error_in_step_computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "maximum_cputime_exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "not_enough_degrees_of_freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "invalid_problem_definition";
    case Ipopt::Invalid_Option:
      return "invalid_option";
    case Ipopt::Invalid_Number_Detected:
      return "invalid_number_detected";
    default:
      return "ipopt_error_" + std::to_string(static_cast<int>(s));
  }
}

}  // namespace

ThrowPlan planThrow(const ThrowSpec& spec, std::ostream* progress, const FlatOutputSpline* start_from) {
  constexpr double kRefineAbove = 1e-7;  // below the 1e-6 a plan must meet on the 10x grid, above IPOPT's tolerances
  constexpr int kMaxRounds = 8;
  const auto start = std::chrono::steady_clock::now();
  ThrowPlan plan;
  plan.check_spacing_s = spec.grid_s / 10.0;
  std::vector<ThrowGridPoint> extra;
  Eigen::VectorXd x = start_from ? ThrowProblem(spec).variablesOf(*start_from) : ThrowProblem(spec).restGuess();
  for (int round = 0;; ++round) {
    ThrowProblem problem(spec, extra);
    Ipopt::SmartPtr<ThrowTnlp> nlp = new ThrowTnlp(problem, x, spec.exact_hessian);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetIntegerValue("print_level", 0);
    app->Options()->SetStringValue("sb", "yes");
    // The exact Hessian (HyperDual numbers through the flatness map) converges in far fewer
    // iterations; the quasi-Newton one made the committed plans and stays selectable.
    app->Options()->SetStringValue("hessian_approximation", spec.exact_hessian ? "exact" : "limited-memory");
    app->Options()->SetStringValue("mu_strategy", "adaptive");
    app->Options()->SetNumericValue("tol", 1e-6);
    app->Options()->SetNumericValue("constr_viol_tol", 1e-9);
    app->Options()->SetNumericValue("bound_relax_factor", 1e-10);  // bounds hold to ~1e-9, not 1e-8 |bound|
    app->Options()->SetIntegerValue("max_iter", spec.max_iterations);
    // MUMPS' automatic fill-reducing ordering picks SCOTCH here, whose randomised
    // heuristics made two solves of the same problem differ in the last bits (and after
    // a few hundred iterations, in the plan); approximate minimum degree is deterministic.
    app->Options()->SetIntegerValue("mumps_pivot_order", 0);
    // No options file: a stray ./ipopt.opt must not change the plan (same input, same plan).
    std::istringstream no_options;
    if (app->Initialize(no_options) != Ipopt::Solve_Succeeded)
      throw std::runtime_error("throw planner: IPOPT did not initialise");
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
    plan.status = statusName(status);
    plan.succeeded = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
    if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); IsValid(stats))
      plan.iterations += stats->IterationCount();
    if (nlp->solution().size() == problem.variableCount()) x = nlp->solution();
    plan.objective = nlp->objective();
    // Refine on a grid 100x finer than the problem's: between its points a bound can only be
    // overshot by ~(spacing^2 / 8) |g''|, far below the 10x check's 1e-6.
    std::vector<ThrowGridPoint> over;
    plan.violation_fine = problem.worstViolation(x, spec.grid_s / 100.0, &over, kRefineAbove);
    plan.violation = problem.worstViolation(x, plan.check_spacing_s);
    if (progress)
      *progress << "plan throw: round " << round << ": " << plan.status << ", " << plan.iterations << " iterations, "
                << problem.constraintCount() << " constraints, worst violation " << plan.violation_fine.amount << " ("
                << quantityName(plan.violation_fine.quantity) << " at t = " << plan.violation_fine.t
                << " s, on a grid 100x finer)" << std::endl;
    plan.release = problem.release(x);
    if (!plan.succeeded || over.empty() || round + 1 >= kMaxRounds) break;
    extra.insert(extra.end(), over.begin(), over.end());
    ++plan.refinements;
  }
  plan.extra_points = static_cast<int>(extra.size());
  plan.x = x;
  plan.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return plan;
}

}  // namespace aerocosim::pvtol_arm
