find_package(GTest REQUIRED)
include(GoogleTest)

# The shared test data (real glTF models, reference dynamics solutions) lives beside the checkout.
set(SKITTER_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder with test data")

add_subdirectory(core)
add_subdirectory(physics)
add_subdirectory(anim)
add_subdirectory(render)
if(SKITTER_BUILD_TOOLS)
  add_subdirectory(sim)
endif()
if(SKITTER_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
