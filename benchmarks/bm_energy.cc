// Micro-benchmarks of the optimizer's other hot kernels on gmsh scenes:
//
//   BM_EnergyValue             AsymmetryEnergy::Evaluate without gradient: assembly, numeric
//                              factorization, one block solve with the N training forces, S U.
//   BM_EnergyValueAndGradient  the same plus the adjoint block solve and the gather;
//                              gather + adjoint = the difference of the two.
//   BM_Gather                  the gradient gather alone (AdjointGather, node-pair form) on
//                              inputs already transposed.
//   BM_GatherMatrixForm        the same sums through the 12x12 element matrices, for the ratio.
//   BM_Locate                  PointLocator::Locate on 10,000 random points of the bounding box
//                              enlarged by 10% (inside and outside points), time per batch.
//   BM_TrainingForces          ComputeTrainingForces (40 modes, shift-invert Lanczos).
//
// The training set is the real one (OptimizeStiffness' defaults: 40 modes, 30 bumps and 20 smooth
// probe loads, compressed). Scenes: the committed cuboid_1k, cuboid_5k and cuboid_12k, or
// SYMMAT_BENCH_SCENES (comma-separated).
//
// Run: bm_energy --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include <array>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "benchmarks/bench_scene.h"
#include "benchmarks/run_scene_benchmarks.h"
#include "symmat/energy/adjoint_gather.h"
#include "symmat/energy/asymmetry_energy.h"
#include "symmat/energy/training_forces.h"

