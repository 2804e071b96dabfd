# One test file per core/detect source file; the dev-set evaluation reads ../shared/data/faces-dev.
set(MIMICFACE_FACES_DEV_DIR "${PROJECT_SOURCE_DIR}/../shared/data/faces-dev" CACHE PATH
    "faces-dev photo set (annotations.csv) for the detection evaluation test; skipped when absent")

add_executable(detect_tests
  synthetic_face.cpp
  test_colour.cpp
  test_skin.cpp
  test_skin_model.cpp
  test_regions.cpp
  test_eyes.cpp
  test_face_check.cpp
  test_window_cascade.cpp
  test_eye_scan.cpp
  test_run_components.cpp
  test_area_resize.cpp
  test_face_box.cpp
  test_ranking.cpp
  test_detector.cpp
  test_image_io.cpp
  test_matching.cpp
  test_evaluation.cpp
  test_haar_baseline.cpp
  test_dev_set.cpp
)
target_link_libraries(detect_tests PRIVATE mimicface_detect Catch2::Catch2WithMain)
set(MIMICFACE_FACES_EXTRA_DIR "${PROJECT_BINARY_DIR}/faces-extra" CACHE PATH
    "faces-extra photo set (scripts/fetch-faces-extra) for the second evaluation test; skipped when absent")
target_compile_definitions(detect_tests PRIVATE MIMICFACE_FACES_DEV_DIR="${MIMICFACE_FACES_DEV_DIR}"
                                                MIMICFACE_FACES_EXTRA_DIR="${MIMICFACE_FACES_EXTRA_DIR}")
# The dev-set test exits with 77 when the photos are absent; ctest then reports it as skipped.
catch_discover_tests(detect_tests TEST_PREFIX "detect: " PROPERTIES SKIP_RETURN_CODE 77)
