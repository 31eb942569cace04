#pragma once
/// @file
/// assets' one error type, the base of LoadError (a glTF that cannot be loaded): thrown at load
/// time, and by the pose, skinning and bounds helpers when given a model, skin, scene or span that
/// does not match (a wrong index or size: the caller's set-up, checked once, not per sample).

#include "skitter/core/error.hpp"

namespace skitter::assets {

/// A model or argument the assets functions cannot use; what() names the call and the value.
class Error : public core::Error {
 public:
  using core::Error::Error;
};

}  // namespace skitter::assets
