#!/usr/bin/env bash
# Rebuilds skitter-spider-gen and rewrites the committed spider assets in assets/.
# Run after changing game/spider_asset/ or the spider config/rig, then commit the .glb files.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SKITTER_BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target skitter-spider-gen
for legs in 4 6 8; do
  "$build/bin/skitter-spider-gen" --legs "$legs" --out "$root/assets/spider_${legs}legs.glb"
done
