#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine: installs the apt packages Skitter needs,
# configures and builds, then runs the requested job.
#   cmake/dev.sh run    build, then run the main job: the game (headless demo without a display)
#   cmake/dev.sh test   build, then run every test with ctest, then the tsan job, the asan job,
#                       then the glTF loader fuzzer (60 s)
#   cmake/dev.sh build  install packages, configure and build only
#   cmake/dev.sh tsan   the threaded tests under ThreadSanitizer: a g++ -fsanitize=thread
#                       RelWithDebInfo build in its own dir (SKITTER_TSAN_BUILD_DIR, default
#                       build-tsan) without render, assets, tools and benchmarks, building only the
#                       core and anim test executables (SKITTER_TSAN_TARGETS overrides the list),
#                       then `ctest -L threads`: the tests of every GoogleTest suite whose name
#                       contains Threads or WorkerPool (cmake/SkitterTargets.cmake labels them).
#                       TSAN_OPTIONS gets halt_on_error=1, so a data race fails its test.
#   cmake/dev.sh asan   every test of the headless modules (core, physics, anim, assets, rig, sim,
#                       cli, video, the frame output) and the view and game command-line tests
#                       under AddressSanitizer and
#                       UndefinedBehaviorSanitizer: a g++ -fsanitize=address,undefined build in
#                       its own dir (SKITTER_ASAN_BUILD_DIR, default build-asan) of only those test
#                       programs and the tools they run (SKITTER_ASAN_TARGETS overrides the list),
#                       then ctest on the tests labelled with those programs. Any report fails its
#                       test (halt_on_error), leaks too, except in the programs that render through
#                       Vulkan (see asan_vulkan_test_programs).
#   cmake/dev.sh fuzz   build the glTF loader fuzzer with clang (separate build dir) and run it
#                       for SKITTER_FUZZ_SECONDS (default 60) as the ctest assets_fuzz_smoke
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SKITTER_BUILD_DIR:-$root/build}
jobs=$(nproc 2>/dev/null || echo 2)

packages=(
  cmake ninja-build g++ pkg-config
  libglm-dev libgtest-dev libgmock-dev libbenchmark-dev libembree-dev
  libtinygltf-dev libstb-dev nlohmann-json3-dev clang libclang-rt-14-dev nodejs
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools libglfw3-dev
  xvfb xauth openbox
  libimgui-dev
  libdeflate-dev libavformat-dev libavcodec-dev libswscale-dev libavutil-dev ffmpeg
)

# The Khronos glTF-Validator (npm, pinned) that the spider asset test runs with node; it lives in
# the build tree so the test finds it. Without npm the test is skipped.
gltf_validator_version=2.0.0-dev.3.10
install_gltf_validator() {
  if [ -f "$build/npm/node_modules/gltf-validator/package.json" ] &&
    grep -q "\"version\": \"$gltf_validator_version\"" "$build/npm/node_modules/gltf-validator/package.json"; then
    return 0
  fi
  if ! command -v npm >/dev/null 2>&1; then
    # Debian's nodejs comes without npm; NodeSource's includes it.
    local sudo=()
    [ "$(id -u)" -eq 0 ] || sudo=(sudo)
    DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends npm
  fi
  npm install --prefix "$build/npm" --no-audit --no-fund "gltf-validator@$gltf_validator_version"
}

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

# The tests labelled `threads` (suites named *Threads* or *WorkerPool*) under ThreadSanitizer, in
# their own g++ build dir with only what the core and anim tests need. A few minutes on 2 cores.
tsan_targets="skitter_core_tests skitter_core_no_allocation_tests skitter_anim_tests"
run_tsan() {
  local tsan_build=${SKITTER_TSAN_BUILD_DIR:-$root/build-tsan}
  local targets
  read -r -a targets <<<"${SKITTER_TSAN_TARGETS:-$tsan_targets}"
  CXX=g++ cmake -S "$root" -B "$tsan_build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS=-fsanitize=thread -DSKITTER_BUILD_RENDER=OFF -DSKITTER_BUILD_ASSETS=OFF \
    -DSKITTER_BUILD_TOOLS=OFF -DSKITTER_BUILD_BENCHMARKS=OFF
  cmake --build "$tsan_build" -j "$jobs" --target "${targets[@]}"
  TSAN_OPTIONS="${TSAN_OPTIONS:+$TSAN_OPTIONS }halt_on_error=1" \
    ctest --test-dir "$tsan_build" -L threads -j 2 --output-on-failure --timeout 300
}

