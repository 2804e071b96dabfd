# One test file per core/edit source file; a binary of its own (links no Vulkan, no window).
add_executable(edit_tests
  test_changed_ranges.cpp
  test_face_document.cpp
  test_mirror.cpp
  test_edit_history.cpp
  test_selection.cpp
  test_view_math.cpp
  test_point_drag.cpp
  test_edit_script.cpp
  test_script_runner.cpp
  test_soft_selection.cpp
)
target_link_libraries(edit_tests PRIVATE mimicface_edit Catch2::Catch2WithMain)
# The committed generic face (assets/generic_face.zsm + .zcm).
target_compile_definitions(edit_tests PRIVATE MIMICFACE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
catch_discover_tests(edit_tests TEST_PREFIX "edit: ")
