#!/usr/bin/env bash
# Fuzzes each mesh reader with libFuzzer for a bounded time.
#
# Usage: scripts/fuzz_readers.sh [build-dir]   (default build-dir: build-fuzz)
# Environment: FUZZ_SECONDS (default 30) per target; FUZZ_TARGETS (default "gmsh tetgen medit vtu").
# Installs clang and its fuzzer runtime with apt-get if they are missing, configures a separate
# clang build with SYMMAT_BUILD_FUZZERS=ON, builds the fuzz_* targets only, and runs each on a
# seed corpus made from tests/data/io. Crash reproducers are written to <build-dir>/crashes/.
# Exits non-zero if any target finds a crash.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-${repo}/build-fuzz}"
seconds="${FUZZ_SECONDS:-30}"
targets="${FUZZ_TARGETS:-gmsh tetgen medit vtu}"

if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a \
    >/dev/null 2>&1; then
  echo "Installing clang and libFuzzer..."
  sudo_cmd=""
  if [ "$(id -u)" != 0 ]; then sudo_cmd="sudo"; fi
  ${sudo_cmd} apt-get update
  ${sudo_cmd} apt-get install -y clang libclang-rt-14-dev libomp-14-dev
fi

mkdir -p "${build}"
cmake -S "${repo}" -B "${build}" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSYMMAT_BUILD_FUZZERS=ON -DSYMMAT_BUILD_TESTS=OFF -DSYMMAT_BUILD_EXAMPLES=OFF \
  -DSYMMAT_BUILD_BENCHMARKS=OFF >"${build}/configure.log" 2>&1 ||
  { cat "${build}/configure.log"; exit 1; }
for target in ${targets}; do
  cmake --build "${build}" -j"$(nproc)" --target "fuzz_${target}"
done

data="${repo}/tests/data/io"
mkdir -p "${build}/crashes"
status=0
for target in ${targets}; do
  corpus="${build}/corpus/${target}"
  mkdir -p "${corpus}"
  case "${target}" in
    gmsh) cp "${data}"/*.msh "${corpus}/" ;;
    medit) cp "${data}"/*.mesh "${corpus}/" ;;
    vtu) cp "${data}"/*.vtu "${corpus}/" ;;
    tetgen)
      # One input holds the .node and the .ele contents separated by a NUL byte.
      { cat "${data}/tiny.node"; printf '\0'; cat "${data}/tiny.ele"; } >"${corpus}/tiny" ;;
  esac
  echo "=== fuzz_${target} for ${seconds} s"
  if ! "${build}/bin/fuzz_${target}" "${corpus}" -max_total_time="${seconds}" -max_len=65536 \
      -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
      -artifact_prefix="${build}/crashes/${target}-" 2>"${build}/fuzz_${target}.log"; then
    echo "fuzz_${target} FAILED; see ${build}/fuzz_${target}.log and ${build}/crashes/"
    tail -40 "${build}/fuzz_${target}.log"
    status=1
  else
    grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "${build}/fuzz_${target}.log" || true
  fi
done
exit "${status}"
