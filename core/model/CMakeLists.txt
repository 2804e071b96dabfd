# core/model: the face model (features, surfaces, curves), the generic face built from the scan,
# fitting, expression units and their blending, fidelity.
add_library(mimicface_model STATIC
  face_model.cpp
  feature_ids.cpp
  segmentation.cpp
  generic_face.cpp
  morph.cpp
  shared_points.cpp
  curve_plot.cpp
  surface_topology.cpp
  coons_patch.cpp
  generic_surfaces.cpp
  surface_fit.cpp
  scan_region.cpp
  scan_cavities.cpp
  knot_harmonisation.cpp
  scan_mapping.cpp
  fidelity.cpp
  expression_fit.cpp
  expression_pose.cpp
  arkit_names.cpp
  generic_expressions.cpp
  generic_identities.cpp
  surface_landmarks.cpp
  proportions.cpp
  identity_space.cpp
)
target_include_directories(mimicface_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mimicface_model PUBLIC mimicface_mesh)
