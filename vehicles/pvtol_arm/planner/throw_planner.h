#pragma once
/// @file
/// Solves the throw problem (throw_problem.h) with IPOPT (exact first derivatives, a
/// limited-memory Hessian), then refines the constraint grid: wherever a check on a grid a
/// hundred times finer than the problem's finds a bound violated by more than 1e-7, that point
/// joins the problem and IPOPT continues from the last solution. The worst violations on grids
/// 10x and 100x finer are reported (none may exceed 1e-6 on the 10x one).

#include <string>

#include "vehicles/pvtol_arm/planner/throw_problem.h"

namespace aerocosim::pvtol_arm {

struct ThrowPlan {
  std::string status;  ///< IPOPT's final status (solve_succeeded, ...)
  bool succeeded = false;
  int iterations = 0;    ///< IPOPT iterations, all refinement rounds
  int refinements = 0;   ///< rounds that added points
  int extra_points = 0;  ///< points the refinement added
  double solve_time_s = 0.0;
  double objective = 0.0;
  ThrowProblem::Violation violation;       ///< worst, on the grid 10x finer than spec.grid_s
  ThrowProblem::Violation violation_fine;  ///< worst, on the grid 100x finer
  double check_spacing_s = 0.0;
  ReleaseState release;
  Eigen::VectorXd x;  ///< the coefficients of the free outputs
};

/// progress: if given, one line per IPOPT round. start: the flat outputs to start from (e.g. a
/// neighbouring plan, for continuation in k_e); the rest point when null.
ThrowPlan planThrow(const ThrowSpec& spec, std::ostream* progress = nullptr, const FlatOutputSpline* start = nullptr);

}  // namespace aerocosim::pvtol_arm