# The headless modules' tests and the view and game command-line tests under ASan + UBSan, in their
# own g++ build dir; ctest picks the tests by their program's label (cmake/SkitterTargets.cmake).
asan_test_programs="skitter_core_tests skitter_core_no_allocation_tests skitter_physics_tests
  skitter_anim_tests skitter_anim_no_allocation_tests skitter_assets_tests skitter_sim_tests
  skitter_cli_tests skitter_rig_tests skitter_game_tests skitter_video_tests
  skitter_frame_output_tests"
# These render through Vulkan in their own process: Mesa's lavapipe keeps a few allocations past its
# dlclose, which LeakSanitizer can only attribute to "<unknown module>", so leak checking is off for
# them (memory errors and undefined behaviour are still fatal).
asan_vulkan_test_programs="skitter_model_tests skitter_view_tests skitter_game_cli_tests"
asan_tools="skitter-sim skitter-view skitter skitter-spider-gen"
run_asan() {
  local asan_build=${SKITTER_ASAN_BUILD_DIR:-$root/build-asan}
  local targets
  read -r -a targets <<<"$(echo ${SKITTER_ASAN_TARGETS:-$asan_test_programs $asan_vulkan_test_programs $asan_tools})"
  # -Wno-maybe-uninitialized: with the sanitizers g++ 12 warns falsely inside libstdc++ (std::regex,
  # std::function); the Release build keeps the warning.
  CXX=g++ cmake -S "$root" -B "$asan_build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -Wno-maybe-uninitialized" \
    -DSKITTER_BUILD_BENCHMARKS=OFF
  cmake --build "$asan_build" -j "$jobs" --target "${targets[@]}"
  asan_ctest "$asan_build" "$asan_test_programs"
  asan_ctest "$asan_build" "$asan_vulkan_test_programs" detect_leaks=0
}
# asan_ctest BUILD_DIR "PROGRAMS" [ASAN_OPTION]: the tests labelled with those programs. Leaks are
# checked unless the option turns that off; the game and skitter-view, when a test runs them, turn
# it off for themselves (game/cli/include/skitter/cli/renderer_asan_options.hpp).
asan_ctest() {
  local programs labels
  read -r -a programs <<<"$(echo $2)"
  labels="^($(IFS='|'; echo "${programs[*]}"))\$"
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}halt_on_error=1${3:+:$3}" \
    LSAN_OPTIONS="suppressions=$root/cmake/lsan.supp:print_suppressions=0" \
    UBSAN_OPTIONS="${UBSAN_OPTIONS:+$UBSAN_OPTIONS:}halt_on_error=1:print_stacktrace=1" \
    ctest --test-dir "$1" -L "$labels" -j 2 --output-on-failure --timeout 600
}

# The glTF loader's libFuzzer target, in its own clang build dir so the main build keeps its
# compiler; runs for SKITTER_FUZZ_SECONDS (default 60) as the ctest assets_fuzz_smoke.
run_fuzz_smoke() {
  local fuzz_build=${SKITTER_FUZZ_BUILD_DIR:-$root/build-fuzz}
  CXX=clang++ cmake -S "$root" -B "$fuzz_build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSKITTER_BUILD_FUZZERS=ON -DSKITTER_BUILD_TOOLS=OFF -DSKITTER_BUILD_BENCHMARKS=OFF \
    -DSKITTER_FUZZ_SECONDS="${SKITTER_FUZZ_SECONDS:-60}"
  cmake --build "$fuzz_build" -j "$jobs" --target skitter_assets_fuzz
  ctest --test-dir "$fuzz_build" -R assets_fuzz_smoke --output-on-failure
}

case "${1:-}" in
  build)
    install_packages
    configure_and_build
    ;;
  test)
    install_packages
    configure_and_build
    install_gltf_validator
    SKITTER_REQUIRE_GLTF_VALIDATOR=1 ctest --test-dir "$build" -j 2 --output-on-failure --timeout 300
    run_tsan
    run_asan
    run_fuzz_smoke
    ;;
  run)
    install_packages
    configure_and_build
    shift
    # The game: in a window when there is a display, else the demo rendered headless to
    # ./skitter-frames (it says so). Arguments after `run` go to the game.
    "$build/bin/skitter" "$@"
    ;;
  tsan)
    install_packages
    run_tsan
    ;;
  asan)
    install_packages
    run_asan
    ;;
  fuzz)
    install_packages
    run_fuzz_smoke
    ;;
  *)
    echo "usage: cmake/dev.sh run|test|build|tsan|asan|fuzz" >&2
    exit 2
    ;;
esac
