# cmake -DSKITTER_BUILD_DIR=... -DWORK_DIR=... -DBUILD_TYPE=... -P run_installed_tools.cmake
#
# Installs the build into WORK_DIR/stage (wiped first) and runs the installed tools from there:
# skitter-sim walk, skitter-view on an installed spider, and the game headless with no --assets
# and no SKITTER_ASSETS, so it must find the glbs the install put under share/.

cmake_minimum_required(VERSION 3.25)

include(${CMAKE_CURRENT_LIST_DIR}/script_helpers.cmake)

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(stage "${WORK_DIR}/stage")
install_build("${stage}")

foreach(path bin/skitter bin/skitter-sim bin/skitter-view share/skitter/assets/spider_4legs.glb
    share/skitter/assets/spider_6legs.glb share/skitter/assets/spider_8legs.glb)
  if(NOT EXISTS "${stage}/${path}")
    message(FATAL_ERROR "the install lacks ${path}")
  endif()
endforeach()

run("${stage}/bin/skitter-sim" walk --legs 4 --terrain flat --path line --seconds 2 --hz 50
    --seed 1 --json)
if(NOT run_output MATCHES "\"nan\": *false")
  message(FATAL_ERROR "installed skitter-sim walk printed no sane result:\n${run_output}")
endif()

run("${stage}/bin/skitter-view" "${stage}/share/skitter/assets/spider_6legs.glb" --size 64x64
    --out "${WORK_DIR}/spider.png")
if(NOT EXISTS "${WORK_DIR}/spider.png")
  message(FATAL_ERROR "installed skitter-view wrote no spider.png:\n${run_output}")
endif()

run("${CMAKE_COMMAND}" -E env --unset=SKITTER_ASSETS
    "${stage}/bin/skitter" --headless --frames 2 --size 64x48 --out-dir "${WORK_DIR}/frames")
foreach(frame frame_0000.png frame_0001.png)
  if(NOT EXISTS "${WORK_DIR}/frames/${frame}")
    message(FATAL_ERROR "the installed game wrote no ${frame}:\n${run_output}")
  endif()
endforeach()
message(STATUS "installed skitter, skitter-sim and skitter-view run from ${stage}")
