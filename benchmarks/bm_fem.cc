// Micro-benchmarks of the per-iteration FEM cost floor (METHOD.md section 10): re-assembly of
// K(s), its numeric factorization with the symbolic analysis done once, and one block solve with
// 40 right-hand sides, on structured 2:1:1 boxes of about 1k, 5k and 20k tets clamped at x = 0.
//
// Run: bm_fem --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include <map>
#include <memory>
#include <string>

#include "symmat/fem/dof_map.h"
#include "symmat/fem/sparse_cholesky.h"
#include "symmat/fem/stiffness_assembler.h"
#include "symmat/fem/tet_geometry.h"
#include "symmat/mesh/tet_mesh.h"

namespace symmat {
namespace {

// The box [0, 2] x [0, 1] x [0, 1] in nx x ny x nz cells of 6 tets around each cell's main
// diagonal, positively oriented.
TetMesh StructuredBox(int nx, int ny, int nz) {
  TetMesh mesh;
  auto node = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  mesh.V.resize((nx + 1) * (ny + 1) * (nz + 1), 3);
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        mesh.V.row(node(i, j, k)) << 2.0 * i / nx, 1.0 * j / ny, 1.0 * k / nz;
  // Paths from corner (0,0,0) to (1,1,1) along the axes in every order.
  const int kOrders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  mesh.T.resize(6 * nx * ny * nz, 4);
  int t = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& order : kOrders) {
          int corner[3] = {i, j, k};
          mesh.T(t, 0) = node(i, j, k);
          for (int step = 0; step < 3; ++step) {
            ++corner[order[step]];
            mesh.T(t, step + 1) = node(corner[0], corner[1], corner[2]);
          }
          if (TetVolume(TetCorners(mesh, t)) < 0) std::swap(mesh.T(t, 2), mesh.T(t, 3));
          ++t;
        }
  return mesh;
}

// Everything one size needs, built once per process.
struct Problem {
  TetMesh mesh;
  std::unique_ptr<StiffnessAssembler> assembler;
  Eigen::VectorXd s;
  Eigen::SparseMatrix<double> K;
  SparseCholesky cholesky;
  Eigen::MatrixXd B;
};

const int kCells[3][3] = {{8, 5, 4}, {14, 8, 8}, {22, 13, 12}};  // 960, 5376, 20592 tets

Problem& GetProblem(int size_index) {
  static std::map<int, std::unique_ptr<Problem>> problems;
  std::unique_ptr<Problem>& problem = problems[size_index];
  if (problem) return *problem;
  problem.reset(new Problem);
  const int* cells = kCells[size_index];
  problem->mesh = StructuredBox(cells[0], cells[1], cells[2]);
  std::vector<bool> fixed(problem->mesh.num_nodes());
  for (int n = 0; n < problem->mesh.num_nodes(); ++n) fixed[n] = problem->mesh.V(n, 0) == 0.0;
  problem->assembler.reset(new StiffnessAssembler(
      problem->mesh, MakeDofMap(problem->mesh.num_nodes(), fixed), 1e4, 0.3));
  std::srand(1);
  problem->s = (Eigen::VectorXd::Random(problem->mesh.num_tets()).array() * 0.495 + 0.505).matrix();
  problem->assembler->Assemble(problem->s, &problem->K);
  std::string error;
  CHECK(problem->cholesky.Analyze(problem->K, &error)) << error;
  CHECK(problem->cholesky.Factorize(problem->K, &error)) << error;
  problem->B = Eigen::MatrixXd::Random(problem->K.rows(), 40);
  return *problem;
}

void SetCounters(benchmark::State& state, const Problem& problem) {
  state.counters["tets"] = problem.mesh.num_tets();
  state.counters["free_dofs"] = problem.K.rows();
  state.counters["nnz_L"] = static_cast<double>(problem.cholesky.factor_nnz());
}

void BM_Assemble(benchmark::State& state) {
  Problem& problem = GetProblem(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    problem.assembler->Assemble(problem.s, &problem.K);
    benchmark::DoNotOptimize(problem.K.valuePtr());
  }
  SetCounters(state, problem);
}

void BM_NumericFactorization(benchmark::State& state) {
  Problem& problem = GetProblem(static_cast<int>(state.range(0)));
  std::string error;
  for (auto _ : state) {
    CHECK(problem.cholesky.Factorize(problem.K, &error)) << error;
  }
  SetCounters(state, problem);
}

void BM_BlockSolve40(benchmark::State& state) {
  Problem& problem = GetProblem(static_cast<int>(state.range(0)));
  std::string error;
  Eigen::MatrixXd X;
  for (auto _ : state) {
    CHECK(problem.cholesky.Solve(problem.B, &X, &error)) << error;
    benchmark::DoNotOptimize(X.data());
  }
  SetCounters(state, problem);
}

BENCHMARK(BM_Assemble)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NumericFactorization)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BlockSolve40)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace symmat

BENCHMARK_MAIN();
