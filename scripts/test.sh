#!/usr/bin/env bash
# The README's second command: builds and runs the whole test suite twice, in a Release
# build (build/) and under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/).
# Warnings are errors when CI=true. Exits non-zero on any failure.
# Options: SKYLIT_SKIP_ASAN=1 runs the Release pass only (for quick local iteration).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
jobs="$(nproc)"
werror=OFF
if [ "${CI:-}" = "true" ]; then werror=ON; fi

echo "== Release build and tests (build/)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSKYLIT_WERROR="$werror"
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

if [ "${SKYLIT_SKIP_ASAN:-0}" != "1" ]; then
  echo "== ASan+UBSan build and tests (build-asan/)"
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSKYLIT_WERROR="$werror" \
    -DSKYLIT_SANITIZE=address,undefined -DSKYLIT_BUILD_BENCH=OFF
  cmake --build build-asan -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs"
fi
echo "== all tests passed"
