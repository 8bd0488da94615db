#include "symmat/solver/bounded_lbfgs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace symmat {
namespace {

// sum_i a_i (x_i - c_i)^2.
class SeparableQuadratic : public ceres::FirstOrderFunction {
 public:
  SeparableQuadratic(Eigen::VectorXd a, Eigen::VectorXd c) : a_(std::move(a)), c_(std::move(c)) {}
  bool Evaluate(const double* x, double* cost, double* gradient) const override {
    const Eigen::Map<const Eigen::VectorXd> v(x, c_.size());
    *cost = a_.dot((v - c_).cwiseAbs2());
    if (gradient) Eigen::Map<Eigen::VectorXd>(gradient, c_.size()) = 2 * a_.cwiseProduct(v - c_);
    return true;
  }
  int NumParameters() const override { return static_cast<int>(c_.size()); }

 private:
  Eigen::VectorXd a_, c_;
};

class Rosenbrock : public ceres::FirstOrderFunction {
 public:
  bool Evaluate(const double* x, double* cost, double* gradient) const override {
    const double a = 1 - x[0], b = x[1] - x[0] * x[0];
    *cost = a * a + 100 * b * b;
    if (gradient) {
      gradient[0] = -2 * a - 400 * x[0] * b;
      gradient[1] = 200 * b;
    }
    return true;
  }
  int NumParameters() const override { return 2; }
};

// Fails (returns false) from evaluation number `fail_at` on and records every point it saw.
class FailsAfter : public ceres::FirstOrderFunction {
 public:
  explicit FailsAfter(int fail_at) : fail_at_(fail_at) {}
  bool Evaluate(const double* x, double* cost, double* gradient) const override {
    if (++count_ >= fail_at_) return false;
    const bool ok = inner_.Evaluate(x, cost, gradient);
    seen_.push_back({Eigen::Vector2d(x[0], x[1]), *cost});
    return ok;
  }
  int NumParameters() const override { return 2; }
  struct Point {
    Eigen::Vector2d x;
    double cost;
  };
  mutable std::vector<Point> seen_;

 private:
  Rosenbrock inner_;
  int fail_at_;
  mutable int count_ = 0;
};

// Rosenbrock that misbehaves from evaluation number `fail_at` on, in one of three ways: the
// cost is NaN, one gradient entry is NaN (both returned as a "successful" evaluation), or the
// cost is +infinity. Records every point it evaluated with a finite cost.
class TurnsNonFiniteAfter : public ceres::FirstOrderFunction {
 public:
  enum class Mode { kNanCost, kNanGradient, kInfiniteCost };
  TurnsNonFiniteAfter(int fail_at, Mode mode) : fail_at_(fail_at), mode_(mode) {}
  bool Evaluate(const double* x, double* cost, double* gradient) const override {
    inner_.Evaluate(x, cost, gradient);
    if (++count_ >= fail_at_) {
      if (mode_ == Mode::kNanCost) *cost = std::numeric_limits<double>::quiet_NaN();
      if (mode_ == Mode::kInfiniteCost) *cost = std::numeric_limits<double>::infinity();
      if (mode_ == Mode::kNanGradient && gradient)
        gradient[1] = std::numeric_limits<double>::quiet_NaN();
      return true;
    }
    seen_.push_back({Eigen::Vector2d(x[0], x[1]), *cost});
    return true;
  }
  int NumParameters() const override { return 2; }
  mutable std::vector<FailsAfter::Point> seen_;

