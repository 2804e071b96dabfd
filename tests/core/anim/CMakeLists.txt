# core/anim: a binary of its own (links no Vulkan, no window).
add_executable(anim_tests
  test_track.cpp
  test_timeline.cpp
  test_playback.cpp
  test_presets.cpp
  test_capture.cpp
  test_livelink_csv.cpp
  test_expression_session.cpp
)
target_include_directories(anim_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(anim_tests PRIVATE mimicface_anim Catch2::Catch2WithMain)
# The committed assets: the generic face, the presets, the Live Link sample (assets/samples).
target_compile_definitions(anim_tests PRIVATE MIMICFACE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
                                             MIMICFACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(anim_tests TEST_PREFIX "anim: ")

# The glTF export (core/anim/gltf_export), read back with tinygltf.
find_package(TinyGLTF REQUIRED)
add_executable(gltf_tests test_gltf_export.cpp)
target_include_directories(gltf_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(gltf_tests PRIVATE mimicface_gltf TinyGLTF::TinyGLTF Catch2::Catch2WithMain)
target_compile_definitions(gltf_tests PRIVATE MIMICFACE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
catch_discover_tests(gltf_tests TEST_PREFIX "gltf: ")
