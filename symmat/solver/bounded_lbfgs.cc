#include "symmat/solver/bounded_lbfgs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>

#include "symmat/internal/lbfgsb_fortran.h"

namespace symmat {
namespace {

constexpr int kTaskLength = 60;

bool TaskIs(const char* task, const char* prefix) {
  return std::strncmp(task, prefix, std::strlen(prefix)) == 0;
}

void SetTask(char* task, const char* value) {
  std::memset(task, ' ', kTaskLength);
  std::memcpy(task, value, std::strlen(value));
}

std::string TaskText(const char* task) {
  std::string text(task, kTaskLength);
  return text.substr(0, text.find_last_not_of(' ') + 1);
}

}  // namespace

double ProjectedGradientNorm(const Eigen::VectorXd& x, const Eigen::VectorXd& gradient,
                             const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                             int* num_active) {
  double norm = 0;
  int active = 0;
  for (int i = 0; i < x.size(); ++i) {
    // The step x - g clipped to the box, as in L-BFGS-B's projgr.
    const double step = std::clamp(x[i] - gradient[i], lower[i], upper[i]) - x[i];
    norm = std::max(norm, std::abs(step));
    if (x[i] <= lower[i] || x[i] >= upper[i]) ++active;
  }
  if (num_active != nullptr) *num_active = active;
  return norm;
}

SolverSummary MinimizeWithBounds(const ceres::FirstOrderFunction& f, const Eigen::VectorXd& lower,
                                 const Eigen::VectorXd& upper, const BoundedLbfgsOptions& options,
                                 Eigen::VectorXd* x) {
  const auto start = std::chrono::steady_clock::now();
  SolverSummary summary;
  const int n = f.NumParameters();
  const Eigen::VectorXd d = options.preconditioner.size() == n
                                ? Eigen::VectorXd(options.preconditioner.cwiseSqrt())
                                : Eigen::VectorXd::Ones(n);
  // Work in y = d .* x.
  Eigen::VectorXd y =
      x->cwiseProduct(d).cwiseMax(lower.cwiseProduct(d)).cwiseMin(upper.cwiseProduct(d));
  const Eigen::VectorXd ly = lower.cwiseProduct(d), uy = upper.cwiseProduct(d);
  const std::vector<int> nbd(n, 2);  // both bounds on every variable
  const int m = options.memory, iprint = -1;
  const double factr = 0.0, pgtol = 0.0;  // L-BFGS-B's own tests are off: ours are below
  std::vector<double> wa(2 * m * n + 5 * n + 11 * m * m + 8 * m);
  std::vector<int> iwa(3 * n), isave(44), lsave(4);
  std::vector<double> dsave(29);
  char task[kTaskLength], csave[kTaskLength];
  SetTask(task, "START");
  SetTask(csave, "");

  double fy = 0;
  Eigen::VectorXd gy(n), gx(n), xs(n);
  Eigen::VectorXd best_x = *x, previous_x = *x;
  double best_f = std::numeric_limits<double>::infinity(), previous_f = 0;
  auto finish = [&](bool success, const std::string& message) {
    summary.success = success;
    summary.message = message;
    summary.final_objective = best_f;
    *x = best_x;
    summary.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return summary;
  };

  while (true) {
    setulb_(&n, &m, y.data(), ly.data(), uy.data(), nbd.data(), &fy, gy.data(), &factr, &pgtol,
            wa.data(), iwa.data(), task, &iprint, csave, lsave.data(), isave.data(), dsave.data(),
            kTaskLength, kTaskLength);
    if (TaskIs(task, "FG")) {
      xs = (y.cwiseQuotient(d)).cwiseMax(lower).cwiseMin(upper);
      ++summary.evaluations;
      if (!f.Evaluate(xs.data(), &fy, gx.data()) || !std::isfinite(fy) || !gx.allFinite()) {
        std::ostringstream msg;
        msg << "evaluation failed at iteration " << summary.iterations
            << " (the best point so far is kept)";
        return finish(false, msg.str());
      }
      gy = gx.cwiseQuotient(d);
      if (summary.evaluations == 1) {
        summary.initial_objective = fy;
        summary.objective_history.push_back(fy);
        best_f = previous_f = fy;
        best_x = previous_x = xs;
        if (options.max_iterations <= 0) return finish(true, "reached the iteration limit");
      }
      continue;
    }
    if (TaskIs(task, "NEW_X")) {
      ++summary.iterations;
      summary.objective_history.push_back(fy);
      if (fy < best_f) {
        best_f = fy;
        best_x = xs;
      }
      int active = 0;
      const double pg = ProjectedGradientNorm(xs, gx, lower, upper, &active);
      const double df =
          std::abs(previous_f - fy) / std::max({std::abs(fy), std::abs(previous_f), 1.0});
      const double dx = (xs - previous_x).lpNorm<Eigen::Infinity>();
      previous_f = fy;
      previous_x = xs;
      if (options.callback &&
          !options.callback(IterationState{summary.iterations, fy, pg, active, xs})) {
        return finish(true, "stopped by the callback");
      }
      if (df <= options.function_tolerance)
        return finish(true, "converged: objective change below tolerance");
      if (dx <= options.step_tolerance) return finish(true, "converged: step below tolerance");
      if (pg <= options.gradient_tolerance)
        return finish(true, "converged: projected gradient below tolerance");
      if (summary.iterations >= options.max_iterations)
        return finish(true, "reached the iteration limit");
      if (options.max_seconds > 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
              options.max_seconds) {
        return finish(true, "reached the time limit");
      }
      continue;
    }
    if (TaskIs(task, "CONV")) return finish(true, "converged: " + TaskText(task));
    std::ostringstream msg;
    msg << "L-BFGS-B stopped at iteration " << summary.iterations << ": " << TaskText(task)
        << " (the best point so far is kept)";
    // ABNORMAL_TERMINATION_IN_LNSRCH after progress is a stall, not a failure of the result.
    return finish(TaskIs(task, "ABNO") && summary.iterations > 0, msg.str());
  }
}

}  // namespace symmat
