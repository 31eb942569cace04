skitter_add_test(skitter_frame_output_tests SOURCES frame_output_test.cpp
  DEPENDS skitter_frame_output)
# Replaces the global operator new to count allocations, so it needs a binary of its own.
skitter_add_test(skitter_frame_output_no_allocation_tests SOURCES frame_output_no_allocation_test.cpp
  DEPENDS skitter_frame_output)