 private:
  Rosenbrock inner_;
  int fail_at_;
  Mode mode_;
  mutable int count_ = 0;
};

BoundedLbfgsOptions Tight() {
  BoundedLbfgsOptions options;
  options.function_tolerance = 1e-15;
  options.step_tolerance = 1e-12;
  options.gradient_tolerance = 1e-10;
  options.max_iterations = 500;
  return options;
}

TEST(MinimizeWithBounds, SolvesASeparableQuadraticByClampingItsMinimizer) {
  Eigen::VectorXd c(6), a(6);
  c << 0.5, -2, 3, 0.1, 1.5, -0.5;
  a << 1, 2, 0.5, 3, 1, 10;
  const SeparableQuadratic f(a, c);
  const Eigen::VectorXd lower = Eigen::VectorXd::Zero(6), upper = Eigen::VectorXd::Ones(6);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(6, 0.5);
  const SolverSummary summary = MinimizeWithBounds(f, lower, upper, Tight(), &x);
  EXPECT_TRUE(summary.success) << summary.message;
  const Eigen::VectorXd expected = c.cwiseMax(lower).cwiseMin(upper);
  EXPECT_LT((x - expected).lpNorm<Eigen::Infinity>(), 1e-7) << x.transpose();
  EXPECT_LE(summary.final_objective, summary.initial_objective);
  EXPECT_EQ(summary.objective_history.front(), summary.initial_objective);
  EXPECT_EQ(static_cast<int>(summary.objective_history.size()), summary.iterations + 1);
  int active = 0;
  Eigen::VectorXd g(6);
  double cost;
  f.Evaluate(x.data(), &cost, g.data());
  EXPECT_LT(ProjectedGradientNorm(x, g, lower, upper, &active), 1e-6);
  EXPECT_EQ(active, 4);
}

TEST(MinimizeWithBounds, FindsTheRosenbrockMinimumInsideTheBox) {
  const Rosenbrock f;
  Eigen::VectorXd x(2);
  x << -1.2, 1;
  const SolverSummary summary =
      MinimizeWithBounds(f, Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2), Tight(), &x);
  EXPECT_TRUE(summary.success) << summary.message;
  EXPECT_LT((x - Eigen::Vector2d(1, 1)).norm(), 1e-4) << x.transpose();
  EXPECT_LT(summary.final_objective, 1e-8);
  EXPECT_GT(summary.iterations, 5);
}

TEST(MinimizeWithBounds, FindsTheRosenbrockMinimumOnAnActiveBound) {
  // With x <= 0.5 the minimum is at x = 0.5, y = x^2 = 0.25 (df/dx = -1 there).
  const Rosenbrock f;
  Eigen::VectorXd x(2);
  x << -1.2, 1;
  const SolverSummary summary =
      MinimizeWithBounds(f, Eigen::Vector2d(-2, -2), Eigen::Vector2d(0.5, 2), Tight(), &x);
  EXPECT_TRUE(summary.success) << summary.message;
  EXPECT_LT((x - Eigen::Vector2d(0.5, 0.25)).norm(), 1e-5) << x.transpose();
  EXPECT_EQ(x[0], 0.5);
  EXPECT_NEAR(summary.final_objective, 0.25, 1e-9);
}

TEST(MinimizeWithBounds, GivesTheSameAnswerWithADiagonalPreconditioner) {
  Eigen::VectorXd c(5), a(5);
  c << 0.3, 2, -1, 0.7, 0.9;
  a << 1e-2, 1, 1e2, 1e3, 5;
  const SeparableQuadratic f(a, c);
  const Eigen::VectorXd lower = Eigen::VectorXd::Zero(5), upper = Eigen::VectorXd::Ones(5);
  Eigen::VectorXd plain = Eigen::VectorXd::Ones(5), preconditioned = Eigen::VectorXd::Ones(5);
  const SolverSummary s1 = MinimizeWithBounds(f, lower, upper, Tight(), &plain);
  BoundedLbfgsOptions options = Tight();
  options.preconditioner = 2 * a;
  const SolverSummary s2 = MinimizeWithBounds(f, lower, upper, options, &preconditioned);
  EXPECT_TRUE(s1.success) << s1.message;
  EXPECT_TRUE(s2.success) << s2.message;
  const Eigen::VectorXd expected = c.cwiseMax(lower).cwiseMin(upper);
  EXPECT_LT((plain - expected).lpNorm<Eigen::Infinity>(), 1e-6) << plain.transpose();
  EXPECT_LT((preconditioned - expected).lpNorm<Eigen::Infinity>(), 1e-6)
      << preconditioned.transpose();
  // The exact Hessian diagonal makes the scaled problem trivial.
  EXPECT_LE(s2.iterations, s1.iterations);
}

TEST(MinimizeWithBounds, StopsOnAFailedEvaluationAndKeepsTheBestPoint) {
  const FailsAfter f(12);
  Eigen::VectorXd x(2);
  x << -1.2, 1;
  const SolverSummary summary =
      MinimizeWithBounds(f, Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2), Tight(), &x);
  EXPECT_FALSE(summary.success);
  EXPECT_NE(summary.message.find("evaluation failed"), std::string::npos) << summary.message;
  EXPECT_EQ(summary.evaluations, 12);
  ASSERT_FALSE(f.seen_.empty());
  // x is one of the points evaluated, its value is the reported final objective, the lowest of
  // the iterates, and no worse than the start.
  bool found = false;
  for (const auto& p : f.seen_)
    found |= p.x == Eigen::Vector2d(x) && p.cost == summary.final_objective;
  EXPECT_TRUE(found) << x.transpose();
  double lowest = summary.objective_history.front();
  for (double v : summary.objective_history) lowest = std::min(lowest, v);
  EXPECT_EQ(summary.final_objective, lowest);
  EXPECT_LT(summary.final_objective, summary.initial_objective);
}

