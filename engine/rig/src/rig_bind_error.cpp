#include "skitter/rig/rig_bind_error.hpp"

#include <utility>

namespace skitter::rig {

RigBindError::RigBindError(std::string model, std::string reason)
    : core::Error((model.empty() ? std::string("(unnamed model)") : model) +
                  ": cannot bind a creature: " + reason),
      model_(std::move(model)),
      reason_(std::move(reason)) {}

}  // namespace skitter::rig
