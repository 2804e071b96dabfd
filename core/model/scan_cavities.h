#pragma once
// Scan vertices inside cavities: the nostrils, the slit between the lips, the rims of the eye
// openings. A NURBS face spans these openings (the nostril surface is the nose's underside, the
// lips meet at the mouth line), so neither the neutral fit nor the fidelity measure should chase
// them. A vertex is in a cavity if most of 17 rays round its outward normal (the normal, and
// rings 40 and 70 degrees off it) meet the scan again within `depth`: from open skin (cheek, nose
// tip, forehead) they leave the face, or a few of them meet a nose beside it; from a nostril's
// wall they hit the opposite wall. The rule needs no list of regions, so it holds for any scan.

#include "core/mesh/obj_mesh.h"

#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace mf {

// result[i] != 0: vertex i is in a cavity. normals[i] belongs to vertex i (e.g. vertexNormals);
// a vertex with a zero normal is not marked.
std::vector<char> cavityVertices(const ObjMesh& mesh, std::span<const glm::dvec3> normals, double depth = 2.0);

}  // namespace mf