TEST(MinimizeWithBounds, StopsOnTheFirstEvaluationFailingAndLeavesTheStart) {
  const FailsAfter f(1);
  Eigen::VectorXd x(2);
  x << 0.3, 0.4;
  const SolverSummary summary =
      MinimizeWithBounds(f, Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2), Tight(), &x);
  EXPECT_FALSE(summary.success);
  EXPECT_EQ(x, Eigen::Vector2d(0.3, 0.4));
}

TEST(MinimizeWithBounds, StopsWhenTheCallbackSaysSo) {
  const Rosenbrock f;
  Eigen::VectorXd x(2);
  x << -1.2, 1;
  BoundedLbfgsOptions options = Tight();
  int calls = 0;
  options.callback = [&](const IterationState& it) {
    ++calls;
    // The state names the iterate the objective was evaluated at.
    double value = 0;
    EXPECT_TRUE(f.Evaluate(it.x.data(), &value, nullptr));
    EXPECT_EQ(value, it.objective);
    return it.iteration < 3;
  };
  const SolverSummary summary =
      MinimizeWithBounds(f, Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2), options, &x);
  EXPECT_EQ(summary.iterations, 3);
  EXPECT_EQ(calls, 3);
  EXPECT_NE(summary.message.find("callback"), std::string::npos);
}

TEST(MinimizeWithBounds, RespectsTheIterationLimit) {
  const Rosenbrock f;
  Eigen::VectorXd x(2);
  x << -1.2, 1;
  BoundedLbfgsOptions options = Tight();
  options.max_iterations = 4;
  const SolverSummary summary =
      MinimizeWithBounds(f, Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2), options, &x);
  EXPECT_TRUE(summary.success);
  EXPECT_EQ(summary.iterations, 4);
  EXPECT_NE(summary.message.find("iteration limit"), std::string::npos) << summary.message;
}

// A function that takes 20 ms per evaluation, so a 50 ms budget ends the run after a few
// iterations, long before Rosenbrock converges.
class SlowRosenbrock : public Rosenbrock {
 public:
  bool Evaluate(const double* x, double* cost, double* gradient) const override {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return Rosenbrock::Evaluate(x, cost, gradient);
  }
};

TEST(MinimizeWithBounds, RespectsTheTimeLimitAndKeepsTheBestPoint) {
  const SlowRosenbrock f;
  Eigen::VectorXd x(2);
  x << -1.2, 1;
  BoundedLbfgsOptions options = Tight();
  options.max_seconds = 0.05;
  const SolverSummary summary =
      MinimizeWithBounds(f, Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2), options, &x);
  EXPECT_TRUE(summary.success);
  EXPECT_NE(summary.message.find("time limit"), std::string::npos) << summary.message;
  EXPECT_GE(summary.iterations, 1);
  EXPECT_LT(summary.iterations, 10);
  double value = 0;
  ASSERT_TRUE(f.Rosenbrock::Evaluate(x.data(), &value, nullptr));
  EXPECT_DOUBLE_EQ(value, summary.final_objective);
  EXPECT_LT(value, summary.initial_objective);
}

TEST(MinimizeWithBounds, StopsOnANonFiniteValueOrGradientNamingTheIterationAndKeepsTheBestPoint) {
  using Mode = TurnsNonFiniteAfter::Mode;
  for (const Mode mode : {Mode::kNanCost, Mode::kNanGradient, Mode::kInfiniteCost}) {
    const TurnsNonFiniteAfter f(15, mode);
    Eigen::VectorXd x(2);
    x << -1.2, 1;
    const SolverSummary summary =
        MinimizeWithBounds(f, Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2), Tight(), &x);
    SCOPED_TRACE(static_cast<int>(mode));
    EXPECT_FALSE(summary.success);
    EXPECT_EQ(summary.evaluations, 15);
    EXPECT_GT(summary.iterations, 0);
    // The message names the iteration reached (the number of completed iterations).
    EXPECT_NE(summary.message.find("iteration " + std::to_string(summary.iterations)),
              std::string::npos)
        << summary.message;
    // The returned point is finite, was evaluated with a finite cost equal to the reported final
    // objective, and that objective is the lowest of the history and below the start.
    ASSERT_TRUE(x.allFinite());
    EXPECT_TRUE(std::isfinite(summary.final_objective));
    bool found = false;
    for (const auto& p : f.seen_)
      found |= p.x == Eigen::Vector2d(x) && p.cost == summary.final_objective;
    EXPECT_TRUE(found) << x.transpose();
    for (double v : summary.objective_history) EXPECT_TRUE(std::isfinite(v));
    EXPECT_EQ(summary.final_objective, *std::min_element(summary.objective_history.begin(),
                                                         summary.objective_history.end()));
    EXPECT_LT(summary.final_objective, summary.initial_objective);
  }
}

