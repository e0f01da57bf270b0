# Sourced by scripts/test.sh and scripts/test-tsan.sh: what the Release and sanitizer
# builds share, chosen to keep CI under its 45 min on 2 cores with a cold ccache.
#
# - launcher: ccache when installed, keyed on paths relative to the repository.
# - skylit_generator DIR: "-G Ninja" where ninja is installed and DIR is not configured yet
#   (a folder configured before keeps its generator; cmake refuses to switch). Ninja
#   compiles a target's objects while the libraries it links are still building; CMake's
#   Make generator starts a target only once the targets it links are done, so along the
#   module chain (sim <- scene <- render <- embed <- app <- tests) one of the two cores
#   waits at each module's last object.
# - sanitizer_config: the configure arguments of the ASan+UBSan and TSan builds.
#   -O1 -g1 in place of RelWithDebInfo's -O2 -g: a sanitizer object compiles in about half
#   the CPU time (0.53x, measured per object with GCC 12 on 4 of the slowest). Nothing the
#   sanitizers check is lost: they instrument each memory access, arithmetic operation and
#   synchronisation the optimiser leaves, and -O1 leaves at least as many as -O2 (ASan's
#   documentation suggests -O1 for a usable speed); -g1 still writes the line tables, so a report's stack
#   gives function, file and line for every frame, inlined ones included; it drops only
#   the local variables' locations, which a debugger wants and a report does not.
#   -fno-omit-frame-pointer and -fno-sanitize-recover=all stay (cmake/SkylitWarnings.cmake),
#   NDEBUG stays as in RelWithDebInfo, so the same assertions are compiled.
#   Off there, since no test runs them: bench, the CIGI Class Library (its tests run in the
#   Release pass) and the model generator.
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="$root"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

skylit_generator() {
  if command -v ninja >/dev/null && [ ! -f "$1/CMakeCache.txt" ]; then
    echo "-GNinja"
  fi
}

sanitizer_config=(
  -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
  -DSKYLIT_BUILD_BENCH=OFF -DSKYLIT_BUILD_CCL=OFF -DSKYLIT_BUILD_MODEL_GENERATOR=OFF
)
