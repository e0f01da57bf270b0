#!/usr/bin/env bash
# Installs every system package skylit needs to build, test and bench, on Debian 12.
# Idempotent: it asks apt only for what is missing, and does nothing when all is present.
# Nothing is downloaded at configure or build time; this script is the only install step.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git ccache
  clang clang-format clang-tidy libclang-rt-14-dev
  libglfw3-dev libglm-dev libopenmesh-dev libgeographiclib-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libtomlplusplus-dev libpng-dev zlib1g-dev
  nlohmann-json3-dev libpugixml-dev libzip-dev
  liberfa-dev python3 python3-erfa python3-numpy
  doxygen libepoxy-dev xvfb xauth libgl1-mesa-dri
  ffmpeg
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
