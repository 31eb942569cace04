#pragma once
// The limits every tool applies to the same kind of argument, so `--size`, `--frames` and `--seed`
// accept the same values in the game and in skitter-view.

#include <cstdint>

namespace skitter::cli {

// Rendered image sides in pixels (--size WxH). The renderer's offscreen target allows up to 8192.
inline constexpr std::uint32_t kMinImageSide = 16;
inline constexpr std::uint32_t kMaxImageSide = 8192;
// Frames one headless run writes (--frames N).
inline constexpr long long kMaxFrames = 1000000;
// Seeds (--seed K): up to 2^53, so a JSON reader gets them back exactly as a double.
inline constexpr long long kMaxSeed = 1ll << 53;

}  // namespace skitter::cli
