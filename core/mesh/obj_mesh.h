#pragma once
// A small Wavefront OBJ reader for scans: vertex positions (`v x y z [w]`) and faces
// (`f a b c ...`, each corner `v`, `v/vt`, `v//vn` or `v/vt/vn`; negative indices count back from
// the last vertex read, as the format allows). Polygons are fan-triangulated; the faces as read
// are kept too (the generic face's segmentation walks the scan's edges). Texture coordinates,
// normals, groups, materials and smoothing lines are ignored. Errors name file, line and rule.

#include "core/util/result.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mf {

inline constexpr std::uintmax_t kMaxObjFileBytes = 256u << 20;  // 256 MiB
inline constexpr size_t kMaxObjFaceCorners = 64;                  // corners of one polygon

struct ObjMesh {
    std::vector<glm::dvec3> vertices;
    std::vector<std::vector<int>> faces;       // 0-based vertex indices, as in the file
    std::vector<std::array<int, 3>> triangles;  // faces fan-triangulated: (c0, ci, ci+1)
};

// Per-vertex normals: the sum of the cross products of the triangles around each vertex (area
// weighted, following the faces' winding), normalised; zero for a vertex in no triangle.
std::vector<glm::dvec3> vertexNormals(const ObjMesh& mesh);

Result<ObjMesh> parseObj(std::string_view text, const std::string& fileName);
Result<ObjMesh> readObj(const std::string& path);  // refuses files over kMaxObjFileBytes

}  // namespace mf
