#!/usr/bin/env bash
# ThreadSanitizer pass over the modules that run threads (the render workers, the scene's
# parallel posing, the library's Scenes on several threads): builds test_render,
# test_scene and test_embed with -fsanitize=thread into build-tsan/ and runs them. CI runs
# it after scripts/test.sh. A data race is a failure (halt_on_error). The build's flags
# (-O1 -g1, Ninja) are those of the ASan pass, see scripts/build-settings.sh; only the
# three test binaries and the modules they link are built.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
werror=OFF
if [ "${CI:-}" = "true" ]; then werror=ON; fi
# shellcheck source=scripts/build-settings.sh
. "$root/scripts/build-settings.sh"
echo "== ThreadSanitizer build and tests (build-tsan/: test_render, test_scene, test_embed)"
cmake -S . -B build-tsan $(skylit_generator build-tsan) "${sanitizer_config[@]}" \
  -DSKYLIT_WERROR="$werror" -DSKYLIT_SANITIZE=thread "${launcher[@]}"
cmake --build build-tsan -j"$(nproc)" --target test_render test_scene test_embed
# The binaries are run directly: ctest would also list the modules not built here.
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
for t in test_render test_scene test_embed; do
  echo "-- $t"
  ./build-tsan/tests/$t --gtest_brief=1
done
echo "== ThreadSanitizer: no races found"
