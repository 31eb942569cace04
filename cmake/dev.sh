#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine: installs the apt packages Skitter needs,
# configures and builds, then runs the requested job.
#   cmake/dev.sh run    build, then run the main job (a skitter-sim walk)
#   cmake/dev.sh test   build, then run every test with ctest
#   cmake/dev.sh build  install packages, configure and build only
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SKITTER_BUILD_DIR:-$root/build}
jobs=$(nproc 2>/dev/null || echo 2)

packages=(
  cmake ninja-build g++ pkg-config
  libglm-dev libgtest-dev libgmock-dev libbenchmark-dev libembree-dev
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools libglfw3-dev libstb-dev xvfb xauth
)

install_packages() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  echo "dev.sh: installing ${missing[*]}"
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

configure_and_build() {
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build" -j "$jobs"
}

case "${1:-}" in
  build)
    install_packages
    configure_and_build
    ;;
  test)
    install_packages
    configure_and_build
    ctest --test-dir "$build" -j 2 --output-on-failure --timeout 300
    ;;
  run)
    install_packages
    configure_and_build
    shift
    if [ $# -eq 0 ]; then
      set -- walk --legs 4 --terrain hills --path square --seconds 20 --hz 50 --seed 1 --json
    fi
    "$build/bin/skitter-sim" "$@"
    ;;
  *)
    echo "usage: cmake/dev.sh run|test|build" >&2
    exit 2
    ;;
esac
