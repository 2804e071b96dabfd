# core/io: file formats of the face model and what is made of it: ZCM and ZSM (Appendix A),
# expression files, OBJ, STEP, IGES, PNG, point lists, landmarks.
add_library(mimicface_io STATIC
  png_writer.cpp
  point_list.cpp
  model_text.cpp
  obj_writer.cpp
  landmarks.cpp
  zcm.cpp
  zsm.cpp
  expression_file.cpp
  identity_file.cpp
  surface_landmarks_file.cpp
  proportions_file.cpp
  feature_selection.cpp
  cad_export.cpp
  step_text.cpp
  step_writer.cpp
  iges_sections.cpp
  iges_writer.cpp
  obj_nurbs_writer.cpp
)
target_include_directories(mimicface_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mimicface_io PUBLIC mimicface_model PRIVATE ZLIB::ZLIB)
