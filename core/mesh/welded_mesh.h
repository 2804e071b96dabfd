#pragma once
// A watertight triangle mesh of a set of NURBS surfaces (a face model's), for exports that want one mesh (glTF): each
// surface tessellated on an N x N parameter grid, then
//   1. coincident vertices welded (shared boundaries evaluate to the same points up to rounding,
//      and collapsed sides to one point), and
//   2. T-junctions closed: where a surface's side meets several neighbours, or a neighbour
//      parameterises the shared curve differently (the generic face's sides are chains of curve
//      pieces shared "by length"), the neighbours' boundary vertices that lie on the side are
//      inserted into its boundary triangles, so both sides of every shared curve use the same
//      vertices. A triangle with inserted vertices on one edge is fanned from its opposite corner;
//      one with insertions on two or more edges gets a vertex at its parametric centre.
// Triangles whose corners welded together (collapsed sides) are dropped.
//
// Every vertex remembers the (surface, u, v) it was evaluated at: the same mesh can be evaluated
// on a posed model (an expression: same surfaces, nets and knots), which is what glTF morph
// targets need. A vertex's position comes from its first source; its normal is the normalised sum
// of its sources' normals (a welded boundary vertex averages its surfaces').

#include "core/nurbs/surface.h"
#include "core/util/result.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace mf {

struct MeshVertexSource {
    int surface = 0;
    double u = 0, v = 0;
};

struct WeldedMesh {
    std::vector<glm::dvec3> positions, normals;  // evaluated on the model the mesh was built from
    std::vector<uint32_t> indices;               // triangles, counter-clockwise seen from the normal side
    // Vertex k's sources are sources[sourceStart[k] .. sourceStart[k + 1]).
    std::vector<uint32_t> sourceStart;
    std::vector<MeshVertexSource> sources;
    size_t weldedVertices = 0;    // grid vertices merged into another
    size_t junctionVertices = 0;  // neighbours' vertices inserted into a side
    size_t vertexCount() const { return positions.size(); }
    size_t triangleCount() const { return indices.size() / 3; }
};

// pointsPerSide: 2 .. 1024; relativeTolerance: of the control box's diagonal, for welding and for
// "lies on a side".
Result<WeldedMesh> buildWeldedMesh(std::span<const Surface<double>> surfaces, int pointsPerSide,
                                   double relativeTolerance = 1e-8);

// The mesh's vertices evaluated on `posed` (the surfaces it was built from, control points moved).
Status evaluateWeldedMesh(const WeldedMesh& mesh, std::span<const Surface<double>> posed,
                          std::vector<glm::dvec3>& positions, std::vector<glm::dvec3>& normals);

}  // namespace mf
