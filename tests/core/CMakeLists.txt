# One test file per core source file; one binary for the NURBS core (links no Vulkan).
add_executable(core_tests
  nurbs/test_knots.cpp
  nurbs/test_basis.cpp
  nurbs/test_curve.cpp
  nurbs/test_surface.cpp
  nurbs/test_knot_ops.cpp
  nurbs/test_degree_elevation.cpp
  nurbs/test_compatible.cpp
  nurbs/test_grid_eval.cpp
  nurbs/test_banded_solver.cpp
  nurbs/test_interpolate.cpp
  io/test_atomic_file.cpp
  io/test_point_list.cpp
  io/test_zcm_writer.cpp
)
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(core_tests PRIVATE mimicface_core Catch2::Catch2WithMain)
catch_discover_tests(core_tests)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/detect/CMakeLists.txt)
  add_subdirectory(detect)
endif()
