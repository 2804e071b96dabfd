# core/edit: the editor's window-free core (document, edit commands and undo, mirror editing,
# screen <-> world math, edit scripts). No Vulkan, no window.
add_library(mimicface_edit STATIC
  changed_ranges.cpp
  identity_edit.cpp
  shape_editor.cpp
  shape_space.cpp
  soft_selection.cpp
  face_document.cpp
  mirror.cpp
  edit_history.cpp
  selection.cpp
  view_math.cpp
  point_drag.cpp
  edit_script.cpp
  script_runner.cpp
)
target_include_directories(mimicface_edit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mimicface_edit PUBLIC mimicface_io)
