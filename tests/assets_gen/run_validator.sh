#!/bin/sh
# ctest wrapper: runs the Khronos glTF-Validator on the given files, or exits 77 (skipped) when the
# npm package is not installed (cmake/dev.sh test installs it into the build tree). With
# SKITTER_REQUIRE_GLTF_VALIDATOR=1 (set by cmake/dev.sh, so CI) a missing validator fails instead.
#   run_validator.sh NODE NODE_MODULES_DIR SCRIPT FILE...
node=$1 modules=$2 script=$3
shift 3
if [ ! -f "$modules/gltf-validator/package.json" ]; then
  echo "gltf-validator is not installed in $modules; install it with:"
  echo "  npm install --prefix \"$(dirname "$modules")\" gltf-validator@2.0.0-dev.3.10"
  [ "${SKITTER_REQUIRE_GLTF_VALIDATOR:-0}" = 1 ] && exit 1
  exit 77
fi
exec "$node" "$script" "$modules" "$@"
