#pragma once
/// @file
/// Sparse-set storage of one component type: a sparse array maps an entity index to a position in
/// two dense arrays (entities and components), so iteration is a linear walk over packed data and
/// add, remove and lookup are O(1). Removal swaps the last element into the hole, so the dense
/// order depends only on the sequence of operations: iteration is deterministic.

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "skitter/core/entity.hpp"

namespace skitter::core {

class ComponentStorageBase {
 public:
  virtual ~ComponentStorageBase() = default;
  virtual bool contains(Entity entity) const = 0;
  virtual void remove(Entity entity) = 0;
  virtual std::size_t size() const = 0;
  virtual std::span<const Entity> entities() const = 0;
};

template <typename Component>
class ComponentStorage final : public ComponentStorageBase {
 public:
  template <typename... Args>
  Component& emplace(Entity entity, Args&&... args) {
    if (entity.index >= sparse_.size()) sparse_.resize(entity.index + 1, kAbsent);
    std::uint32_t& slot = sparse_[entity.index];
    if (slot != kAbsent) {
      // Same index: either this entity already has the component, or a stale owner left it
      // (the registry removes components on destroy, so this only replaces our own value).
      dense_[slot] = entity;
      components_[slot] = Component{std::forward<Args>(args)...};
      return components_[slot];
    }
    slot = static_cast<std::uint32_t>(dense_.size());
    dense_.push_back(entity);
    components_.push_back(Component{std::forward<Args>(args)...});
    return components_.back();
  }

  bool contains(Entity entity) const override {
    if (entity.index >= sparse_.size()) return false;
    const std::uint32_t slot = sparse_[entity.index];
    return slot != kAbsent && dense_[slot].generation == entity.generation;
  }

  Component* try_get(Entity entity) {
    return contains(entity) ? &components_[sparse_[entity.index]] : nullptr;
  }
  const Component* try_get(Entity entity) const {
    return contains(entity) ? &components_[sparse_[entity.index]] : nullptr;
  }

  void remove(Entity entity) override {
    if (!contains(entity)) return;
    const std::uint32_t slot = sparse_[entity.index];
    const std::uint32_t last = static_cast<std::uint32_t>(dense_.size() - 1);
    if (slot != last) {
      dense_[slot] = dense_[last];
      components_[slot] = std::move(components_[last]);
      sparse_[dense_[slot].index] = slot;
    }
    dense_.pop_back();
    components_.pop_back();
    sparse_[entity.index] = kAbsent;
  }

  std::size_t size() const override { return dense_.size(); }
  std::span<const Entity> entities() const override { return dense_; }
  std::span<Component> components() { return components_; }
  std::span<const Component> components() const { return components_; }

 private:
  static constexpr std::uint32_t kAbsent = 0xFFFFFFFFu;
  std::vector<std::uint32_t> sparse_;
  std::vector<Entity> dense_;
  std::vector<Component> components_;
};

}  // namespace skitter::core
