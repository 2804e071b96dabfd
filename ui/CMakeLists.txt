# ui: the program. For now the CLI subcommands; the editor window joins later.

# Argument parsing and JSON output, shared by every subcommand (and unit-tested on their own).
add_library(mimicface_cli STATIC cli/args.cpp cli/json.cpp)
target_include_directories(mimicface_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mimicface_cli PUBLIC glm::glm)

add_executable(mimicface
  main.cpp
  cmd_fit_curve.cpp
  cmd_check.cpp
  bench_support.cpp
  cmd_bench.cpp
  cmd_bench_gpu.cpp
  cmd_build_generic.cpp
  cmd_render.cpp
  cmd_export.cpp
)
target_link_libraries(mimicface PRIVATE mimicface_core mimicface_engine mimicface_cli)
target_compile_definitions(mimicface PRIVATE MIMICFACE_GENERIC_FACE_ZSM="${PROJECT_SOURCE_DIR}/assets/generic_face.zsm")

# Face detection subcommands (core/detect, issue 6).
target_sources(mimicface PRIVATE cmd_detect.cpp)
target_link_libraries(mimicface PRIVATE mimicface_detect)
