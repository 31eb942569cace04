#pragma once
// Destruction callbacks run in reverse order of registration: whatever was created last (and may
// depend on what came before) is freed first.

#include <functional>
#include <utility>
#include <vector>

namespace skitter::render::detail {

class DeletionQueue {
 public:
  void push(std::function<void()> destroy) { entries_.push_back(std::move(destroy)); }
  void flush() {
    while (!entries_.empty()) {
      auto destroy = std::move(entries_.back());
      entries_.pop_back();
      destroy();
    }
  }
  ~DeletionQueue() { flush(); }

 private:
  std::vector<std::function<void()>> entries_;
};

}  // namespace skitter::render::detail
