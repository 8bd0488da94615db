// The main() of the per-scene Google Benchmark binaries: registers each kernel on each scene of
// $SYMMAT_BENCH_SCENES (default: the committed cuboids), named "<kernel>/<scene>", in ms, and runs.
#ifndef SYMMAT_BENCHMARKS_RUN_SCENE_BENCHMARKS_H_
#define SYMMAT_BENCHMARKS_RUN_SCENE_BENCHMARKS_H_

#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "benchmarks/bench_scene.h"
#include "symmat/fem/blas_threads.h"

namespace symmat {
namespace bench {

using SceneKernel = void (*)(benchmark::State&, const std::string&);

inline int RunSceneBenchmarks(int argc, char** argv,
                              const std::vector<std::pair<const char*, SceneKernel>>& kernels) {
  SetBlasThreads(1);  // as the symmat binaries do (--blas_threads)
  const std::string scenes = std::string(SYMMAT_SOURCE_DIR) + "/scenes/";
  const std::vector<std::string> paths = ScenePaths(
      "SYMMAT_BENCH_SCENES",
      {scenes + "cuboid_1k.json", scenes + "cuboid_5k.json", scenes + "cuboid_12k.json"});
  for (const auto& kernel : kernels) {
    for (const std::string& path : paths) {
      benchmark::RegisterBenchmark((std::string(kernel.first) + "/" + SceneName(path)).c_str(),
                                   kernel.second, path)
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace bench
}  // namespace symmat

#endif  // SYMMAT_BENCHMARKS_RUN_SCENE_BENCHMARKS_H_
