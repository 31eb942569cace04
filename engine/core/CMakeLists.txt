# The worker pool's threads.
find_package(Threads REQUIRED)

skitter_add_module(core
  SOURCES
    src/atomic_file.cpp
    src/fixed_step_clock.cpp
    src/math.cpp
    src/quote.cpp
    src/registry.cpp
    src/state_hash.cpp
    src/system_schedule.cpp
    src/worker_pool.cpp
  HEADERS
    include/skitter/core.hpp
    include/skitter/core/atomic_file.hpp
    include/skitter/core/component_storage.hpp
    include/skitter/core/entity.hpp
    include/skitter/core/error.hpp
    include/skitter/core/fixed_step_clock.hpp
    include/skitter/core/math.hpp
    include/skitter/core/quote.hpp
    include/skitter/core/registry.hpp
    include/skitter/core/split_mix64.hpp
    include/skitter/core/state_hash.hpp
    include/skitter/core/system_schedule.hpp
    include/skitter/core/view.hpp
    include/skitter/core/worker_pool.hpp
  PACKAGES glm Threads
  DEPENDS glm::glm
  PRIVATE_DEPENDS Threads::Threads)
