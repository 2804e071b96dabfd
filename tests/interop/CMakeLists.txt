# Reads the CAD export (STEP, IGES) back with OpenCASCADE, an independent kernel. OCCT is
# a test dependency only: the product does not link it. scripts/setup installs it
# (libocct-data-exchange-dev, libocct-modeling-algorithms-dev); without it this binary is skipped.
find_package(OpenCASCADE QUIET)
if(NOT OpenCASCADE_FOUND)
  message(STATUS "OpenCASCADE not found: interop_tests (STEP/IGES read-back) will not be built")
  return()
endif()

add_executable(interop_tests occt_readback.cpp readback_checks.cpp test_step_readback.cpp test_iges_readback.cpp)
target_include_directories(interop_tests PRIVATE ${PROJECT_SOURCE_DIR})
# SYSTEM: OCCT's headers are not held to this project's warnings-as-errors.
target_include_directories(interop_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(interop_tests PRIVATE mimicface_io Catch2::Catch2WithMain
                      TKSTEP TKIGES TKXSBase TKMesh TKTopAlgo TKBRep TKGeomBase TKG3d TKMath TKernel)
target_compile_definitions(interop_tests PRIVATE MIMICFACE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
catch_discover_tests(interop_tests)
