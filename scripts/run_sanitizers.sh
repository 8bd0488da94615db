#!/usr/bin/env bash
# Builds symmat and its tests with AddressSanitizer and UndefinedBehaviorSanitizer
# (SYMMAT_SANITIZE=ON, RelWithDebInfo) in a separate build directory and runs the whole ctest
# suite under them. Any sanitizer report fails the test that triggered it (UBSan is built with
# -fno-sanitize-recover, ASan aborts on the first error), so a clean run is a green ctest.
#
# Usage: scripts/run_sanitizers.sh [build-dir] [ctest args...]   (default build-dir: build-asan)
# Environment: JOBS (default: nproc) for the build and ctest; ASAN_OPTIONS / UBSAN_OPTIONS are
# extended, not replaced. Prints the configure, build and test times at the end.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-${repo}/build-asan}"
shift || true
jobs="${JOBS:-$(nproc)}"

# halt_on_error and abort make every finding fatal; detect_leaks stays on (LeakSanitizer).
# strict_string_checks and check_initialization_order catch a few more classes of bugs.
export ASAN_OPTIONS="${ASAN_OPTIONS:+${ASAN_OPTIONS}:}halt_on_error=1:abort_on_error=0:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:+${UBSAN_OPTIONS}:}print_stacktrace=1:halt_on_error=1"
# Leaks inside third-party runtimes we do not own (OpenMP thread pools, BLAS buffers) would be
# reported at exit; suppress only those libraries, never symmat code.
supp="${build}/lsan.supp"
mkdir -p "${build}"
cat >"${supp}" <<'EOF'
leak:libgomp.so
leak:libopenblas
leak:libblas
leak:libatlas
EOF
export LSAN_OPTIONS="${LSAN_OPTIONS:+${LSAN_OPTIONS}:}suppressions=${supp}:print_suppressions=0"

t0=${SECONDS}
cmake -S "${repo}" -B "${build}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSYMMAT_SANITIZE=ON \
  -DSYMMAT_BUILD_TESTS=ON -DSYMMAT_BUILD_EXAMPLES=ON -DSYMMAT_BUILD_BENCHMARKS=OFF \
  >"${build}/configure.log" 2>&1 || { cat "${build}/configure.log"; exit 1; }
t1=${SECONDS}
cmake --build "${build}" -j"${jobs}"
t2=${SECONDS}
status=0
ctest --test-dir "${build}" --output-on-failure -j"${jobs}" "$@" || status=$?
t3=${SECONDS}
echo "run_sanitizers: configure $((t1 - t0)) s, build $((t2 - t1)) s, ctest $((t3 - t2)) s" \
  "(${jobs} jobs); ctest exit status ${status}"
exit "${status}"
