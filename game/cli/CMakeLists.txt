# The command-line conventions every tool shares: the argument parser, the exit codes, the limits
# on common arguments and reporting a failed stdout.
add_library(skitter_cli STATIC src/args.cpp src/tool.cpp)
add_library(skitter::cli ALIAS skitter_cli)
target_include_directories(skitter_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(skitter_cli PUBLIC cxx_std_20)
# Echoed input is quoted by core::quoted_excerpt, as in the engine's own messages.
target_link_libraries(skitter_cli PUBLIC skitter::core)
skitter_set_warnings(skitter_cli)
