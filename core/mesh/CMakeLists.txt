# core/mesh: triangle meshes: scans read from OBJ, their shapes as vertex displacements, and the
# welded (watertight) tessellation of a set of NURBS surfaces.
add_library(mimicface_mesh STATIC
  obj_mesh.cpp
  scan_displacements.cpp
  welded_mesh.cpp
)
target_include_directories(mimicface_mesh PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mimicface_mesh PUBLIC mimicface_nurbs)
