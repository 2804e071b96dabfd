include(Catch)
add_subdirectory(core)
add_subdirectory(engine)
add_subdirectory(ui)
add_subdirectory(interop)  # STEP/IGES read back by OpenCASCADE; skipped when OCCT is absent
add_subdirectory(architecture)  # the include order of the layers
