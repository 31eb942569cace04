# add_subdirectory(sim) once the subcommands exist
