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
  test_line_renderer.cpp
  test_memory.cpp
  test_morph_blender.cpp
  test_offscreen_target.cpp
  test_scene.cpp
  test_seams.cpp
  test_surface_renderer.cpp
)
target_include_directories(engine_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(engine_tests PRIVATE mimicface_engine mimicface_io Catch2::Catch2WithMain)
target_compile_definitions(engine_tests PRIVATE MIMICFACE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
catch_discover_tests(engine_tests PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")

# Expression playback on the GPU: the scene posed by its morph targets, GPU/CPU parity of expressed faces.
add_executable(anim_engine_tests gpu_test_context.cpp parity.cpp test_scene_playback.cpp test_expressed_parity.cpp)
target_include_directories(anim_engine_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(anim_engine_tests PRIVATE mimicface_engine mimicface_anim Catch2::Catch2WithMain)
target_compile_definitions(anim_engine_tests PRIVATE MIMICFACE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
catch_discover_tests(anim_engine_tests TEST_PREFIX "anim-engine: " PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")
