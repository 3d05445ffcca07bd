#!/usr/bin/env bash
# Builds and runs the whole default test suite (ctest, assertions on), then
# the core, operator and feature curve suites again under AddressSanitizer +
# UndefinedBehaviorSanitizer (QMP_SANITIZE_SUITES=all: every suite).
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
echo "== tests ($(( $(date +%s) - start )) s)"
ctest --test-dir "$build" --output-on-failure -j "$QMP_JOBS" -LE long

sanitize_suites="${QMP_SANITIZE_SUITES:-core;operators;feature_curves}"
echo "== build (ASan + UBSan: test suites ${sanitize_suites}, on Surface_mesh only; $(( $(date +%s) - start )) s)"
# Budget of CI (2 cores, 30 min in all). Measured on this kind of machine: the Release build
# and tests take 840 s. A TU of the core suite compiles in 157 s at Release -O2, 411 s at -O1
# with ASan + UBSan and 205 s at -O0 with them, so the sanitized build is -O0, on
# Surface_mesh only (QMP_TESTS_SURFACE_MESH_ONLY; the Release run covers Polyhedron_3), with
# fewer randomized attempts, and without qmp and the examples (tested in the Release run).
# Sanitizing every suite took 495 s to build and 1150 s to test: CI sanitizes the core and
# operator suites (the generic mesh code and every transactional operator) and the feature
# curve suite (77 s to build, 31 s to test: its largest clouds are left to the Release run);
# QMP_SANITIZE_SUITES=all sanitizes all of them.
cmake -S "$root" -B "$asan" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O0 -g1" -DBUILD_TESTING=ON -DQMP_SANITIZE=ON \
      -DQMP_TESTS_SURFACE_MESH_ONLY=ON -DQMP_BUILD_EXAMPLES=OFF -DQMP_BUILD_BENCHMARKS=OFF \
      -DQMP_SANITIZE_SUITES="${sanitize_suites}" "${QMP_CMAKE_LAUNCHER[@]}"
cmake --build "$asan" -j "$QMP_JOBS" --target qmp_tests
echo "== tests under ASan + UBSan ($(( $(date +%s) - start )) s)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$asan" --output-on-failure -j "$QMP_JOBS" -LE "long|no_sanitizer"

echo "== all tests passed in $(( $(date +%s) - start )) s"
