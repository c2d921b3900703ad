#!/usr/bin/env bash
# Every test (unit, validation, integration) under AddressSanitizer + UndefinedBehaviorSanitizer,
# in build-sanitize/. About 20 minutes on 2 cores, so CI runs only the engine's unit tests so
# (.ci/run); run this before a release and after changes outside the engine.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-sanitize -G Ninja -DDMLS_SANITIZE=ON -DDMLS_SANITIZE_ALL=ON -DDMLS_BUILD_BENCH=OFF
cmake --build build-sanitize -j"$(nproc)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$(pwd)/tests/fuzz/lsan.supp \
  ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)"
