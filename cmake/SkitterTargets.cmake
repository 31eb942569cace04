# Shared settings for every Skitter target, so each CMakeLists.txt stays a plain source list.

include(GNUInstallDirs)

# Warnings are errors only in the top-level build: a consumer's newer compiler must not break it.
function(skitter_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # GCC 12 at -O3 reports -Wrestrict on `"literal" + std::string` inside libstdc++ (GCC bug
  # 105329, fixed in 13): a false positive that would break the -Werror build.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(SKITTER_IS_TOP_LEVEL AND SKITTER_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
option(SKITTER_WARNINGS_AS_ERRORS "Treat warnings as errors in the Skitter build" ON)

# skitter_add_module(<name> SOURCES ... HEADERS ... [DEPENDS ...] [PRIVATE_DEPENDS ...]
#                    [PACKAGES <find_package arguments> ...])
#
# Library skitter_<name>, alias skitter::<name>, public headers in engine/<name>/include.
#   HEADERS          the public headers, relative to the module's folder like SOURCES
#                    (include/skitter/<name>/<concept>.hpp and the umbrella include/skitter/<name>.hpp).
#                    They are installed, checked to compile on their own, and read by Doxygen.
#   DEPENDS          linked PUBLIC (skitter::<other> modules and third-party targets).
#   PRIVATE_DEPENDS  linked PRIVATE (a static library still needs them at the consumer's link).
#   PACKAGES         what the installed package must find before it can define this module's
#                    target: one element per find_package call, e.g. PACKAGES glm "glfw3 3.3".
#                    Only this module's fragment looks for them, so a consumer that does not use
#                    the module never needs them. The build itself finds packages as usual
#                    (find_package in the module's CMakeLists.txt before this call).
# The module is installed and exported by skitter_export_package() (cmake/SkitterPackage.cmake).
function(skitter_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;HEADERS;DEPENDS;PRIVATE_DEPENDS;PACKAGES" ${ARGN})
  add_library(skitter_${name} ${ARG_SOURCES})
  add_library(skitter::${name} ALIAS skitter_${name})
  set_target_properties(skitter_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME skitter_${name})
  if(ARG_HEADERS)
    target_sources(skitter_${name} PUBLIC
      FILE_SET HEADERS BASE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include FILES ${ARG_HEADERS})
    set(headers "")
    foreach(header IN LISTS ARG_HEADERS)
      cmake_path(ABSOLUTE_PATH header BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE)
      list(APPEND headers ${header})
    endforeach()
  else()
    message(AUTHOR_WARNING "skitter_add_module(${name}): no HEADERS listed; the whole include/ "
      "folder is installed and no header is checked to compile on its own")
    target_include_directories(skitter_${name} PUBLIC
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    set(headers "")
  endif()
  target_compile_features(skitter_${name} PUBLIC cxx_std_20)
  target_link_libraries(skitter_${name} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  skitter_set_warnings(skitter_${name})
  set_target_properties(skitter_${name} PROPERTIES
    SKITTER_HEADERS "${headers}"
    SKITTER_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/include"
    SKITTER_PACKAGES "${ARG_PACKAGES}")
  set_property(GLOBAL APPEND PROPERTY SKITTER_MODULES ${name})
endfunction()

# skitter_module_packages(<name> <find_package arguments> ...): more PACKAGES for a module, for a
# dependency its CMakeLists.txt decides on after skitter_add_module.
function(skitter_module_packages name)
  set_property(TARGET skitter_${name} APPEND PROPERTY SKITTER_PACKAGES ${ARGN})
endfunction()

# skitter_module_internal_targets(<name> <target> ...): in-tree helper libraries (e.g. embedded
# shaders, a vendored library's implementation) that skitter_<name> links. A static library's
# consumers link them too, so they are installed and exported with the module.
function(skitter_module_internal_targets name)
  set_property(TARGET skitter_${name} APPEND PROPERTY SKITTER_INTERNAL_TARGETS ${ARGN})
endfunction()

# The GoogleTest suites that exercise threads: those whose names contain Threads or WorkerPool
# (WorkerPool, CrowdThreads, ...), in any test executable. Their tests get the ctest label
# `threads`, which `cmake/dev.sh tsan` runs under ThreadSanitizer (`ctest -L threads`), and a
# timeout of their own so that a deadlock fails instead of hanging.
set(SKITTER_THREADS_TEST_FILTER "*Threads*.*:*WorkerPool*.*")

# skitter_add_test(<name> SOURCES ... DEPENDS ...): one GoogleTest executable, its tests registered
# with ctest one by one (the threads suites labelled `threads`, see above).
function(skitter_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    SKITTER_SHARED_DIR="${SKITTER_SHARED_DIR}" SKITTER_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  skitter_set_warnings(${name})
  # Every test is labelled with its executable, so a job can pick whole test programs (ctest -L).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${SKITTER_THREADS_TEST_FILTER}"
    PROPERTIES LABELS ${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${SKITTER_THREADS_TEST_FILTER}"
    PROPERTIES LABELS "threads;${name}" TIMEOUT 120)
endfunction()
