# cmake -DCONSUMER_DIR=<tests/package/find_modules> -DWORK_DIR=... -DSKITTER_SOURCE_DIR=...
#       -DSKITTER_BUILD_DIR=... -DGENERATOR=... -DMAKE_PROGRAM=... -P check_find_modules.cmake
#
# What find_package(skitter) loads. Against the real build tree: everything, with skitter::engine.
# Against a copy with a fake module "fakerender" whose dependency does not exist (standing in for a
# renderer on a machine without its libraries): asking for other modules never looks for it, the
# default skips it, and asking for it fails with a message naming the package.

cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${WORK_DIR}")
set(real_package "${SKITTER_BUILD_DIR}/lib/cmake/skitter")
set(fake_package "${WORK_DIR}/package")
file(COPY "${real_package}/" DESTINATION "${fake_package}")

set(SKITTER_MODULE fakerender)
set(SKITTER_MODULE_NEEDS core)
set(SKITTER_MODULE_PACKAGES " [==[SkitterPackageThatDoesNotExist 1.0]==]")
configure_file("${SKITTER_SOURCE_DIR}/cmake/skitter-module.cmake.in"
  "${fake_package}/skitter-fakerender-module.cmake" @ONLY)
file(WRITE "${fake_package}/skitter-fakerender-targets.cmake"
  "add_library(skitter::fakerender INTERFACE IMPORTED)\n")
file(APPEND "${fake_package}/skitter-modules.cmake"
  "list(INSERT _skitter_all_modules 1 fakerender)\n"
  "set(_skitter_needs_fakerender core)\n"
  "list(APPEND _skitter_needs_engine fakerender)\n")

# check(<name> <package dir> <case> <expect success> <lines the report must have>...
#       [NOT <lines it must not have>...])
function(check name package case succeed)
  cmake_parse_arguments(ARG "" "" "HAS;LACKS;OUTPUT" ${ARGN})
  set(build "${WORK_DIR}/${name}")
  set(arguments -S "${CONSUMER_DIR}" -B "${build}" -G "${GENERATOR}" "-Dskitter_DIR=${package}"
    "-DCASE=${case}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
  if(MAKE_PROGRAM)
    list(APPEND arguments "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
  endif()
  execute_process(COMMAND "${CMAKE_COMMAND}" ${arguments}
    RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(succeed AND NOT result EQUAL 0)
    message(FATAL_ERROR "${name}: configure failed:\n${output}")
  elseif(NOT succeed AND result EQUAL 0)
    message(FATAL_ERROR "${name}: configure succeeded but should have failed:\n${output}")
  endif()
  # CMake wraps long messages: compare with runs of white space as one space.
  string(REGEX REPLACE "[ \t\r\n]+" " " flat_output "${output}")
  foreach(text IN LISTS ARG_OUTPUT)
    string(FIND "${flat_output}" "${text}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${name}: the output lacks '${text}':\n${output}")
    endif()
  endforeach()
  if(NOT succeed)
    return()
  endif()
  file(READ "${build}/report.txt" report)
  foreach(line IN LISTS ARG_HAS)
    string(FIND "${report}" "${line}\n" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${name}: the report lacks '${line}':\n${report}")
    endif()
  endforeach()
  foreach(line IN LISTS ARG_LACKS)
    string(FIND "${report}" "${line}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${name}: the report has '${line}':\n${report}")
    endif()
  endforeach()
  message(STATUS "${name}: ok")
endfunction()

check(real_default "${real_package}" default TRUE
  HAS "target core" "target physics" "target anim" "target engine" "found engine"
      "engine links skitter::core skitter::physics skitter::anim skitter::assets skitter::render skitter::model skitter::rig skitter::video")
check(real_walking "${real_package}" walking TRUE
  HAS "target core" "target physics" "target anim" "found anim" "found physics"
  LACKS "target engine")
check(fake_walking "${fake_package}" walking TRUE
  HAS "target core" "target physics" "target anim"
  LACKS "fakerender" "looked for the missing package" "target engine")
check(fake_default "${fake_package}" default TRUE
  HAS "target core" "target physics" "target anim" "modules core physics anim assets render model rig video"
  LACKS "target fakerender" "found fakerender" "target engine" "found engine"
  OUTPUT "skipping skitter::fakerender: it needs the package SkitterPackageThatDoesNotExist 1.0"
         "skipping skitter::engine: it needs skitter::fakerender")
check(fake_optional "${fake_package}" optional TRUE
  HAS "target core" "found core" LACKS "target fakerender" "found fakerender" "target anim")
check(fake_missing "${fake_package}" missing FALSE
  OUTPUT "skitter component fakerender could not be loaded: it needs the package SkitterPackageThatDoesNotExist 1.0")
check(real_unknown "${real_package}" unknown FALSE OUTPUT "nosuchmodule")
check(real_incompatible "${real_package}" incompatible FALSE OUTPUT "99.0")
