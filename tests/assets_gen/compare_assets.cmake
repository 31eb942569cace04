# Regenerates the spider assets into the build tree and checks they are byte-identical to the
# committed ones. Arguments: -DGENERATOR=... -DSOURCE_ASSETS=... -DOUT_DIR=...
file(MAKE_DIRECTORY "${OUT_DIR}")
set(stale "")
foreach(legs 4 6 8)
  set(name "spider_${legs}legs.glb")
  execute_process(COMMAND "${GENERATOR}" --legs ${legs} --out "${OUT_DIR}/${name}"
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "skitter-spider-gen --legs ${legs} failed (${rc})")
  endif()
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${OUT_DIR}/${name}"
                          "${SOURCE_ASSETS}/${name}" RESULT_VARIABLE differ)
  if(NOT differ EQUAL 0)
    list(APPEND stale "${name}")
  endif()
endforeach()
if(stale)
  message(FATAL_ERROR "The committed assets ${stale} differ from what skitter-spider-gen writes now "
                      "(fresh copies are in ${OUT_DIR}). If the change is intended, refresh them "
                      "with cmake/regenerate-assets.sh and commit assets/*.glb.")
endif()
message(STATUS "assets/spider_{4,6,8}legs.glb are up to date")
