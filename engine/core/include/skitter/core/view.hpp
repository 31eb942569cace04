#pragma once
/// @file
/// A view over the entities that have all of Components. It walks the smallest of the storages in
/// its dense order and probes the others, so iteration order is deterministic: it depends only on
/// the sequence of structural changes, never on addresses or hashing.

#include <algorithm>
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
            if (!(at<Components>(i, entity) && ...)) continue;
            fn(i, entity, *at<Components>(i, entity)...);
          }
        },
        min_per_range);
  }

  /// Blocks of candidates across the pool's threads: calls block_fn(begin, end) for consecutive
  /// candidate ranges of at most block_size, each range on one thread, inside one iteration guard.
  /// Inside, each_in(begin, end, fn) walks a range. For passes that go over the same creatures
  /// several times (phases between batched queries): a block's data stays in cache between them.
  /// The same rules as each_parallel apply to what block_fn may touch.
  template <typename BlockFn>
  void each_block_parallel(WorkerPool* pool, std::size_t block_size, BlockFn&& block_fn) {
    IterationGuard guard(*registry_);
    const std::size_t n = smallest().size();
    const std::size_t size = block_size > 0 ? block_size : 1;
    const std::size_t blocks = (n + size - 1) / size;
    parallel_for(pool, blocks, [&](std::size_t first, std::size_t last) {
      for (std::size_t b = first; b < last; ++b) block_fn(b * size, std::min(n, (b + 1) * size));
    });
  }

  /// Calls fn(index, Entity, Components&...) for the candidates in [begin, end) that have them
  /// all, on this thread; for use inside each_block_parallel.
  template <typename Fn>
  void each_in(std::size_t begin, std::size_t end, Fn&& fn) const {
    const std::span<const Entity> entities = smallest().entities();
    for (std::size_t i = begin; i < end && i < entities.size(); ++i) {
      const Entity entity = entities[i];
      if (!(at<Components>(i, entity) && ...)) continue;
      fn(i, entity, *at<Components>(i, entity)...);
    }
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

  // The component of the entity that is candidate i. Entities created together usually sit at the
  // same dense position in every storage, so that is tried first: a sequential read instead of a
  // sparse lookup.
  template <typename Component>
  Component* at(std::size_t i, Entity entity) const {
    ComponentStorage<Component>* s = std::get<ComponentStorage<Component>*>(storages_);
    const std::span<const Entity> dense = s->entities();
    if (i < dense.size() && dense[i] == entity) return &s->components()[i];
    return s->try_get(entity);
  }

  bool contains_all(Entity entity) const {
    return (std::get<ComponentStorage<Components>*>(storages_)->contains(entity) && ...);
  }

  Registry* registry_;
  std::tuple<ComponentStorage<Components>*...> storages_;
};

}  // namespace skitter::core
