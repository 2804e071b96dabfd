# Engine tests run on the Vulkan device the machine has (Mesa lavapipe in CI) with validation
# layers on; any validation error fails the test.
add_executable(engine_tests
  gpu_test_context.cpp
  parity.cpp
  sheet_model.cpp
  test_buffer.cpp
  test_camera.cpp
  test_compute_evaluator.cpp
  test_context.cpp
  test_device_selection.cpp
  test_headless_render.cpp
  test_memory.cpp
  test_morph_blender.cpp
  test_offscreen_target.cpp
  test_surface_renderer.cpp
)
target_include_directories(engine_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(engine_tests PRIVATE mimicface_engine Catch2::Catch2WithMain)
catch_discover_tests(engine_tests PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")
