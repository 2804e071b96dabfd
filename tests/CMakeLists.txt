include(Catch)
add_subdirectory(core)
add_subdirectory(ui)
