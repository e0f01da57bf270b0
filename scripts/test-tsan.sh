#!/usr/bin/env bash
# ThreadSanitizer pass over the modules that run threads (the render workers, the scene's
# parallel posing, the library's Scenes on several threads): builds test_render,
# test_scene and test_embed with -fsanitize=thread into build-tsan/ and runs them. CI runs
# it after scripts/test.sh. A data race is a failure (halt_on_error).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
werror=OFF
if [ "${CI:-}" = "true" ]; then werror=ON; fi
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="$root"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
echo "== ThreadSanitizer build and tests (build-tsan/: test_render, test_scene, test_embed)"
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSKYLIT_WERROR="$werror" \
  -DSKYLIT_SANITIZE=thread -DSKYLIT_BUILD_BENCH=OFF -DSKYLIT_BUILD_CCL=OFF "${launcher[@]}"
cmake --build build-tsan -j"$(nproc)" --target test_render test_scene test_embed
# The binaries are run directly: ctest would also list the modules not built here.
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
for t in test_render test_scene test_embed; do
  echo "-- $t"
  ./build-tsan/tests/$t --gtest_brief=1
done
echo "== ThreadSanitizer: no races found"
