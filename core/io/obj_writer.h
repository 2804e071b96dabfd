#pragma once
// Triangulated meshes of surface models as Wavefront OBJ (positions, normals, one named object per
// surface), so that the NURBS face opens in Blender, MeshLab or any game-engine importer.

#include "core/model/face_model.h"
#include "core/util/result.h"

#include <string>

namespace mf {

// Every surface evaluated on a tess x tess grid over its domain (CPU reference, double),
// two triangles per grid cell, oriented by the surface normal N = Su x Sv.
Result<std::string> formatObjMesh(const SurfaceModel& model, int tess);
Status writeObjMesh(const std::string& path, const SurfaceModel& model, int tess);  // atomic

}  // namespace mf
