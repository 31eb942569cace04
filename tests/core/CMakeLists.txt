skitter_add_test(skitter_core_tests
  SOURCES
    component_storage_test.cpp
    entity_test.cpp
    fixed_step_clock_test.cpp
    math_test.cpp
    registry_test.cpp
    state_hash_test.cpp
    system_schedule_test.cpp
    view_test.cpp
  DEPENDS skitter::core)
