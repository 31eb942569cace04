#pragma once
/// @file
/// A view over the entities that have all of Components. It walks the smallest of the storages in
/// its dense order and probes the others, so iteration order is deterministic: it depends only on
/// the sequence of structural changes, never on addresses or hashing.

#include <array>
#include <cstddef>
#include <tuple>
#include <type_traits>

#include "skitter/core/component_storage.hpp"
#include "skitter/core/entity.hpp"

namespace skitter::core {

class Registry;

template <typename... Components>
class View {
  static_assert(sizeof...(Components) > 0, "a view needs at least one component type");

 public:
  View(Registry& registry, ComponentStorage<Components>*... storages)
      : registry_(&registry), storages_(storages...) {}

  /// Calls fn(Entity, Components&...) or fn(Components&...) for each matching entity. Structural
  /// changes inside fn must go through Registry::defer_*; they are applied after the outermost
  /// loop.
  template <typename Fn>
  void each(Fn&& fn) {
    IterationGuard guard(*registry_);
    const ComponentStorageBase& lead = smallest();
    const std::span<const Entity> entities = lead.entities();
    for (std::size_t i = 0; i < entities.size(); ++i) {
      const Entity entity = entities[i];
      if (!contains_all(entity)) continue;
      if constexpr (std::is_invocable_v<Fn, Entity, Components&...>) {
        fn(entity, *std::get<ComponentStorage<Components>*>(storages_)->try_get(entity)...);
      } else {
        fn(*std::get<ComponentStorage<Components>*>(storages_)->try_get(entity)...);
      }
    }
  }

  /// Number of entities that have all of Components (walks the smallest storage).
  std::size_t count() const {
    std::size_t n = 0;
    for (const Entity entity : smallest().entities()) n += contains_all(entity) ? 1 : 0;
    return n;
  }

 private:
  class IterationGuard {
   public:
    explicit IterationGuard(Registry& r);
    ~IterationGuard();
    IterationGuard(const IterationGuard&) = delete;
    IterationGuard& operator=(const IterationGuard&) = delete;

   private:
    Registry& registry_;
  };

  const ComponentStorageBase& smallest() const {
    const std::array<const ComponentStorageBase*, sizeof...(Components)> all{
        std::get<ComponentStorage<Components>*>(storages_)...};
    const ComponentStorageBase* best = all[0];
    for (const ComponentStorageBase* s : all) {
      if (s->size() < best->size()) best = s;
    }
    return *best;
  }

  bool contains_all(Entity entity) const {
    return (std::get<ComponentStorage<Components>*>(storages_)->contains(entity) && ...);
  }

  Registry* registry_;
  std::tuple<ComponentStorage<Components>*...> storages_;
};

}  // namespace skitter::core
