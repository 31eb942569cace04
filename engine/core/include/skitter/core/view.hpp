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
#include "skitter/core/worker_pool.hpp"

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

  /// A data-parallel each: splits the candidate entities (the smallest storage's, in its dense
  /// order) across the pool's threads and calls fn(index, Entity, Components&...) for each entity
  /// that has them all, where index is its position among the candidates (stable while the
  /// registry's structure does not change, e.g. for per-entity slots in a scratch buffer). fn runs
  /// concurrently for different entities: it must touch only that entity's components and must not
  /// change the registry's structure, not even deferred. A null pool runs on this thread.
  template <typename Fn>
  void each_parallel(WorkerPool* pool, Fn&& fn, std::size_t min_per_range = 16) {
    IterationGuard guard(*registry_);
    const std::span<const Entity> entities = smallest().entities();
    parallel_for(
        pool, entities.size(),
        [&](std::size_t begin, std::size_t end) {
          for (std::size_t i = begin; i < end; ++i) {
            const Entity entity = entities[i];
            if (!contains_all(entity)) continue;
            fn(i, entity, *std::get<ComponentStorage<Components>*>(storages_)->try_get(entity)...);
          }
        },
        min_per_range);
  }

  /// The entities each_parallel walks, in its index order (the smallest storage's dense order);
  /// some may lack one of Components.
  std::span<const Entity> candidates() const { return smallest().entities(); }

  /// One of the view's components of an entity, or null.
  template <typename Component>
  Component* try_get(Entity entity) const {
    return std::get<ComponentStorage<Component>*>(storages_)->try_get(entity);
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
