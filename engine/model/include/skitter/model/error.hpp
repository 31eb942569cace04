#pragma once
/// @file
/// skitter::model's one error type and ModelUploadError, the model the bridge cannot convert.

#include "skitter/core/error.hpp"

namespace skitter::model {

/// A model, pose or joint span the bridge cannot use; what() names the object and the problem.
class Error : public core::Error {
 public:
  using core::Error::Error;
};

/// A Model that cannot be converted for the renderer (an index out of range, a primitive or image
/// the renderer refuses).
class ModelUploadError : public Error {
 public:
  using Error::Error;
};

}  // namespace skitter::model
