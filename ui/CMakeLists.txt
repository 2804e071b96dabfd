# ui: the program. For now the CLI subcommands; the editor window joins later.
add_executable(mimicface
  main.cpp
  cli/args.cpp
  cli/json.cpp
  cmd_fit_curve.cpp
  cmd_bench.cpp
)
target_link_libraries(mimicface PRIVATE mimicface_core)

# Face detection subcommands (core/detect, issue 6).
target_sources(mimicface PRIVATE cmd_detect.cpp)
target_link_libraries(mimicface PRIVATE mimicface_detect)
