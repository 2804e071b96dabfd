# core/detect: the chapter-4 skin-colour face detector and its evaluation (the only part of core
# that links OpenCV).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs objdetect)

add_library(mimicface_detect STATIC
  colour.cpp
  skin.cpp
  skin_model.cpp
  regions.cpp
  eyes.cpp
  face_check.cpp
  window_cascade.cpp
  eye_scan.cpp
  run_components.cpp
  area_resize.cpp
  face_box.cpp
  ranking.cpp
  detector.cpp
  image_io.cpp
  matching.cpp
  evaluation.cpp
  haar_baseline.cpp
)
target_include_directories(mimicface_detect PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(mimicface_detect SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(mimicface_detect PUBLIC mimicface_util ${OpenCV_LIBS})
