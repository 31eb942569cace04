# Shared settings for every Skitter target, so each CMakeLists.txt stays a plain source list.

# Warnings are errors only in the top-level build: a consumer's newer compiler must not break it.
function(skitter_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(SKITTER_IS_TOP_LEVEL AND SKITTER_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
option(SKITTER_WARNINGS_AS_ERRORS "Treat warnings as errors in the Skitter build" ON)

# skitter_add_module(<name> SOURCES ... [DEPENDS ...]): library skitter_<name>, alias skitter::<name>,
# public headers in engine/<name>/include.
function(skitter_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(skitter_${name} ${ARG_SOURCES})
  add_library(skitter::${name} ALIAS skitter_${name})
  set_target_properties(skitter_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME skitter_${name})
  target_include_directories(skitter_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_compile_features(skitter_${name} PUBLIC cxx_std_20)
  target_link_libraries(skitter_${name} PUBLIC ${ARG_DEPENDS})
  skitter_set_warnings(skitter_${name})
endfunction()

# skitter_add_test(<name> SOURCES ... DEPENDS ...): one GoogleTest executable, its tests registered
# with ctest one by one.
function(skitter_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    SKITTER_SHARED_DIR="${SKITTER_SHARED_DIR}" SKITTER_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  skitter_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
