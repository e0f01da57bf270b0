#!/usr/bin/env bash
# The README's second command: builds and runs the whole test suite twice, in a Release
# build (build/) and under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/).
# Warnings are errors when CI=true. Exits non-zero on any failure. Under CI=true a skipped
# test fails the run too: SKYLIT_SKIP (tests/common/skip.h) fails instead of skipping, and
# any test ctest still reports as skipped fails the run here (ctest counts a skip as a pass).
# Options: SKYLIT_SKIP_ASAN=1 runs the Release pass only (for quick local iteration).
# The vendored CIGI Class Library and the tests that need it are built in the Release pass
# only: it is third-party code that skylit does not ship, and it would add minutes to the
# sanitizer pass; skylit's own CIGI codec is in both passes and in the fuzzers.
# When ccache is installed (scripts/install-deps.sh installs it) the compiler goes through
# it, keyed on paths relative to the repository, so a second clone rebuilds from the cache.
# Both builds use Ninja where it is installed; the sanitizer build is -O1 -g1 and builds
# only what its tests run. Why, and why that keeps every check: scripts/build-settings.sh
# (CI's limit is 45 min on 2 cores with a cold cache).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
jobs="$(nproc)"
werror=OFF
if [ "${CI:-}" = "true" ]; then werror=ON; fi

# ctest with its output kept, then, under CI=true, a failure if any test was skipped.
run_ctest() {
  local dir="$1"
  shift
  local log="$dir/ctest-output.log"
  "$@" ctest --test-dir "$dir" --output-on-failure -j"$jobs" 2>&1 | tee "$log"
  if [ "${CI:-}" = "true" ] && grep -Eq '\*\*\*Skipped|\(Skipped\)' "$log"; then
    echo "== CI=true: these tests were skipped, which counts as a failure here:" >&2
    grep -E '\*\*\*Skipped' "$log" >&2 || true
    return 1
  fi
}

# shellcheck source=scripts/build-settings.sh
. "$root/scripts/build-settings.sh"

echo "== Release build and tests (build/)"
cmake -S . -B build $(skylit_generator build) -DCMAKE_BUILD_TYPE=Release -DSKYLIT_WERROR="$werror" \
  "${launcher[@]}"
cmake --build build -j"$jobs"
run_ctest build

if [ "${SKYLIT_SKIP_ASAN:-0}" != "1" ]; then
  echo "== ASan+UBSan build and tests (build-asan/)"
  cmake -S . -B build-asan $(skylit_generator build-asan) "${sanitizer_config[@]}" \
    -DSKYLIT_WERROR="$werror" -DSKYLIT_SANITIZE=address,undefined "${launcher[@]}"
  cmake --build build-asan -j"$jobs"
  run_ctest build-asan env ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fi
echo "== all tests passed"
