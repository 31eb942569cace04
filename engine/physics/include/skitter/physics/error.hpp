#pragma once
/// @file
/// physics' one error type: thrown when a mesh, terrain or collider is built from invalid input
/// (non-finite positions, indices out of range, unknown terrain names) or a batch query is given
/// mismatched spans. Ray casts themselves never throw: a miss is an empty optional.

#include "skitter/core/error.hpp"

namespace skitter::physics {

/// Invalid input to a physics constructor or batch call; what() names the call and the value.
class Error : public core::Error {
 public:
  using core::Error::Error;
};

}  // namespace skitter::physics
