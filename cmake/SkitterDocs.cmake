# The API reference: `cmake --build build --target docs` runs Doxygen over every module's public
# headers into <build>/docs/html. Without doxygen the target only says so and succeeds.

function(skitter_add_docs)
  # A parent project may have a docs target of its own.
  if(SKITTER_IS_TOP_LEVEL)
    set(target docs)
  else()
    set(target skitter_docs)
  endif()
  find_package(Doxygen QUIET)
  if(NOT DOXYGEN_FOUND)
    add_custom_target(${target}
      COMMAND ${CMAKE_COMMAND} -E echo
        "doxygen not found: install it (Debian: apt-get install doxygen) to build the API reference"
      VERBATIM)
    return()
  endif()

  get_property(modules GLOBAL PROPERTY SKITTER_MODULES)
  set(inputs "")
  set(strip "")
  foreach(module IN LISTS modules)
    get_target_property(include_dir skitter_${module} SKITTER_INCLUDE_DIR)
    string(APPEND inputs " \"${include_dir}\"")
    string(APPEND strip " \"${include_dir}\"")
  endforeach()
  get_filename_component(version_dir ${SKITTER_VERSION_HEADER} DIRECTORY)
  get_filename_component(version_dir ${version_dir} DIRECTORY)
  string(APPEND inputs " \"${SKITTER_VERSION_HEADER}\" \"${PROJECT_SOURCE_DIR}/README.md\"")
  string(APPEND strip " \"${version_dir}\"")
  set(SKITTER_DOXYGEN_INPUT "${inputs}")
  set(SKITTER_DOXYGEN_STRIP "${strip}")
  set(SKITTER_DOXYGEN_OUTPUT "${PROJECT_BINARY_DIR}/docs")
  set(SKITTER_DOXYGEN_MAINPAGE "${PROJECT_SOURCE_DIR}/README.md")
  configure_file(${SKITTER_PACKAGE_DIR}/Doxyfile.in ${PROJECT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(${target}
    COMMAND Doxygen::doxygen ${PROJECT_BINARY_DIR}/Doxyfile
    COMMAND ${CMAKE_COMMAND} -E echo "API reference: ${PROJECT_BINARY_DIR}/docs/html/index.html"
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    COMMENT "Doxygen: API reference"
    VERBATIM)
endfunction()
