# core: no Vulkan, no window. NURBS math, file formats, fitting.
add_library(mimicface_core STATIC
  io/atomic_file.cpp
  io/png_writer.cpp
  io/point_list.cpp
  io/model_text.cpp
  io/obj_mesh.cpp
  io/obj_writer.cpp
  io/landmarks.cpp
  io/zcm.cpp
  io/zsm.cpp
  io/expression_file.cpp
  io/scan_displacements.cpp
  io/feature_selection.cpp
  io/cad_export.cpp
  io/step_text.cpp
  io/step_writer.cpp
  io/iges_sections.cpp
  io/iges_writer.cpp
  io/obj_nurbs_writer.cpp
  model/face_model.cpp
  model/feature_ids.cpp
  model/segmentation.cpp
  model/generic_face.cpp
  model/morph.cpp
  model/shared_points.cpp
  model/curve_plot.cpp
  model/surface_topology.cpp
  model/coons_patch.cpp
  model/generic_surfaces.cpp
  model/surface_fit.cpp
  model/scan_region.cpp
  model/scan_cavities.cpp
  model/knot_harmonisation.cpp
  model/scan_mapping.cpp
  model/fidelity.cpp
  model/expression_fit.cpp
  model/expression_pose.cpp
  model/arkit_names.cpp
  model/generic_expressions.cpp
  util/envelope_cholesky.cpp
  nurbs/interpolate.cpp
)
target_include_directories(mimicface_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mimicface_core PUBLIC glm::glm Threads::Threads PRIVATE ZLIB::ZLIB)

# core/edit: the editor's window-free core (mimicface_edit, links only mimicface_core).
add_subdirectory(edit)

# core/anim: timelines, playback, presets, capture, Live Link import, glTF export (issue 7).
add_subdirectory(anim)

# core/detect is the only part of core that links OpenCV.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/detect/CMakeLists.txt)
  add_subdirectory(detect)
endif()
