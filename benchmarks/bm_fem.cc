// Micro-benchmarks of the per-iteration FEM cost floor (METHOD.md section 10) on gmsh meshes:
// re-assembly of K(s) at a random s, its numeric factorization (symbolic analysis done once),
// and block solves with 1, 40 and N right-hand sides (N: the real training set, 40 modes + 30
// probe loads), on the free dofs of a scene (its fixed regions clamped). The factorization and
// the 40-column solve run twice: as SparseCholesky chooses (in two parts on two threads where the
// elimination tree splits) and forced into one part, side by side.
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
  SparseCholesky one_part{OnePart()};
  Eigen::MatrixXd B1, B40, BN;

  static SparseCholesky::Options OnePart() {
    SparseCholesky::Options options;
    options.two_parts = false;
    return options;
  }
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
  CHECK(problem->one_part.Analyze(problem->K, &error)) << error;
  CHECK(problem->one_part.Factorize(problem->K, &error)) << error;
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
  state.counters["parts"] = problem.cholesky.factors_in_two_parts() ? 2 : 1;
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

void Factorization(benchmark::State& state, const std::string& path, bool one_part) {
  Problem& problem = GetProblem(path);
  SparseCholesky& cholesky = one_part ? problem.one_part : problem.cholesky;
  std::string error;
  for (auto _ : state) {
    CHECK(cholesky.Factorize(problem.K, &error)) << error;
  }
  SetCounters(state, problem);
  if (one_part) state.counters["parts"] = 1;
}

void BM_NumericFactorization(benchmark::State& state, const std::string& path) {
  Factorization(state, path, false);
}
void BM_NumericFactorizationOnePart(benchmark::State& state, const std::string& path) {
  Factorization(state, path, true);
}

void BlockSolve(benchmark::State& state, const std::string& path, int columns, bool one_part) {
  Problem& problem = GetProblem(path);
  const SparseCholesky& cholesky = one_part ? problem.one_part : problem.cholesky;
  const Eigen::MatrixXd& B = columns == 1 ? problem.B1 : columns == 40 ? problem.B40 : problem.BN;
  std::string error;
  Eigen::MatrixXd X;
  for (auto _ : state) {
    CHECK(cholesky.Solve(B, &X, &error)) << error;
    benchmark::DoNotOptimize(X.data());
  }
  SetCounters(state, problem);
  state.counters["rhs"] = static_cast<double>(B.cols());
  if (one_part) state.counters["parts"] = 1;
}

void BM_Solve1(benchmark::State& state, const std::string& path) {
  BlockSolve(state, path, 1, false);
}
void BM_BlockSolve40(benchmark::State& state, const std::string& path) {
  BlockSolve(state, path, 40, false);
}
void BM_BlockSolve40OnePart(benchmark::State& state, const std::string& path) {
  BlockSolve(state, path, 40, true);
}
void BM_BlockSolve70(benchmark::State& state, const std::string& path) {
  BlockSolve(state, path, 70, false);
}

}  // namespace
}  // namespace symmat

int main(int argc, char** argv) {
  google::InitGoogleLogging(argv[0]);
  using namespace symmat;
  return bench::RunSceneBenchmarks(
      argc, argv,
      {{"BM_Assemble", BM_Assemble},
       {"BM_NumericFactorization", BM_NumericFactorization},
       {"BM_NumericFactorizationOnePart", BM_NumericFactorizationOnePart},
       {"BM_Solve1", BM_Solve1},
       {"BM_BlockSolve40", BM_BlockSolve40},
       {"BM_BlockSolve40OnePart", BM_BlockSolve40OnePart},
       {"BM_BlockSolve70", BM_BlockSolve70}});
}
