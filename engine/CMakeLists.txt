add_subdirectory(core)
add_subdirectory(physics)
add_subdirectory(anim)
add_subdirectory(render)
