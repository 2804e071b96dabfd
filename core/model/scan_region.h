#pragma once
// Which scan vertices a patch should fit, and where on its domain each one goes: the first
// parameters of the interior fit (core/model/surface_fit.h).
//
// The patch's boundary loop (its four sides, sampled) is projected on its own plane (Newell's
// normal of the loop), and so are the scan vertices. A vertex belongs to the patch's region if it
// projects inside the loop (winding number), faces the way the patch does, and lies near the
// patch. Its parameters are the mean value coordinates of the loop (Hormann and Floater 2006,
// "Mean value coordinates for arbitrary planar polygons") applied to the loop samples' (u, v): a
// smooth map that takes the loop to the domain's boundary, so a vertex's parameters come from the
// shape of the region, not from the closest point on a first surface that may be far from the
// scan (a Coons patch over the nose is a centimetre below the ridge, and a closest-point
// projection there piles the ridge's vertices onto the patch's middle).

#include "core/model/surface_fit.h"
#include "core/nurbs/surface.h"

#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace mf {

struct ScanRegionOptions {
    int samplesPerSide = 64;
    double minFacing = 0.0;        // vertex normal . the loop's normal
    double minNormalCosine = 0.5;  // vertex normal . the patch's normal at the vertex's parameters
    double maxDistance = 1.5;      // cm, from the patch at the vertex's parameters
};

struct ScanRegion {
    std::vector<FitSample> samples;
    std::vector<int> vertices;  // samples[k] is scan vertex vertices[k]
};

// normals[i] belongs to vertices[i] (any length; only its direction is used).
ScanRegion scanRegion(const Surface<double>& patch, std::span<const glm::dvec3> vertices,
                      std::span<const glm::dvec3> normals, const ScanRegionOptions& options = {});

}  // namespace mf
