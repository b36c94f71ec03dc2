#!/usr/bin/env bash
# CI, second half (docs/RELIABILITY.md, "CI"): one clang build (./build-sanitize, or $BUILD_DIR) with
# AddressSanitizer + UndefinedBehaviorSanitizer (and libFuzzer's coverage instrumentation), then
#   1. the fast test suite on it (every test of the README's test command, sanitized, but the lint
#      checks, which run no project code; the `formflight` processes the tests start are the
#      sanitized binary too), and
#   2. a short fuzz run of every fuzz target (FORMFLIGHT_FUZZ_SECONDS each, default 25).
# Any sanitizer finding aborts its process (-fno-sanitize-recover=all), so it fails the test.
# Usage: bash tools/ci_reliability.sh   (after tools/setup.sh, from anywhere)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
dir=${BUILD_DIR:-build-sanitize}
# FORMFLIGHT_FUZZ instruments everything with ASan + UBSan (as FORMFLIGHT_SANITIZE does) plus
# libFuzzer's coverage hooks, so one build serves the sanitized suite and the fuzzers.
if [ ! -f "$dir/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DFORMFLIGHT_FUZZ=ON -DFORMFLIGHT_BENCHMARKS=OFF >/dev/null
fi
if ! cmake --build "$dir" --parallel "$jobs" >"$dir/build.log" 2>&1; then
  tail -50 "$dir/build.log"
  echo "ci_reliability: sanitizer build failed (log: $dir/build.log)" >&2
  exit 1
fi
# detect_leaks=0: the render tests' processes end with allocations of Mesa (libOSMesa.so) and of
# code without a module (llvmpipe's JIT-compiled shaders), which suppressions cannot name
# (docs/RELIABILITY.md, "Sanitizers and CI"). Every other ASan and UBSan check is on.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir "$dir" -LE 'long|fuzz|lint|objects|interop|cluster' --output-on-failure -j1
ctest --test-dir "$dir" -L fuzz --output-on-failure -j"$jobs"
