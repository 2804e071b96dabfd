# core/anim: expression animation without Vulkan or a window: tracks and timelines, playback
# state, presets, capture-as-expression, the Live Link Face CSV importer that fills a timeline,
# and the editor's expression session over them.
add_library(mimicface_anim STATIC
  track.cpp
  timeline.cpp
  playback.cpp
  presets.cpp
  capture.cpp
  livelink_csv.cpp
  expression_session.cpp
)
target_include_directories(mimicface_anim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mimicface_anim PUBLIC mimicface_io)

# The binary glTF 2.0 export with Debian's tinygltf (libtinygltf-dev: a maintained glTF reader and
# writer), in a library of its own so that only the export links it.
find_package(TinyGLTF REQUIRED)
add_library(mimicface_gltf STATIC
  gltf_export.cpp
)
target_include_directories(mimicface_gltf PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mimicface_gltf PUBLIC mimicface_anim PRIVATE TinyGLTF::TinyGLTF)
