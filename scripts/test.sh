#!/usr/bin/env bash
# Builds and runs the whole default test suite (ctest, assertions on), then
# the same tests under AddressSanitizer + UndefinedBehaviorSanitizer.
# Exits non-zero on any failure. Slow suites carry the ctest label `long`
# and are left out (run them with: ctest --test-dir build -L long).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
source "$here/setup.sh"
build="${QMP_BUILD_DIR:-$root/build}"
asan="${QMP_ASAN_BUILD_DIR:-$root/build-asan}"
start=$(date +%s)

echo "== build (Release, assertions on in tests)"
# Benchmarks are not built here (time budget of CI); build them with -DQMP_BUILD_BENCHMARKS=ON.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON -DQMP_BUILD_BENCHMARKS=OFF "${QMP_CMAKE_LAUNCHER[@]}"
cmake --build "$build" -j "$QMP_JOBS"
echo "== tests"
ctest --test-dir "$build" --output-on-failure -j "$QMP_JOBS" -LE long

echo "== build (ASan + UBSan: the test programs and qmp)"
cmake -S "$root" -B "$asan" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DBUILD_TESTING=ON -DQMP_SANITIZE=ON \
      -DQMP_BUILD_BENCHMARKS=OFF "${QMP_CMAKE_LAUNCHER[@]}"
cmake --build "$asan" -j "$QMP_JOBS" --target qmp_tests
echo "== tests under ASan + UBSan"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$asan" --output-on-failure -j "$QMP_JOBS" -LE "long|no_sanitizer"

echo "== all tests passed in $(( $(date +%s) - start )) s"
