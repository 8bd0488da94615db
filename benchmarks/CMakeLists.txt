# Google Benchmark harness (issue 6). scripts/run_benchmarks.sh runs all of it; results and the
# commands that made them are in benchmarks/results/README.md.
find_package(benchmark REQUIRED)

# Scene loading shared by the benchmarks (through the library, as the examples do).
add_library(symmat_bench_scene STATIC bench_scene.cc)
target_link_libraries(symmat_bench_scene PUBLIC symmat::symmat)
target_include_directories(symmat_bench_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(symmat_bench_scene PUBLIC SYMMAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# FEM cost floor: assembly, numeric factorization, 1/40/70-column block solves.
add_executable(bm_fem bm_fem.cc)
target_link_libraries(bm_fem PRIVATE symmat_bench_scene benchmark::benchmark)

# Energy evaluation with/without gradient, point location, training-force eigen-solve.
add_executable(bm_energy bm_energy.cc)
target_link_libraries(bm_energy PRIVATE symmat_bench_scene benchmark::benchmark OpenMP::OpenMP_CXX)

# One optimizer iteration against one factorization + one 40-RHS solve, side by side.
add_executable(bm_iteration_ratio bm_iteration_ratio.cc)
target_link_libraries(bm_iteration_ratio PRIVATE symmat_bench_scene gflags)
