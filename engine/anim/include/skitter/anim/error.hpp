#pragma once
/// @file
/// anim's one error type, the base of ConfigError (an invalid setting) and CreatureFileError (a
/// creature file that cannot be used): thrown when a spider, rig, dynamics or gait is built or
/// configured from invalid input. Steps never throw: a failed IK run is counted in CreaturePose.

#include "skitter/core/error.hpp"

namespace skitter::anim {

/// Invalid input to an anim constructor or setter; what() names the call and the value.
class Error : public core::Error {
 public:
  using core::Error::Error;
};

}  // namespace skitter::anim