namespace symmat {
namespace {

struct Problem {
  std::unique_ptr<bench::BenchScene> scene;
  Eigen::MatrixXd F;
  Eigen::VectorXd weights;
  int kernel_dofs = 0;
  std::unique_ptr<AsymmetryEnergy> energy;
  Eigen::VectorXd s;
};

Problem& GetProblem(const std::string& path, bool with_energy) {
  static std::map<std::string, std::unique_ptr<Problem>> problems;
  std::unique_ptr<Problem>& problem = problems[path];
  if (!problem) {
    problem.reset(new Problem);
    problem->scene = bench::LoadBenchScene(path);
  }
  if (with_energy && !problem->energy) {
    bench::ComputeTrainingSet(*problem->scene, &problem->F, &problem->weights,
                              &problem->kernel_dofs, nullptr);
    problem->energy = std::make_unique<AsymmetryEnergy>(
        problem->scene->mesh, &problem->scene->setup->assembler(), problem->scene->S_free,
        problem->scene->row_weights, problem->F, problem->weights);
    std::string error;
    CHECK(problem->energy->Initialize(&error)) << error;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> uniform(0.5, 1.0);
    problem->s.resize(problem->scene->mesh.num_tets());
    for (int e = 0; e < problem->s.size(); ++e) problem->s[e] = uniform(rng);
  }
  return *problem;
}

void SetCounters(benchmark::State& state, const Problem& problem) {
  state.counters["tets"] = problem.scene->mesh.num_tets();
  state.counters["free_dofs"] = problem.scene->setup->dofs().num_free();
  // Every run has every counter (the CSV reporter needs it); the kernels overwrite theirs.
  state.counters["forces"] = problem.energy ? static_cast<double>(problem.F.cols()) : 0.0;
  state.counters["points"] = 0;
  state.counters["inside_fraction"] = 0;
  state.counters["kernel_dofs"] = 0;
}

void BM_EnergyValue(benchmark::State& state, const std::string& path) {
  Problem& problem = GetProblem(path, true);
  std::string error;
  double value = 0;
  for (auto _ : state) {
    CHECK(problem.energy->Evaluate(problem.s, &value, nullptr, &error)) << error;
    benchmark::DoNotOptimize(value);
  }
  SetCounters(state, problem);
}

void BM_EnergyValueAndGradient(benchmark::State& state, const std::string& path) {
  Problem& problem = GetProblem(path, true);
  std::string error;
  double value = 0;
  Eigen::VectorXd gradient;
  for (auto _ : state) {
    CHECK(problem.energy->Evaluate(problem.s, &value, &gradient, &error)) << error;
    benchmark::DoNotOptimize(gradient.data());
  }
  SetCounters(state, problem);
}

// The gradient gather alone, AdjointGather::Gather as AsymmetryEnergy::Evaluate runs it, on random
// U^T and Lambda^T of the training set's shape (N by num_free).
void BM_Gather(benchmark::State& state, const std::string& path) {
  Problem& problem = GetProblem(path, true);
  const StiffnessAssembler& assembler = problem.scene->setup->assembler();
  AdjointGather gather(problem.scene->mesh, assembler);
  const Eigen::MatrixXd Ut = Eigen::MatrixXd::Random(problem.F.cols(), assembler.num_free());
  const Eigen::MatrixXd Lt = Eigen::MatrixXd::Random(problem.F.cols(), assembler.num_free());
  Eigen::VectorXd gradient;
  for (auto _ : state) {
    gather.Gather(Ut, Lt, &gradient);
    benchmark::DoNotOptimize(gradient.data());
  }
  SetCounters(state, problem);
}

// The same sums through the 12 x 12 element matrices, sum(K_e .* (Lambda_e^T U_e)): the form the
// node-pair gather replaced, kept to measure the ratio side by side.
void BM_GatherMatrixForm(benchmark::State& state, const std::string& path) {
  Problem& problem = GetProblem(path, true);
  const StiffnessAssembler& assembler = problem.scene->setup->assembler();
  const TetMesh& mesh = problem.scene->mesh;
  const DofMap& dofs = assembler.dofs();
  std::vector<std::array<int, 12>> element_dofs(mesh.num_tets());
  for (int e = 0; e < mesh.num_tets(); ++e)
    for (int a = 0; a < 4; ++a)
      for (int c = 0; c < 3; ++c)
        element_dofs[e][3 * a + c] = dofs.full_to_free[3 * mesh.T(e, a) + c];
  const Eigen::MatrixXd Ut = Eigen::MatrixXd::Random(problem.F.cols(), dofs.num_free());
  const Eigen::MatrixXd Lt = Eigen::MatrixXd::Random(problem.F.cols(), dofs.num_free());
  Eigen::VectorXd gradient(mesh.num_tets());
  for (auto _ : state) {
#pragma omp parallel
    {
      Eigen::MatrixXd Ue(Ut.rows(), 12), Le(Lt.rows(), 12);
      Eigen::Matrix<double, 12, 12> LU;
#pragma omp for schedule(static)
      for (int e = 0; e < mesh.num_tets(); ++e) {
        for (int a = 0; a < 12; ++a) {
          const int d = element_dofs[e][a];
          if (d >= 0) {
            Ue.col(a) = Ut.col(d);
            Le.col(a) = Lt.col(d);
          } else {
            Ue.col(a).setZero();
            Le.col(a).setZero();
          }
        }
        LU.noalias() = Le.transpose().lazyProduct(Ue);
        gradient[e] = assembler.element_stiffness(e).cwiseProduct(LU).sum();
      }
    }
    benchmark::DoNotOptimize(gradient.data());
  }
  SetCounters(state, problem);
}

void BM_Locate(benchmark::State& state, const std::string& path) {
  Problem& problem = GetProblem(path, false);
  const TetMesh& mesh = problem.scene->mesh;
  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
  const Eigen::Vector3d margin = 0.1 * (hi - lo);
  constexpr int kPoints = 10000;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<Eigen::Vector3d> points(kPoints);
  for (Eigen::Vector3d& p : points) {
    for (int c = 0; c < 3; ++c)
      p[c] = lo[c] - margin[c] + uniform(rng) * (hi[c] - lo[c] + 2 * margin[c]);
  }
  const PointLocator& locator = problem.scene->setup->locator();
  int inside = 0;
  for (auto _ : state) {
    inside = 0;
    for (const Eigen::Vector3d& p : points) inside += locator.Locate(p).inside;
    benchmark::DoNotOptimize(inside);
  }
  SetCounters(state, problem);
  state.counters["points"] = kPoints;
  state.counters["inside_fraction"] = static_cast<double>(inside) / kPoints;
}

void BM_TrainingForces(benchmark::State& state, const std::string& path) {
  Problem& problem = GetProblem(path, false);
  const StaticSetup& setup = *problem.scene->setup;
  const Eigen::VectorXd dof_volumes = setup.FreeDofVolumes();
  TrainingForceOptions options;
  TrainingForces forces;
  std::string error;
  for (auto _ : state) {
    CHECK(ComputeTrainingForces(setup.assembler(), problem.scene->S_free,
                                problem.scene->row_weights, dof_volumes, options, &forces, &error))
        << error;
    benchmark::DoNotOptimize(forces.F.data());
  }
  SetCounters(state, problem);
  state.counters["kernel_dofs"] = forces.num_dofs;
}

}  // namespace
}  // namespace symmat

int main(int argc, char** argv) {
  google::InitGoogleLogging(argv[0]);
  using namespace symmat;
  return bench::RunSceneBenchmarks(argc, argv,
                                   {{"BM_EnergyValue", BM_EnergyValue},
                                    {"BM_EnergyValueAndGradient", BM_EnergyValueAndGradient},
                                    {"BM_Gather", BM_Gather},
                                    {"BM_GatherMatrixForm", BM_GatherMatrixForm},
                                    {"BM_Locate", BM_Locate},
                                    {"BM_TrainingForces", BM_TrainingForces}});
}
