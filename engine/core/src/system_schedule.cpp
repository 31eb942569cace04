#include "skitter/core/system_schedule.hpp"

#include <stdexcept>

#include "skitter/core/error.hpp"

namespace skitter::core {

void SystemSchedule::add(std::string name, SystemFn fn) {
  if (!fn) throw Error("skitter::core::SystemSchedule::add: empty system '" + name + "'");
  for (const System& s : systems_) {
    if (s.name == name) {
      throw Error("skitter::core::SystemSchedule::add: duplicate system '" + name + "'");
    }
  }
  systems_.push_back(System{std::move(name), std::move(fn)});
}

void SystemSchedule::run(Registry& registry, double step_seconds) const {
  for (const System& s : systems_) {
    s.run(registry, step_seconds);
    registry.flush_deferred();
  }
}

}  // namespace skitter::core
