skitter_add_test(skitter_core_tests
  SOURCES
    atomic_file_test.cpp
    component_storage_test.cpp
    entity_test.cpp
    fixed_step_clock_test.cpp
    math_test.cpp
    quote_test.cpp
    registry_test.cpp
    split_mix64_test.cpp
    state_hash_test.cpp
    system_schedule_test.cpp
    view_test.cpp
    worker_pool_test.cpp
  DEPENDS skitter::core)

# Replaces the global operator new to count allocations, so it needs a binary of its own.
skitter_add_test(skitter_core_no_allocation_tests
  SOURCES worker_pool_no_allocation_test.cpp DEPENDS skitter::core)
