// bm_iteration_ratio: what one optimizer iteration costs against the floor of METHOD.md section 10,
// measured side by side in one process on one mesh (issue 6, target 5: an L-BFGS-B iteration
// should cost at most 3 times one numeric factorization plus one 40-RHS block solve).
//
// Measured, each as the median of --repetitions, interleaved so that machine load hits all alike:
//   floor        Factorize(K(s)) + Solve() with 40 right-hand sides
//   evaluate     AsymmetryEnergy::Evaluate with gradient (assembly, factorization, N forward and
//                N adjoint solves as two block solves, S U, the gather), N = the real training set
//   value        the same without gradient
// and, once: MinimizeWithBounds (L-BFGS-B with the Gauss-Newton diagonal preconditioner, as
// OptimizeStiffness runs it) for --lbfgs_iterations iterations; iteration = its time / iterations.
//
// --solve_only skips training and the optimizer and reports the cost of one static solve:
// analysis, numeric factorization, one 1-RHS solve (used by the speed-error study).
//
// Prints key=value lines, the last ones being the ratios.
//
//   bm_iteration_ratio --scene=scenes/cuboid_12k.json
//   bm_iteration_ratio --scene=/tmp/cuboid_h0.0574.json --lbfgs_iterations=5 --repetitions=3
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <gflags/gflags.h>
#include <glog/logging.h>

#include "benchmarks/bench_scene.h"
#include "symmat/energy/asymmetry_energy.h"
#include "symmat/energy/regularizer.h"
#include "symmat/energy/static_objective.h"
#include "symmat/fem/blas_threads.h"
#include "symmat/fem/sparse_cholesky.h"
#include "symmat/solver/bounded_lbfgs.h"

DEFINE_string(scene, "", "Scene file (JSON) to measure.");
DEFINE_int32(repetitions, 5, "Repetitions of each kernel measurement (median reported).");
DEFINE_int32(lbfgs_iterations, 10, "L-BFGS-B iterations timed.");
DEFINE_bool(solve_only, false, "Only the static solve cost: analysis, factorization, 1-RHS solve.");

