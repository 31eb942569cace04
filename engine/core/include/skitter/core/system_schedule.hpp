#pragma once
/// @file
/// Systems run once per fixed step in the order they were added, never reordered, so a step is
/// reproducible. Deferred structural changes are applied after each system.

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "skitter/core/error.hpp"
#include "skitter/core/registry.hpp"

namespace skitter::core {

/// Runs systems once per fixed step in the order they were added.
class SystemSchedule {
 public:
  using SystemFn = std::function<void(Registry&, double step_seconds)>;

  struct System {
    std::string name;
    SystemFn run;
  };

  /// Throws core::Error for an empty function or a name already in the schedule.
  void add(std::string name, SystemFn fn);
  void run(Registry& registry, double step_seconds) const;
  std::span<const System> systems() const { return systems_; }

 private:
  std::vector<System> systems_;
};

}  // namespace skitter::core