TEST(MinimizeWithBounds, AFailureDuringIterationKIsReportedAfterKMinusOneCompletedIterations) {
  // The function starts failing at the first evaluation after the callback has seen iteration
  // k - 1, i.e. inside iteration k.
  for (const int k : {1, 2, 5}) {
    struct FailsInIteration : public ceres::FirstOrderFunction {
      bool Evaluate(const double* x, double* cost, double* gradient) const override {
        if (*completed >= k - 1 && seen_start) return false;
        seen_start = true;
        return inner.Evaluate(x, cost, gradient);
      }
      int NumParameters() const override { return 2; }
      Rosenbrock inner;
      int k = 0;
      int* completed = nullptr;
      mutable bool seen_start = false;
    } f;
    int completed = 0;
    f.k = k;
    f.completed = &completed;
    BoundedLbfgsOptions options = Tight();
    options.callback = [&](const IterationState& it) {
      completed = it.iteration;
      return true;
    };
    Eigen::VectorXd x(2);
    x << -1.2, 1;
    const SolverSummary summary =
        MinimizeWithBounds(f, Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2), options, &x);
    EXPECT_FALSE(summary.success) << k;
    EXPECT_EQ(summary.iterations, k - 1);
    EXPECT_NE(summary.message.find("at iteration " + std::to_string(k - 1)), std::string::npos)
        << k << ": " << summary.message;
    EXPECT_NE(summary.message.find("best point"), std::string::npos) << summary.message;
    EXPECT_EQ(static_cast<int>(summary.objective_history.size()), k);
    EXPECT_TRUE(x.allFinite());
    EXPECT_EQ(summary.final_objective, *std::min_element(summary.objective_history.begin(),
                                                         summary.objective_history.end()));
  }
}

TEST(MinimizeWithBounds, AStartOutsideTheBoxIsProjectedOntoIt) {
  const Rosenbrock f;
  Eigen::VectorXd x(2);
  x << 5, -7;
  const SolverSummary summary =
      MinimizeWithBounds(f, Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2), Tight(), &x);
  EXPECT_TRUE(summary.success) << summary.message;
  EXPECT_LE(x.lpNorm<Eigen::Infinity>(), 2.0);
  EXPECT_LT((x - Eigen::Vector2d(1, 1)).norm(), 1e-4) << x.transpose();
}

TEST(MinimizeWithBounds, AZeroIterationLimitEvaluatesTheStartAndReturnsIt) {
  const Rosenbrock f;
  Eigen::VectorXd x(2);
  x << -1.2, 1;
  BoundedLbfgsOptions options = Tight();
  options.max_iterations = 0;
  const SolverSummary summary =
      MinimizeWithBounds(f, Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2), options, &x);
  EXPECT_TRUE(summary.success) << summary.message;
  EXPECT_EQ(summary.iterations, 0);
  EXPECT_EQ(summary.evaluations, 1);
  EXPECT_EQ(x, Eigen::Vector2d(-1.2, 1));
  EXPECT_EQ(summary.final_objective, summary.initial_objective);
}

TEST(ProjectedGradientNorm, ClipsTheStepToTheBoxAndCountsActiveBounds) {
  const Eigen::Vector3d x(0, 0.5, 1), lower(0, 0, 0), upper(1, 1, 1);
  int active = 0;
  // Pushing out of the box on both bounds gives nothing; inside, the full step (clipped).
  EXPECT_DOUBLE_EQ(ProjectedGradientNorm(x, Eigen::Vector3d(1, 0.2, -1), lower, upper, &active),
                   0.2);
  EXPECT_EQ(active, 2);
  EXPECT_DOUBLE_EQ(ProjectedGradientNorm(x, Eigen::Vector3d(-3, 0, 0), lower, upper), 1.0);
}

}  // namespace
}  // namespace symmat
