#include "skitter/core/registry.hpp"

#include <atomic>
#include <limits>
#include <string>

#include "skitter/core/error.hpp"

namespace skitter::core {

namespace detail {
std::uint32_t next_component_type_id() {
  static std::atomic<std::uint32_t> counter{0};
  return counter.fetch_add(1);
}
}  // namespace detail

namespace {
// A generation that reaches this value retires its index for good, so it can never wrap around to
// a value an old handle still holds.
constexpr std::uint32_t kRetiredGeneration = std::numeric_limits<std::uint32_t>::max();
}  // namespace

Entity Registry::create() {
  ++alive_count_;
  if (!free_indices_.empty()) {
    const std::uint32_t index = free_indices_.back();
    free_indices_.pop_back();
    return Entity{index, generations_[index]};
  }
  if (generations_.size() >= Entity::kInvalidIndex) {
    --alive_count_;
    throw Error("skitter::core::Registry::create: out of entity indices");
  }
  generations_.push_back(0);
  return Entity{static_cast<std::uint32_t>(generations_.size() - 1), 0};
}

bool Registry::alive(Entity entity) const {
  return entity.index < generations_.size() && generations_[entity.index] == entity.generation &&
         entity.generation != kRetiredGeneration;
}

void Registry::destroy(Entity entity) {
  require_structural_change_allowed("destroy");
  if (!alive(entity)) return;
  for (const auto& s : storages_) {
    if (s) s->remove(entity);
  }
  --alive_count_;
  const std::uint32_t next = ++generations_[entity.index];
  if (next != kRetiredGeneration) free_indices_.push_back(entity.index);
}

void Registry::defer_destroy(Entity entity) {
  deferred_.push_back([entity](Registry& r) { r.destroy(entity); });
  flush_if_idle();
}

void Registry::flush_deferred() {
  if (iterating()) return;
  // Applying a change may not defer more (nothing iterates now), but index, not iterate, anyway.
  for (std::size_t i = 0; i < deferred_.size(); ++i) deferred_[i](*this);
  deferred_.clear();
}

void Registry::require_structural_change_allowed(const char* what) const {
  if (iterating()) {
    throw std::logic_error(std::string("skitter::core::Registry::") + what +
                           " during view iteration; use the defer_* form");
  }
}

void Registry::require_alive(Entity entity, const char* what) const {
  if (!alive(entity)) {
    throw std::logic_error(std::string("skitter::core::Registry::") + what +
                           ": entity handle is stale or null");
  }
}

}  // namespace skitter::core
