# Shared by the package test scripts (run with cmake -P); they set WORK_DIR, SKITTER_BUILD_DIR
# and BUILD_TYPE.

# run(<command> <args>...): runs it in WORK_DIR and leaves its output in run_output; on failure
# stops the script with the command line and its output.
function(run)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${WORK_DIR}"
    RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "failed (${result}): ${command}\n${output}")
  endif()
  set(run_output "${output}" PARENT_SCOPE)
endfunction()

# install_build(<prefix>): cmake --install of the Skitter build into <prefix>.
function(install_build prefix)
  set(install_arguments "")
  if(BUILD_TYPE)
    set(install_arguments --config "${BUILD_TYPE}")
  endif()
  run("${CMAKE_COMMAND}" --install "${SKITTER_BUILD_DIR}" --prefix "${prefix}" ${install_arguments})
endfunction()
