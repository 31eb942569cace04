#pragma once
/// @file
/// skitter::video's one error type.

#include "skitter/core/error.hpp"

namespace skitter::video {

/// A video that cannot be made as asked: a file name without a known container, no encoder for
/// its codec in this FFmpeg, a size the codec cannot take, or an encoder that failed. A failed
/// file write is core::WriteError ("cannot write FILE: reason") instead.
class Error : public core::Error {
 public:
  using core::Error::Error;
};

}  // namespace skitter::video
