# Google Benchmark harness.
find_package(benchmark REQUIRED)

# FEM cost floor: assembly, numeric factorization, 40-column block solve.
add_executable(bm_fem bm_fem.cc)
target_link_libraries(bm_fem PRIVATE symmat::symmat benchmark::benchmark)