namespace {

using namespace symmat;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void Print(const char* key, double value) { std::printf("%s=%.6g\n", key, value); }

}  // namespace

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "Usage: bm_iteration_ratio --scene=FILE.json [--repetitions=5] [--lbfgs_iterations=10] "
      "[--solve_only]");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  google::InitGoogleLogging(argv[0]);
  SetBlasThreads(1);  // as the symmat binaries do (--blas_threads)
  if (FLAGS_scene.empty() || FLAGS_repetitions < 1 || FLAGS_lbfgs_iterations < 1) {
    std::fprintf(stderr, "%s\n", gflags::ProgramUsage());
    return 1;
  }
  auto start = Clock::now();
  std::unique_ptr<bench::BenchScene> scene = bench::LoadBenchScene(FLAGS_scene);
  const double setup_seconds = Seconds(start);
  const StaticSetup& setup = *scene->setup;
  const int num_tets = scene->mesh.num_tets();
  std::printf("scene=%s\n", scene->config.name.c_str());
  Print("nodes", scene->mesh.num_nodes());
  Print("tets", num_tets);
  Print("free_dofs", setup.dofs().num_free());
  Print("rows_S", static_cast<double>(scene->S_free.rows()));
  Print("setup_seconds", setup_seconds);

  std::string error;
  std::vector<double> factorization, floor, evaluate, value_only, solve1;
  if (FLAGS_solve_only) {
    Eigen::SparseMatrix<double> K;
    setup.assembler().Assemble(Eigen::VectorXd::Ones(num_tets), &K);
    SparseCholesky cholesky;
    start = Clock::now();
    CHECK(cholesky.Analyze(K, &error)) << error;
    Print("analyze_seconds", Seconds(start));
    const Eigen::MatrixXd b = Eigen::MatrixXd::Random(K.rows(), 1),
                          B40 = Eigen::MatrixXd::Random(K.rows(), 40);
    Eigen::MatrixXd x;
    std::vector<double> solve40;
    for (int r = 0; r < FLAGS_repetitions; ++r) {
      start = Clock::now();
      CHECK(cholesky.Factorize(K, &error)) << error;
      factorization.push_back(Seconds(start));
      start = Clock::now();
      CHECK(cholesky.Solve(b, &x, &error)) << error;
      solve1.push_back(Seconds(start));
      start = Clock::now();
      CHECK(cholesky.Solve(B40, &x, &error)) << error;
      solve40.push_back(Seconds(start));
    }
    Print("nnz_L", static_cast<double>(cholesky.factor_nnz()));
    Print("factorization_seconds", Median(factorization));
    Print("solve1_seconds", Median(solve1));
    Print("solve40_seconds", Median(solve40));
    Print("static_solve_seconds", Median(factorization) + Median(solve1));
    Print("peak_rss_mb", bench::PeakRssMb());
    return 0;
  }

  Eigen::MatrixXd F;
  Eigen::VectorXd weights;
  int kernel_dofs = 0;
  double training_seconds = 0;
  bench::ComputeTrainingSet(*scene, &F, &weights, &kernel_dofs, &training_seconds);
  Print("kernel_dofs", kernel_dofs);
  Print("forces", static_cast<double>(F.cols()));
  Print("training_seconds", training_seconds);

  AsymmetryEnergy energy(scene->mesh, &setup.assembler(), scene->S_free, scene->row_weights, F,
                         weights);
  CHECK(energy.Initialize(&error)) << error;
  Print("nnz_L", static_cast<double>(energy.factor_nnz()));

  // The floor: a separate factorization of the same K(s) and a 40-RHS solve.
  Eigen::VectorXd s = Eigen::VectorXd::Constant(num_tets, 0.9);
  Eigen::SparseMatrix<double> K;
  setup.assembler().Assemble(s, &K);
  SparseCholesky cholesky;
  CHECK(cholesky.Analyze(K, &error)) << error;
  const Eigen::MatrixXd B40 = Eigen::MatrixXd::Random(K.rows(), 40);
  Eigen::MatrixXd X;
  Eigen::VectorXd gradient;
  double value = 0;
  for (int r = 0; r < FLAGS_repetitions; ++r) {
    start = Clock::now();
    CHECK(cholesky.Factorize(K, &error)) << error;
    const double f = Seconds(start);
    CHECK(cholesky.Solve(B40, &X, &error)) << error;
    factorization.push_back(f);
    floor.push_back(Seconds(start));
    start = Clock::now();
    CHECK(energy.Evaluate(s, &value, &gradient, &error)) << error;
    evaluate.push_back(Seconds(start));
    start = Clock::now();
    CHECK(energy.Evaluate(s, &value, nullptr, &error)) << error;
    value_only.push_back(Seconds(start));
  }

  // L-BFGS-B as OptimizeStiffness runs it (default options), from s = 1.
  const StiffnessOptimizationOptions defaults;
  const Regularizer regularizer(setup.tet_volumes());
  BoundedLbfgsOptions lbfgs;
  lbfgs.max_iterations = FLAGS_lbfgs_iterations;
  lbfgs.function_tolerance = lbfgs.step_tolerance = lbfgs.gradient_tolerance = defaults.tolerance;
  Eigen::VectorXd x = Eigen::VectorXd::Ones(num_tets), diagonal;
  start = Clock::now();
  CHECK(energy.GaussNewtonDiagonal(x, defaults.preconditioner_probes, 1, &diagonal, &error))
      << error;
  const double preconditioner_seconds = Seconds(start);
  lbfgs.preconditioner = diagonal + defaults.weight_reg * regularizer.HessianDiagonal() +
                         Eigen::VectorXd::Constant(num_tets, 1e-3 * diagonal.mean());
  const StaticObjective objective(&energy, &regularizer, defaults.weight_reg);
  start = Clock::now();
  const SolverSummary summary =
      MinimizeWithBounds(objective, Eigen::VectorXd::Constant(num_tets, defaults.s_min),
                         Eigen::VectorXd::Constant(num_tets, defaults.s_max), lbfgs, &x);
  const double lbfgs_seconds = Seconds(start);
  const int iterations = std::max(summary.iterations, 1);

  Print("factorization_seconds", Median(factorization));
  Print("floor_seconds", Median(floor));
  Print("evaluate_gradient_seconds", Median(evaluate));
  Print("evaluate_value_seconds", Median(value_only));
  Print("preconditioner_seconds", preconditioner_seconds);
  Print("lbfgs_iterations", summary.iterations);
  Print("lbfgs_evaluations", summary.evaluations);
  Print("lbfgs_seconds", lbfgs_seconds);
  Print("iteration_seconds", lbfgs_seconds / iterations);
  Print("peak_rss_mb", bench::PeakRssMb());
  Print("ratio_evaluate_to_floor", Median(evaluate) / Median(floor));
  Print("ratio_iteration_to_floor", lbfgs_seconds / iterations / Median(floor));
  std::printf("target: iteration <= 3 x floor: %s\n",
              lbfgs_seconds / iterations <= 3 * Median(floor) ? "met" : "not met");
  return 0;
}
