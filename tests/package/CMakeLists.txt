# Tests of Skitter as a package: every public header compiles on its own, the header lists are
# complete, and a small consumer project (the README's example) configures, builds and runs
# against the build tree, an install and add_subdirectory.

get_property(skitter_modules GLOBAL PROPERTY SKITTER_MODULES)

# --- Each public header alone -------------------------------------------------------------------
# One generated .cpp per header, from the modules' HEADERS lists; each includes its header twice
# (the second time checks the include guard). They build with the rest, warnings as errors.
set(manifest "# Generated: each module's include folder and listed public headers.\n")
string(APPEND manifest "set(modules ${skitter_modules})\n")
foreach(module IN LISTS skitter_modules)
  get_target_property(include_dir skitter_${module} SKITTER_INCLUDE_DIR)
  get_target_property(headers skitter_${module} SKITTER_HEADERS)
  string(APPEND manifest "set(include_dir_${module} \"${include_dir}\")\n")
  string(APPEND manifest "set(headers_${module} \"${headers}\")\n")
  if(module STREQUAL "core")
    list(APPEND headers ${SKITTER_VERSION_HEADER})
  endif()
  if(NOT headers)
    continue()
  endif()
  set(check_sources "")
  foreach(header IN LISTS headers)
    if(header STREQUAL SKITTER_VERSION_HEADER)
      set(include_path skitter/version.hpp)
    else()
      cmake_path(RELATIVE_PATH header BASE_DIRECTORY ${include_dir} OUTPUT_VARIABLE include_path)
    endif()
    string(REGEX REPLACE "[/.]" "_" stem "${include_path}")
    set(source ${CMAKE_CURRENT_BINARY_DIR}/header_check/${module}/${stem}.cpp)
    file(CONFIGURE OUTPUT ${source} CONTENT
      "// Generated: <${include_path}> must compile on its own.\n#include <${include_path}>\n#include <${include_path}>\n"
      @ONLY)
    list(APPEND check_sources ${source})
  endforeach()
  add_library(skitter_header_check_${module} OBJECT ${check_sources})
  target_link_libraries(skitter_header_check_${module} PRIVATE skitter::${module})
  skitter_set_warnings(skitter_header_check_${module})
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/headers_manifest.cmake CONTENT "${manifest}" @ONLY)

# Every header in an include folder is listed (an unlisted one would not be installed), and each
# module's umbrella header includes all the others.
add_test(NAME skitter.package.headers_listed
  COMMAND ${CMAKE_COMMAND} -DMANIFEST=${CMAKE_CURRENT_BINARY_DIR}/headers_manifest.cmake
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_headers.cmake)

# --- The consumer project -----------------------------------------------------------------------
set(consumer_arguments
  -DSKITTER_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DSKITTER_BUILD_DIR=${PROJECT_BINARY_DIR}
  -DGENERATOR=${CMAKE_GENERATOR}
  -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DBUILD_TYPE=$<CONFIG>
  -DSKITTER_VERSION=${PROJECT_VERSION})
set(consumer_work ${CMAKE_CURRENT_BINARY_DIR}/work)

add_test(NAME skitter.package.consumer_build_tree
  COMMAND ${CMAKE_COMMAND} ${consumer_arguments} -DMODE=build-tree
          -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DWORK_DIR=${consumer_work}/build-tree
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
add_test(NAME skitter.package.consumer_install
  COMMAND ${CMAKE_COMMAND} ${consumer_arguments} -DMODE=install
          -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DWORK_DIR=${consumer_work}/install
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)

# add_subdirectory: configure only by default (it checks the options and targets a parent project
# sees); building it compiles the engine a second time, so that is opt-in.
option(SKITTER_TEST_SUBDIRECTORY_BUILD "Also build and run the add_subdirectory consumer test" OFF)
add_test(NAME skitter.package.consumer_add_subdirectory
  COMMAND ${CMAKE_COMMAND} ${consumer_arguments} -DMODE=add-subdirectory
          -DBUILD_CONSUMER=${SKITTER_TEST_SUBDIRECTORY_BUILD}
          -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/subdirectory
          -DWORK_DIR=${consumer_work}/add-subdirectory
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)

# find_package(skitter) itself: components, the default of every loadable module, and a module
# whose dependency is missing (a fake one added to a copy of the build tree's package files).
# (Its expectations name every module, so it runs only in a full build.)
if(SKITTER_HAVE_GRAPHICS)
add_test(NAME skitter.package.find_modules
  COMMAND ${CMAKE_COMMAND} ${consumer_arguments}
          -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/find_modules
          -DWORK_DIR=${consumer_work}/find-modules
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_find_modules.cmake)
set_tests_properties(skitter.package.find_modules PROPERTIES LABELS package TIMEOUT 300)
endif()

# The installed tools run from the install prefix, the game with the assets the install put there.
if(SKITTER_BUILD_TOOLS AND SKITTER_HAVE_GRAPHICS)
  add_test(NAME skitter.package.installed_tools
    COMMAND ${CMAKE_COMMAND} -DSKITTER_BUILD_DIR=${PROJECT_BINARY_DIR} -DBUILD_TYPE=$<CONFIG>
            -DWORK_DIR=${consumer_work}/installed-tools
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_installed_tools.cmake)
  set_tests_properties(skitter.package.installed_tools PROPERTIES LABELS package TIMEOUT 300)
endif()

# README.md shows exactly the consumer's files.
add_test(NAME skitter.package.readme_example
  COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
          -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme.cmake)

set_tests_properties(skitter.package.consumer_build_tree skitter.package.consumer_install
  skitter.package.consumer_add_subdirectory
  PROPERTIES LABELS package TIMEOUT 300)

# --- The README's "Draw a glTF model" example ----------------------------------------------------
# Built and run against the build tree and an install like the consumer above: it draws Fox (a
# model by other tools) offscreen under validation, and skitter-frame-check looks at the frame.png
# it writes; bad arguments, a file that cannot be loaded and no Vulkan driver must each fail.
if(SKITTER_HAVE_GRAPHICS)
  add_executable(skitter-frame-check frame_check.cpp)
  target_link_libraries(skitter-frame-check PRIVATE skitter::render)
  skitter_set_warnings(skitter-frame-check)
  set(draw_model_arguments ${consumer_arguments} -DEXAMPLE=draw_model
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/draw_model
    -DMODEL_FILE=${SKITTER_SHARED_DIR}/testdata/models/Fox.glb
    -DFRAME_CHECK=$<TARGET_FILE:skitter-frame-check>)
  add_test(NAME skitter.package.draw_model_build_tree
    COMMAND ${CMAKE_COMMAND} ${draw_model_arguments} -DMODE=build-tree
            -DWORK_DIR=${consumer_work}/draw-model-build-tree
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  add_test(NAME skitter.package.draw_model_install
    COMMAND ${CMAKE_COMMAND} ${draw_model_arguments} -DMODE=install
            -DWORK_DIR=${consumer_work}/draw-model-install
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  set_tests_properties(skitter.package.draw_model_build_tree skitter.package.draw_model_install
    PROPERTIES LABELS package TIMEOUT 300)
  add_test(NAME skitter.package.readme_draw_model
    COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
            -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/draw_model "-DSECTION=### Draw a glTF model"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme.cmake)
endif()
