#pragma once
/// @file
/// The ECS registry: creates and destroys entities, owns one sparse-set storage per component type,
/// and hands out views. Structural changes (emplace, remove, destroy) while a view is being
/// iterated would invalidate the iteration, so they throw std::logic_error then; queue them with
/// defer_emplace/defer_remove/defer_destroy instead: the registry applies them, in the order they
/// were recorded, when the outermost iteration ends.

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "skitter/core/component_storage.hpp"
#include "skitter/core/entity.hpp"

namespace skitter::core {

template <typename... Components>
class View;

namespace detail {
std::uint32_t next_component_type_id();
template <typename Component>
std::uint32_t component_type_id() {
  static const std::uint32_t id = next_component_type_id();
  return id;
}
}  // namespace detail

/// The ECS registry: entities, one sparse-set storage per component type, views.
class Registry {
 public:
  Registry() = default;
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  /// Safe at any time, also during iteration: a new entity has no components yet.
  Entity create();
  /// Removes every component of the entity and retires its handle. A stale handle is ignored.
  void destroy(Entity entity);
  bool alive(Entity entity) const;
  std::size_t alive_count() const { return alive_count_; }

  template <typename Component, typename... Args>
  Component& emplace(Entity entity, Args&&... args) {
    require_structural_change_allowed("emplace");
    require_alive(entity, "emplace");
    return storage<Component>().emplace(entity, std::forward<Args>(args)...);
  }

  template <typename Component>
  void remove(Entity entity) {
    require_structural_change_allowed("remove");
    if (auto* s = find_storage<Component>()) s->remove(entity);
  }

  template <typename Component>
  bool has(Entity entity) const {
    const auto* s = find_storage<Component>();
    return s != nullptr && s->contains(entity);
  }

  template <typename Component>
  Component* try_get(Entity entity) {
    auto* s = find_storage<Component>();
    return s != nullptr ? s->try_get(entity) : nullptr;
  }
  template <typename Component>
  const Component* try_get(Entity entity) const {
    const auto* s = find_storage<Component>();
    return s != nullptr ? s->try_get(entity) : nullptr;
  }

  /// Throws std::out_of_range when the entity lacks the component (or is stale).
  template <typename Component>
  Component& get(Entity entity) {
    if (Component* c = try_get<Component>(entity)) return *c;
    throw std::out_of_range("skitter::core::Registry::get: entity has no such component");
  }
  template <typename Component>
  const Component& get(Entity entity) const {
    if (const Component* c = try_get<Component>(entity)) return *c;
    throw std::out_of_range("skitter::core::Registry::get: entity has no such component");
  }

  template <typename... Components>
  View<Components...> view() {
    return View<Components...>(*this, &storage<Components>()...);
  }

  /// Deferred structural changes; applied when the outermost iteration ends.
  template <typename Component>
  void defer_emplace(Entity entity, Component component) {
    deferred_.push_back([entity, c = std::move(component)](Registry& r) mutable {
      if (r.alive(entity)) r.emplace<Component>(entity, std::move(c));
    });
    flush_if_idle();
  }
  template <typename Component>
  void defer_remove(Entity entity) {
    deferred_.push_back([entity](Registry& r) { r.remove<Component>(entity); });
    flush_if_idle();
  }
  void defer_destroy(Entity entity);
  std::size_t deferred_count() const { return deferred_.size(); }
  /// Applies the deferred changes now; a no-op while iterating.
  void flush_deferred();

  bool iterating() const { return iteration_depth_ > 0; }

  template <typename Component>
  ComponentStorage<Component>& storage() {
    const std::uint32_t id = detail::component_type_id<Component>();
    if (id >= storages_.size()) storages_.resize(id + 1);
    if (!storages_[id]) storages_[id] = std::make_unique<ComponentStorage<Component>>();
    return static_cast<ComponentStorage<Component>&>(*storages_[id]);
  }

 private:
  template <typename...>
  friend class View;

  template <typename Component>
  ComponentStorage<Component>* find_storage() const {
    const std::uint32_t id = detail::component_type_id<Component>();
    if (id >= storages_.size() || !storages_[id]) return nullptr;
    return static_cast<ComponentStorage<Component>*>(storages_[id].get());
  }

  void begin_iteration() { ++iteration_depth_; }
  void end_iteration() {
    if (--iteration_depth_ == 0) flush_deferred();
  }
  void flush_if_idle() {
    if (!iterating()) flush_deferred();
  }
  void require_structural_change_allowed(const char* what) const;
  void require_alive(Entity entity, const char* what) const;

  std::vector<std::uint32_t> generations_;
  std::vector<std::uint32_t> free_indices_;
  std::size_t alive_count_ = 0;
  std::vector<std::unique_ptr<ComponentStorageBase>> storages_;
  std::vector<std::function<void(Registry&)>> deferred_;
  int iteration_depth_ = 0;
};

}  // namespace skitter::core

#include "skitter/core/view.hpp"

namespace skitter::core {
template <typename... Components>
View<Components...>::IterationGuard::IterationGuard(Registry& r) : registry_(r) {
  registry_.begin_iteration();
}
template <typename... Components>
View<Components...>::IterationGuard::~IterationGuard() {
  registry_.end_iteration();
}
}  // namespace skitter::core
