#!/usr/bin/env bash
# Approves the current renders as the golden images of this machine's Vulkan driver:
# runs the golden-image tests with SKITTER_APPROVE_GOLDENS=1, which writes
# tests/{render,model,game}/golden/<driver>/<name>.png. LOOK at every image before committing it.
#   cmake/approve-goldens.sh [gtest filter, default *Golden*]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SKITTER_BUILD_DIR:-$root/build}
filter=${1:-*Golden*}
# The test binaries that hold golden-image tests: the renderer's, the glTF bridge's, the game's.
suites=(skitter_render_tests skitter_model_tests skitter_game_cli_tests)
cmake --build "$build" --target "${suites[@]}" skitter skitter-view
for suite in "${suites[@]}"; do
  SKITTER_APPROVE_GOLDENS=1 "$build/bin/$suite" --gtest_filter="$filter"
done
git -C "$root" status --short -- tests/render/golden tests/model/golden tests/game/golden
echo "approve-goldens: look at each image above before you commit it"
