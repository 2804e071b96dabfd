# core/nurbs: NURBS mathematics, header templates on the scalar (double the reference, float the
# GPU's twin); shared_basis.h is also compiled as GLSL by every shader.
add_library(mimicface_nurbs STATIC
  interpolate.cpp
)
target_include_directories(mimicface_nurbs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mimicface_nurbs PUBLIC mimicface_util glm::glm Threads::Threads)
