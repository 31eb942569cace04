skitter_add_module(core
  SOURCES
    src/fixed_step_clock.cpp
    src/math.cpp
    src/registry.cpp
    src/state_hash.cpp
    src/system_schedule.cpp
  DEPENDS glm::glm)
