#!/usr/bin/env bash
# Approves the current renders as the golden images of this machine's Vulkan driver:
# runs the golden-image tests with SKITTER_APPROVE_GOLDENS=1, which writes
# tests/render/golden/<driver>/<name>.png. LOOK at every image before committing it.
#   cmake/approve-goldens.sh [gtest filter, default *Golden*]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SKITTER_BUILD_DIR:-$root/build}
filter=${1:-*Golden*}
cmake --build "$build" --target skitter_render_tests
SKITTER_APPROVE_GOLDENS=1 "$build/bin/skitter_render_tests" --gtest_filter="$filter"
git -C "$root" status --short -- tests/render/golden
echo "approve-goldens: look at each image above before you commit it"
