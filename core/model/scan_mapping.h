#pragma once
// Where each scan vertex lies on a surface model: the (surface, u, v) of its closest point, the
// parameterisation through which expression displacements of the scan are mapped onto control
// points (core/model/expression_fit.h).
//
// The rule is the neutral fit's (core/model/surface_fit.h): a vertex belongs to a surface if its
// closest point there (grid search, then Gauss-Newton on |S(u, v) - q|^2) lies inside the domain,
// within maxDistance, and where the vertex normal agrees with the surface normal; unlike the
// neutral fit, a vertex on the boundary (within onBoundaryDistance) belongs too, since expression
// deltas move the boundaries. Where several surfaces qualify (near a shared boundary the neutral fit lets both
// neighbours use a vertex), the nearest wins, ties to the lower surface id. Vertices that qualify
// nowhere (outside the modelled region: neck, ears, the inside of the mouth) are left out.
//
// A line that may open (the mouth line between the two lips) needs more than the nearest surface:
// where the model's line is not where the scan's lips meet, vertices of the scan's lower lip lie
// closest to the model's upper lip. On the scan the lips are separated by the mouth opening, so
// each vertex mapped to either lip is given to the side it is nearer to along the skin: the
// shorter path over the mesh's edges to a vertex of a neighbour of that lip (the upper jaw and
// philtrum for the upper lip, the lower jaw for the lower) goes around the opening only for the
// other lip. A vertex whose closest point on its side's surface does not qualify is left out.

#include "core/mesh/obj_mesh.h"
#include "core/model/face_model.h"

#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace mf {

struct ScanMappingOptions {
    double maxDistance = 1.0;      // cm, as the neutral fit
    double minNormalCosine = 0.5;  // vertex normal . surface normal
    int searchGrid = 24;           // samples per direction for the first guess
    // A vertex whose closest point is on the boundary belongs to the surface only if it lies on
    // the boundary (the curves' data points do); others are beyond it. The neutral fit (boundary
    // fixed) uses no boundary vertices: 0.
    double onBoundaryDistance = 0.01;  // cm
};

struct ScanFoot {
    int vertex = 0;
    int surface = 0;  // index into the model's features
    double u = 0, v = 0;
    double distance = 0;  // |S(u, v) - vertex|, cm
};

// One foot per mapped vertex, in vertex order. normals[i] belongs to vertices[i] (any length;
// zero: the vertex is left out).
std::vector<ScanFoot> mapScanToSurfaces(const SurfaceModel& model, std::span<const glm::dvec3> vertices,
                                        std::span<const glm::dvec3> normals, const ScanMappingOptions& options = {});

// The two sides of an open line: surfaces a and b, and the surfaces that border each of them
// elsewhere (their neighbours across closed seams).
struct OpenLine {
    int a = 0, b = 0;
    std::vector<int> besideA, besideB;
};

// Reassigns the feet on line.a or line.b by the side of the line each vertex is on along the mesh
// (scan.triangles' edges), as described above; feet stay in vertex order.
void separateAlongOpenLine(std::vector<ScanFoot>& feet, const SurfaceModel& model, const ObjMesh& scan,
                           std::span<const glm::dvec3> normals, const OpenLine& line,
                           const ScanMappingOptions& options = {});

}  // namespace mf
