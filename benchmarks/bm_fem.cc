// Micro-benchmarks of the per-iteration FEM cost floor (METHOD.md section 10) on gmsh meshes:
// re-assembly of K(s) at a random s, its numeric factorization (symbolic analysis done once),
// and block solves with 1, 40 and N right-hand sides (N: the real training set, 40 modes + 30
// probe loads), on the free dofs of a scene (its fixed regions clamped).
//
// Scenes: the committed cuboid_1k, cuboid_5k and cuboid_12k, or the comma-separated scene files
// in SYMMAT_BENCH_SCENES (scripts/run_benchmarks.sh passes a generated series).
//
// Run: bm_fem --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include <map>
#include <memory>
#include <string>

#include "benchmarks/bench_scene.h"
#include "benchmarks/run_scene_benchmarks.h"
#include "symmat/fem/sparse_cholesky.h"

namespace symmat {
namespace {

// Everything one scene needs, built once per process.
struct Problem {
  std::unique_ptr<bench::BenchScene> scene;
  Eigen::VectorXd s;
  Eigen::SparseMatrix<double> K;
  SparseCholesky cholesky;
  Eigen::MatrixXd B1, B40, BN;
};

Problem& GetProblem(const std::string& path) {
  static std::map<std::string, std::unique_ptr<Problem>> problems;
  std::unique_ptr<Problem>& problem = problems[path];
  if (problem) return *problem;
  problem.reset(new Problem);
  problem->scene = bench::LoadBenchScene(path);
  const StiffnessAssembler& assembler = problem->scene->setup->assembler();
  std::srand(1);
  problem->s = (Eigen::VectorXd::Random(assembler.num_tets()).array() * 0.495 + 0.505).matrix();
  assembler.Assemble(problem->s, &problem->K);
  std::string error;
  CHECK(problem->cholesky.Analyze(problem->K, &error)) << error;
  CHECK(problem->cholesky.Factorize(problem->K, &error)) << error;
  problem->B1 = Eigen::MatrixXd::Random(problem->K.rows(), 1);
  problem->B40 = Eigen::MatrixXd::Random(problem->K.rows(), 40);
  problem->BN = Eigen::MatrixXd::Random(problem->K.rows(), 70);
  return *problem;
}

void SetCounters(benchmark::State& state, const Problem& problem) {
  state.counters["tets"] = problem.scene->mesh.num_tets();
  state.counters["free_dofs"] = static_cast<double>(problem.K.rows());
  state.counters["nnz_L"] = static_cast<double>(problem.cholesky.factor_nnz());
  state.counters["rhs"] = 0;  // every run has every counter (the CSV reporter needs it)
}

void BM_Assemble(benchmark::State& state, const std::string& path) {
  Problem& problem = GetProblem(path);
  const StiffnessAssembler& assembler = problem.scene->setup->assembler();
  for (auto _ : state) {
    assembler.Assemble(problem.s, &problem.K);
    benchmark::DoNotOptimize(problem.K.valuePtr());
  }
  SetCounters(state, problem);
}

void BM_NumericFactorization(benchmark::State& state, const std::string& path) {
  Problem& problem = GetProblem(path);
  std::string error;
  for (auto _ : state) {
    CHECK(problem.cholesky.Factorize(problem.K, &error)) << error;
  }
  SetCounters(state, problem);
}

void BlockSolve(benchmark::State& state, const std::string& path, int columns) {
  Problem& problem = GetProblem(path);
  const Eigen::MatrixXd& B = columns == 1 ? problem.B1 : columns == 40 ? problem.B40 : problem.BN;
  std::string error;
  Eigen::MatrixXd X;
  for (auto _ : state) {
    CHECK(problem.cholesky.Solve(B, &X, &error)) << error;
    benchmark::DoNotOptimize(X.data());
  }
  SetCounters(state, problem);
  state.counters["rhs"] = static_cast<double>(B.cols());
}

void BM_Solve1(benchmark::State& state, const std::string& path) { BlockSolve(state, path, 1); }
void BM_BlockSolve40(benchmark::State& state, const std::string& path) {
  BlockSolve(state, path, 40);
}
void BM_BlockSolve70(benchmark::State& state, const std::string& path) {
  BlockSolve(state, path, 70);
}

}  // namespace
}  // namespace symmat

int main(int argc, char** argv) {
  google::InitGoogleLogging(argv[0]);
  using namespace symmat;
  return bench::RunSceneBenchmarks(argc, argv,
                                   {{"BM_Assemble", BM_Assemble},
                                    {"BM_NumericFactorization", BM_NumericFactorization},
                                    {"BM_Solve1", BM_Solve1},
                                    {"BM_BlockSolve40", BM_BlockSolve40},
                                    {"BM_BlockSolve70", BM_BlockSolve70}});
}
