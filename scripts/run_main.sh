#!/usr/bin/env bash
# The README's first command: install dependencies, build (Release) and run the main job, the
# stiffness optimization of the built-in default scene (scenes/cuboid_5k.json).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSYMMAT_BUILD_TESTS=OFF -DSYMMAT_BUILD_BENCHMARKS=OFF
cmake --build build -j"$(nproc)" --target symmat_optimize symmat_eval
mkdir -p out
./build/bin/symmat_optimize --output=out/cuboid_5k_optimized.vtu --report=out/cuboid_5k_report.json "$@"
