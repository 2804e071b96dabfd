# One test file per core source file; one binary for util, nurbs, mesh, model and io (links no Vulkan).
add_executable(core_tests
  nurbs/test_knots.cpp
  nurbs/test_basis.cpp
  nurbs/test_curve.cpp
  nurbs/test_surface.cpp
  nurbs/test_knot_ops.cpp
  nurbs/test_degree_elevation.cpp
  nurbs/test_compatible.cpp
  nurbs/test_grid_eval.cpp
  nurbs/test_banded_solver.cpp
  nurbs/test_interpolate.cpp
  util/test_atomic_file.cpp
  util/test_text_reader.cpp
  io/test_png_writer.cpp
  io/test_point_list.cpp
  io/test_model_text.cpp
  io/test_zcm.cpp
  io/test_zsm.cpp
  io/test_malformed_corpus.cpp
  mesh/test_obj_mesh.cpp
  mesh/test_welded_mesh.cpp
  io/test_obj_writer.cpp
  io/test_landmarks.cpp
  io/test_cad_export.cpp
  io/test_step_writer.cpp
  io/test_iges_writer.cpp
  io/test_obj_nurbs_writer.cpp
  nurbs/test_iso_curve.cpp
  model/test_feature_ids.cpp
  model/test_face_model.cpp
  model/test_segmentation.cpp
  model/generic_face_inputs.cpp
  model/test_generic_face.cpp
  model/test_surface_topology.cpp
  model/test_coons_patch.cpp
  model/test_generic_surfaces.cpp
  model/test_morph.cpp
  model/test_shared_points.cpp
  model/test_surface_fit.cpp
  model/test_scan_region.cpp
  model/test_knot_harmonisation.cpp
  util/test_envelope_cholesky.cpp
  io/test_expression_file.cpp
  io/test_identity_file.cpp
  io/test_proportions_file.cpp
  io/test_surface_landmarks_file.cpp
  mesh/test_scan_displacements.cpp
  model/test_expression_fit.cpp
  model/test_expression_pose.cpp
  model/test_generic_expressions.cpp
  model/test_generic_identities.cpp
  model/test_fidelity.cpp
)
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(core_tests PRIVATE mimicface_io ZLIB::ZLIB Catch2::Catch2WithMain)
# The malformed ZCM/ZSM files and their expected errors (io/corpus/MANIFEST).
target_compile_definitions(core_tests PRIVATE MIMICFACE_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/io/corpus")
# The committed generic face assets (the scan, its segmentation, the ZCM/ZSM it builds).
target_compile_definitions(core_tests PRIVATE MIMICFACE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
# Expression files (io/data/valid_expressions.zex, io/expression_corpus/MANIFEST) and, where this
# workplace has them, the ICT-FaceKit OBJ files the committed expression shapes were made from.
target_compile_definitions(core_tests PRIVATE MIMICFACE_IO_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/io/data"
                           MIMICFACE_EXPRESSION_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/io/expression_corpus")
if(EXISTS ${PROJECT_SOURCE_DIR}/../shared/data/ict-face/identities)
  target_compile_definitions(core_tests PRIVATE MIMICFACE_ICT_IDENTITIES_DIR="${PROJECT_SOURCE_DIR}/../shared/data/ict-face/identities")
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/../shared/data/ict-face/expressions)
  target_compile_definitions(core_tests PRIVATE MIMICFACE_ICT_EXPRESSIONS_DIR="${PROJECT_SOURCE_DIR}/../shared/data/ict-face/expressions")
endif()
catch_discover_tests(core_tests)

# libFuzzer target for the ZCM and ZSM readers: clang only, off by default (tests/fuzz/README.md).
option(MIMICFACE_FUZZ "Build the libFuzzer target fuzz_zcm_zsm (needs clang)" OFF)
if(MIMICFACE_FUZZ)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${CMAKE_BINARY_DIR}/tests/fuzz)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/detect/CMakeLists.txt)
  add_subdirectory(detect)
endif()

add_subdirectory(edit)  # edit_tests: core/edit
add_subdirectory(anim)  # anim_tests: core/anim, the Live Link importer
