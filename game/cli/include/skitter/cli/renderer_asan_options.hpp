#pragma once
// Included once, by the main() file of each tool that renders through Vulkan (the game,
// skitter-view). In an AddressSanitizer build (cmake/dev.sh asan), Mesa's lavapipe keeps a few
// allocations past its unloading, which LeakSanitizer can only attribute to "<unknown module>";
// so these tools do not check for leaks, while memory errors still stop them. The ASAN_OPTIONS
// environment variable still overrides this.

#if defined(__SANITIZE_ADDRESS__)
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }
#endif
