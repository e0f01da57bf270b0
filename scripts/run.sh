#!/usr/bin/env bash
# The README's first command: installs whatever is missing (Debian packages), builds
# skylit in Release into build/, and runs the main job: `skylit run` on config/default.toml
# (111 aircraft, 1280x720) for 3600 frames (one minute of sim time), well under a minute on 2 cores,
# writing out/run/profile/ and every 120th frame to out/run/frames/.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
./scripts/install-deps.sh
# Same configuration as scripts/test.sh's Release pass (ccache when present), so that running
# one after the other does not rebuild.
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="$root"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
cmake --build build -j"$(nproc)"
./build/app/skylit run config/default.toml --frames 3600 --every 120 --out out/run
