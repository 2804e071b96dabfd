# core/util: results and errors, atomic files, text readers, formatting, small solvers.
add_library(mimicface_util STATIC
  atomic_file.cpp
  envelope_cholesky.cpp
  text_reader.cpp
)
target_include_directories(mimicface_util PUBLIC ${PROJECT_SOURCE_DIR})
