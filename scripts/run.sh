#!/usr/bin/env bash
# The README's first command: installs whatever is missing (Debian packages), builds
# skylit in Release into build/, and runs the main job. Until `skylit run` exists, the main
# job is the shading bench in its quick form, which writes out/bench-shading/.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
./build/app/skylit bench shading --quick --out out/bench-shading
