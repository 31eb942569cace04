# cmake -DMODE=build-tree|install|add-subdirectory -DCONSUMER_DIR=... -DWORK_DIR=...
#       -DSKITTER_SOURCE_DIR=... -DSKITTER_BUILD_DIR=... -DGENERATOR=... -DMAKE_PROGRAM=...
#       -DCXX_COMPILER=... -DBUILD_TYPE=... -DSKITTER_VERSION=... [-DBUILD_CONSUMER=ON|OFF]
#       [-DEXAMPLE=spider_walk|draw_model -DMODEL_FILE=... -DFRAME_CHECK=...]
#       -P run_consumer.cmake
#
# Configures, builds and runs a consumer project against Skitter, with the generator and compiler
# of the Skitter build, in WORK_DIR (wiped first). EXAMPLE names the program the project builds
# and how its run is checked: spider_walk (the default, the walking example) or draw_model (the
# README's "Draw a glTF model": it draws MODEL_FILE, and FRAME_CHECK checks the frame it writes).
#   build-tree        find_package through the build tree's export() files
#   install           cmake --install into WORK_DIR/stage first, checks the installed files, then
#                     find_package from there
#   add-subdirectory  the consumer adds Skitter's source tree itself

cmake_minimum_required(VERSION 3.25)

include(${CMAKE_CURRENT_LIST_DIR}/script_helpers.cmake)
if(NOT EXAMPLE)
  set(EXAMPLE spider_walk)
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(build "${WORK_DIR}/build")
set(configure_arguments -S "${CONSUMER_DIR}" -B "${build}" -G "${GENERATOR}"
  "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
  # Only the package named here may be found, never one registered or installed elsewhere.
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
if(MAKE_PROGRAM)
  list(APPEND configure_arguments "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()

if(MODE STREQUAL "build-tree")
  list(APPEND configure_arguments "-Dskitter_DIR=${SKITTER_BUILD_DIR}/lib/cmake/skitter")
elseif(MODE STREQUAL "install")
  set(stage "${WORK_DIR}/stage")
  install_build("${stage}")

  # The layout the issue asks for.
  set(package_dir "${stage}/lib/cmake/skitter")
  foreach(path
      include/skitter/version.hpp include/skitter/core.hpp include/skitter/physics.hpp
      include/skitter/anim.hpp include/skitter/anim/spider.hpp include/skitter/physics/terrain.hpp
      lib/libskitter_core.a lib/libskitter_physics.a lib/libskitter_anim.a
      lib/cmake/skitter/skitterConfig.cmake lib/cmake/skitter/skitterConfigVersion.cmake)
    if(NOT EXISTS "${stage}/${path}")
      message(FATAL_ERROR "the install lacks ${path}")
    endif()
  endforeach()
  if(EXAMPLE STREQUAL "draw_model")
    set(model_files include/skitter/model.hpp include/skitter/model/model_view.hpp
      lib/libskitter_model.a lib/libskitter_render.a lib/libskitter_assets.a)
  else()
    set(model_files "")
  endif()
  foreach(path IN LISTS model_files)
    if(NOT EXISTS "${stage}/${path}")
      message(FATAL_ERROR "the install lacks ${path}")
    endif()
  endforeach()
  file(READ "${stage}/include/skitter/version.hpp" version_header)
  if(NOT version_header MATCHES "#define SKITTER_VERSION_STRING \"${SKITTER_VERSION}\"")
    message(FATAL_ERROR "installed version.hpp does not say ${SKITTER_VERSION}:\n${version_header}")
  endif()

  # What a consumer of only anim and physics reads must not mention the renderer's dependencies
  # (so it cannot need them), and no installed package file may point back into the build or
  # source tree.
  set(walking_files skitterConfig.cmake skitterConfigVersion.cmake skitter-modules.cmake)
  foreach(module core physics anim)
    file(GLOB module_files RELATIVE "${package_dir}" "${package_dir}/skitter-${module}-*.cmake")
    if(NOT module_files)
      message(FATAL_ERROR "no package files for skitter::${module} in ${package_dir}")
    endif()
    list(APPEND walking_files ${module_files})
  endforeach()
  foreach(file IN LISTS walking_files)
    file(READ "${package_dir}/${file}" text)
    string(TOLOWER "${text}" text)
    foreach(word vulkan glfw)
      string(FIND "${text}" "${word}" at)
      if(NOT at EQUAL -1)
        message(FATAL_ERROR "${package_dir}/${file} mentions ${word}")
      endif()
    endforeach()
  endforeach()
  file(GLOB package_files "${package_dir}/*.cmake")
  foreach(file IN LISTS package_files)
    file(READ "${file}" text)
    foreach(tree "${SKITTER_BUILD_DIR}" "${SKITTER_SOURCE_DIR}")
      string(FIND "${text}" "${tree}" at)
      if(NOT at EQUAL -1)
        message(FATAL_ERROR "${file} refers to ${tree}")
      endif()
    endforeach()
  endforeach()
  list(APPEND configure_arguments "-Dskitter_DIR=${package_dir}" "-DCMAKE_PREFIX_PATH=${stage}")
elseif(MODE STREQUAL "add-subdirectory")
  list(APPEND configure_arguments "-DSKITTER_SOURCE_DIR=${SKITTER_SOURCE_DIR}")
else()
  message(FATAL_ERROR "MODE must be build-tree, install or add-subdirectory, not '${MODE}'")
endif()

run("${CMAKE_COMMAND}" ${configure_arguments})
if(MODE STREQUAL "add-subdirectory" AND NOT BUILD_CONSUMER)
  message(STATUS "configured ${CONSUMER_DIR} with add_subdirectory (build skipped: "
    "SKITTER_TEST_SUBDIRECTORY_BUILD is OFF)")
  return()
endif()
set(build_arguments "")
if(BUILD_TYPE)
  set(build_arguments --config "${BUILD_TYPE}")
endif()
run("${CMAKE_COMMAND}" --build "${build}" ${build_arguments})

set(program "")
foreach(candidate "${build}/${EXAMPLE}" "${build}/${BUILD_TYPE}/${EXAMPLE}")
  if(EXISTS "${candidate}" AND NOT IS_DIRECTORY "${candidate}")
    set(program "${candidate}")
    break()
  endif()
endforeach()
if(NOT program)
  message(FATAL_ERROR "the consumer built no ${EXAMPLE} in ${build}")
endif()

if(EXAMPLE STREQUAL "draw_model")
  # run_expect(<exit code> <text stderr must contain> <command>...): a run that must fail.
  function(run_expect code text)
    execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${WORK_DIR}"
      RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
    string(REPLACE ";" " " command "${ARGN}")
    if(NOT result EQUAL code)
      message(FATAL_ERROR "${command}: exit ${result}, expected ${code}:\n${out}${err}")
    endif()
    string(FIND "${err}" "${text}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${command}: stderr does not say '${text}':\n${err}")
    endif()
    if(EXISTS "${WORK_DIR}/frame.png")
      message(FATAL_ERROR "${command} failed but wrote frame.png")
    endif()
  endfunction()
  run_expect(2 "usage: draw_model" "${program}")
  run_expect(2 "usage: draw_model" "${program}" a.gltf b.gltf)
  run_expect(3 "no-such-model.glb" "${program}" "${WORK_DIR}/no-such-model.glb")
  file(WRITE "${WORK_DIR}/broken.gltf" "{ not json")
  run_expect(3 "broken.gltf" "${program}" "${WORK_DIR}/broken.gltf")
  run_expect(4 "Vulkan" "${CMAKE_COMMAND}" -E env VK_DRIVER_FILES=/nonexistent/icd.json
    VK_ICD_FILENAMES=/nonexistent/icd.json "${program}" "${MODEL_FILE}")

  run("${program}" "${MODEL_FILE}" --validate)
  if(NOT run_output MATCHES "validation: 0 errors, 0 warnings\nwrote frame.png")
    message(FATAL_ERROR "unexpected output: ${run_output}")
  endif()
  # The frame: 640x480, the model in the middle, nothing cut off at the border.
  run("${FRAME_CHECK}" "${WORK_DIR}/frame.png" 640 480)
  message(STATUS "${program}: ${run_output}")
  return()
endif()

run("${program}")
message(STATUS "${program}: ${run_output}")

# Walking forward at the default 0.8 m/s for 5 s moves the target 4 m along +Z. The body follows
# through the planar dynamics (f = 0.5 Hz, zeta = 0.5, r = 1): for a ramp input the steady-state
# lag is v * (k1 - k3) = v * (zeta / (pi f) - r zeta / (2 pi f)) = 0.8 * 0.159 = 0.13 m, reached
# well within 5 s (decay time 1 / (zeta 2 pi f) = 0.64 s). So z is about 3.87; x stays 0 (no
# strafe, no turn) and the body rides about rest_height = 0.26 m above the ground.
if(NOT run_output MATCHES "body at x=(-?[0-9.]+) y=(-?[0-9.]+) z=(-?[0-9.]+), (-?[0-9.]+) m above the ground")
  message(FATAL_ERROR "unexpected output: ${run_output}")
endif()
set(x ${CMAKE_MATCH_1})
set(z ${CMAKE_MATCH_3})
set(clearance ${CMAKE_MATCH_4})
if(x LESS -0.1 OR x GREATER 0.1)
  message(FATAL_ERROR "the body drifted sideways to x = ${x} (expected about 0)")
endif()
if(z LESS 3.6 OR z GREATER 4.0)
  message(FATAL_ERROR "the body ended at z = ${z} (expected about 3.87)")
endif()
if(clearance LESS 0.15 OR clearance GREATER 0.40)
  message(FATAL_ERROR "the body is ${clearance} m above the ground (expected about 0.26)")
endif()
