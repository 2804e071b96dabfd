# ui: the program. For now the CLI subcommands; the editor window joins later.

# Argument parsing and JSON output, shared by every subcommand (and unit-tested on their own).
add_library(mimicface_cli STATIC cli/args.cpp cli/json.cpp)
target_include_directories(mimicface_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mimicface_cli PUBLIC mimicface_util glm::glm)

add_executable(mimicface
  main.cpp
  cmd_fit_curve.cpp
  cmd_check.cpp
  bench_support.cpp
  cmd_bench.cpp
  cmd_bench_gpu.cpp
  cmd_build_generic.cpp
  build_units.cpp
  cmd_build_expressions.cpp
  cmd_build_identities.cpp
  cmd_shape.cpp
  cmd_bench_shape.cpp
  cmd_render.cpp
  cmd_export.cpp
  expression_args.cpp
  cmd_eval.cpp
  cmd_fidelity.cpp
)
target_link_libraries(mimicface PRIVATE mimicface_io mimicface_engine mimicface_cli)
target_compile_definitions(mimicface PRIVATE MIMICFACE_GENERIC_FACE_ZSM="${PROJECT_SOURCE_DIR}/assets/generic_face.zsm")
target_compile_definitions(mimicface PRIVATE MIMICFACE_EXPRESSIONS="${PROJECT_SOURCE_DIR}/assets/expressions.zex")

# Face detection subcommands (core/detect).
target_sources(mimicface PRIVATE cmd_detect.cpp)
target_link_libraries(mimicface PRIVATE mimicface_detect)

# The editor window: GLFW + Dear ImGui 1.86 (Debian's libimgui-dev, whose static library
# holds the GLFW and Vulkan backends) on the engine, with core/edit's window-free editing model.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 REQUIRED)
add_library(mimicface_editor STATIC
  editor/editor.cpp
  editor/expression_panel.cpp
  editor/frame_loop.cpp
  editor/frame_stats.cpp
  editor/glfw_window.cpp
  editor/imgui_layer.cpp
  editor/orbit_camera.cpp
  editor/panels.cpp
  editor/scene_overlay.cpp
  editor/shape_panel.cpp
  editor/view_settings.cpp
  editor/viewport.cpp
)
target_include_directories(mimicface_editor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mimicface_editor PUBLIC mimicface_edit mimicface_anim mimicface_engine
                                       PRIVATE mimicface_cli PkgConfig::IMGUI glfw)
target_compile_definitions(mimicface_editor PRIVATE MIMICFACE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
target_sources(mimicface PRIVATE cmd_edit.cpp)
target_link_libraries(mimicface PRIVATE mimicface_editor)

# Expression playback and glTF export: mimicface play, bench playback, export --gltf.
target_sources(mimicface PRIVATE cmd_play.cpp cmd_bench_playback.cpp cmd_export_gltf.cpp)
target_link_libraries(mimicface PRIVATE mimicface_anim mimicface_gltf)
