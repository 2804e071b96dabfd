#pragma once
// How faithful a surface model is: to a scan (closest-point distances of the scan's vertices inside
// the modelled region) and to itself (position gaps G0 and normal-angle jumps G1 along the
// boundaries its surfaces share). `mimicface fidelity` reports both (ui/cmd_fidelity.cpp).
//
// The modelled region is mapScanToSurfaces' (core/model/scan_mapping.h): a vertex counts when its
// closest point on some surface lies inside that surface's domain (or on its boundary, within
// onBoundaryDistance), within maxDistance, and where the vertex normal agrees with the surface
// normal. The cap is generous (2 cm, twice the neutral fit's) so that it bounds the region rather
// than hide the largest distances; the vertices left out are counted by reason.
//
// Shared boundaries are found geometrically, so any ZSM can be measured, not only one whose
// topology is known: every surface's four boundary iso-curves are sampled, and a sample that lies
// within touchingDistance of another surface's boundary (closest point: nearest of a dense
// pre-sampling, then golden-section and Newton on that iso-curve) is a sample of a shared
// boundary, unless that closest point is an end of the other boundary (it stops short of the
// sample: past a T-junction, or a surface that touches this one only at a corner) with a gap over
// 1e-6 touchingDistance, or the two boundaries' tangents there differ by more than ~26 degrees
// (two sides meeting at a corner at an angle, close near it but not along each other). Every shared boundary is thus
// sampled from both sides. G0 is the distance there; G1 the angle between the two surfaces' unit normals, after
// orienting the neighbour consistently: two consistently oriented surfaces traverse their common edge in opposite
// directions along their counter-clockwise boundary loops, so a pair whose loops run the same way there has its
// neighbour's normal reversed. G1 therefore ranges over [0, 180] degrees (a fold that doubles
// back reads as more than 90, which the angle between the normals' lines would hide).

#include "core/model/face_model.h"
#include "core/model/scan_mapping.h"

#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace mf {

struct ScanFidelityOptions {
    ScanMappingOptions mapping{
        .maxDistance = 2.0, .minNormalCosine = 0.5, .searchGrid = 24, .onBoundaryDistance = 0.01};
    int threads = 0;  // 0: the hardware's concurrency (the vertices are split into chunks)
};

struct SurfaceScanFidelity {
    int vertices = 0;
    double rms = 0, max = 0;  // cm; 0 with no vertices
};

struct ScanFidelity {
    int verticesTotal = 0;
    int verticesUsed = 0;
    // Why the others are left out (disjoint, in this order of precedence):
    int excludedNoNormal = 0;        // in no triangle: no normal to compare
    int excludedCavity = 0;          // in a cavity (core/model/scan_cavities.h), when given
    int excludedNormal = 0;          // would qualify but for the normal test
    int excludedFar = 0;             // inside a domain, normals agreeing, but farther than the cap
    int excludedBeyondBoundary = 0;  // closest point on a boundary of every surface: outside the region
    double rms = 0, max = 0;         // cm, over the used vertices
    double p95 = 0;                  // cm: 95 % of the used vertices are no farther
    int maxVertex = -1, maxSurface = -1;
    struct VertexDistance {
        int vertex = 0, surface = 0;
        double distance = 0;  // cm
    };
    std::vector<VertexDistance> distances;      // of the used vertices, by vertex
    std::vector<SurfaceScanFidelity> surfaces;  // one per model feature
};

// normals[i] belongs to vertices[i] (e.g. vertexNormals(scan)); shorter: the rest have none.
// cavities[i] != 0: vertex i is in a cavity and left out (shorter or empty: none is).
ScanFidelity measureScanFidelity(const SurfaceModel& model, std::span<const glm::dvec3> vertices,
                                 std::span<const glm::dvec3> normals, const ScanFidelityOptions& options = {},
                                 std::span<const char> cavities = {});

struct BoundaryContinuityOptions {
    int samplesPerSide = 64;         // query samples per boundary iso-curve, at interior parameters
    int denseSamplesPerSide = 256;   // pre-sampling of every boundary for the nearest-point search
    double touchingDistance = 0.01;  // cm: a sample this close to another boundary is on a shared one
};

// One unordered pair of surfaces that share boundary samples (from either side).
struct SharedBoundaryPair {
    int a = 0, b = 0;  // a < b
    int samples = 0;
    double maxGap = 0;  // cm
    double maxAngleDeg = 0, medianAngleDeg = 0;
    bool oppositeOrientation = false;  // b's normal was reversed to compare with a's
};

struct BoundaryContinuity {
    int samples = 0;        // query samples taken (collapsed sides are skipped)
    int sharedSamples = 0;  // of them, on a shared boundary
    double g0Max = 0;       // cm
    double g1MaxDeg = 0, g1MedianDeg = 0;
    std::vector<SharedBoundaryPair> pairs;  // by (a, b)
};

BoundaryContinuity measureBoundaryContinuity(const SurfaceModel& model, const BoundaryContinuityOptions& options = {});

}  // namespace mf
