#pragma once
/// @file
/// rig's one error type: a model that cannot drive a creature (binding, retargeting set-up).
/// Like every module's error it is a core::Error.

#include <string>

#include "skitter/core/error.hpp"

namespace skitter::rig {

/// what() is "<model>: cannot bind a creature: <what is missing>", e.g.
///   fox.glb: cannot bind a creature: no legs found (no chain of 2 or more bones reaches the
///   ground)
class RigBindError : public core::Error {
 public:
  RigBindError(std::string model, std::string reason);
  const std::string& model() const { return model_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string model_;
  std::string reason_;
};

}  // namespace skitter::rig
