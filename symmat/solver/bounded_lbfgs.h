// Bound-constrained L-BFGS for a Ceres first-order function.
//
// Ceres' own line-search minimizer has no bounds (ceres-solver issue 230), so this drives the
// reference L-BFGS-B 3.0 (Byrd, Lu, Nocedal, Zhu; Debian's liblbfgsb) through its reverse-
// communication interface. We keep the loop, so the paper's termination rules (section 4:
// change of objective, largest change of a variable, projected gradient norm, each below 1e-7,
// or 500 iterations), progress output, and a best-so-far iterate on failure are ours.
//
// An optional diagonal preconditioner D (Appendix B: the Hessian diagonal at the start) is applied
// as the change of variables y = sqrt(D) x, which gives L-BFGS the initial Hessian D.
#ifndef SYMMAT_SOLVER_BOUNDED_LBFGS_H_
#define SYMMAT_SOLVER_BOUNDED_LBFGS_H_

#include <functional>
#include <string>
#include <vector>

#include <ceres/first_order_function.h>
#include <Eigen/Core>

namespace symmat {

// What the callback sees after an iteration. The objective (and its gradient) was last
// evaluated at x.
struct IterationState {
  int iteration = 0;
  double objective = 0;
  double projected_gradient_norm = 0;
  int num_active_bounds = 0;
  const Eigen::VectorXd& x;
};

struct BoundedLbfgsOptions {
  int max_iterations = 500;
  // Wall-clock budget in seconds, checked after every iteration; 0: none.
  double max_seconds = 0;
  double function_tolerance = 1e-7;  // relative change of the objective
  double step_tolerance = 1e-7;      // largest change of a variable
  double gradient_tolerance = 1e-7;  // infinity norm of the projected gradient
  int memory = 10;                   // L-BFGS correction pairs
  // Positive diagonal preconditioner (empty: none).
  Eigen::VectorXd preconditioner;
  // Called after every iteration; return false to stop.
  std::function<bool(const IterationState&)> callback;
};

struct SolverSummary {
  bool success = false;  // converged or ran to max_iterations without a failure
  std::string message;   // why it stopped
  int iterations = 0;
  int evaluations = 0;
  double initial_objective = 0;
  double final_objective = 0;
  std::vector<double> objective_history;  // per iteration, starting with the initial value
  double seconds = 0;
};

// Minimizes f over lower <= x <= upper starting from *x; *x is the best point found (also when
// the run stops on a failure, e.g. a factorization that is not positive definite).
SolverSummary MinimizeWithBounds(const ceres::FirstOrderFunction& f, const Eigen::VectorXd& lower,
                                 const Eigen::VectorXd& upper, const BoundedLbfgsOptions& options,
                                 Eigen::VectorXd* x);

// The infinity norm of the gradient projected on the box, and the number of active bounds.
double ProjectedGradientNorm(const Eigen::VectorXd& x, const Eigen::VectorXd& gradient,
                             const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                             int* num_active = nullptr);

}  // namespace symmat

#endif  // SYMMAT_SOLVER_BOUNDED_LBFGS_H_
