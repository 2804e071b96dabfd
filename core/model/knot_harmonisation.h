#pragma once
// Identical boundary representations across a network of patches, so that neighbours meet with
// zero gap by construction (docs/ARCHITECTURE.md, convention 7).
//
// Two patches whose sides run along the same curve over a common parameter range have the same
// boundary *curve* there, but their control points along it agree only if their knots there are
// the same: each patch also carries the knots of its opposite side (one knot vector per
// direction), and where a neighbour's corner meets a side in its middle (a T-junction) the side
// needs a knot of full multiplicity there, so that its control row breaks where the neighbour's
// row ends. harmoniseKnots inserts knots (The NURBS Book A5.4; the surfaces do not move) until
// every pair of records on a curve carries the same knots over their common range, mapped through
// their affine parameter maps. A knot inserted for one neighbour reaches the patch's opposite side
// and from there the next patch, so this runs to a fixed point. Where the patches form a loop (the
// face has them: round the mouth and the nose, round the face through the forehead), a knot line
// comes back to where it started through a chain of affine maps; on the generic face the echoes
// land on the knots they came from (within kKnotMergeTolerance), and the fixed point is reached
// in 4 passes. A network whose echoes drift would add a near-copy on every pass: it is refused
// after maxPasses.

#include "core/model/surface_topology.h"
#include "core/nurbs/curve.h"
#include "core/nurbs/surface.h"
#include "core/util/result.h"

#include <span>
#include <vector>

namespace mf {

// Along side `side` of patch `patch`, the side parameter s in [s0, s1] is parameter t of curve
// `curve` in [t0, t1], affinely (t1 < t0 where the side runs the curve backwards).
struct PatchBoundary {
    int patch = -1;
    PatchSideIndex side = kBottom;
    int curve = -1;
    double t0 = 0, t1 = 0;
    double s0 = 0, s1 = 0;
};

// Knots closer than this (relative to a domain's length) are one knot: the same knot mapped
// through two affine maps may differ in its last bits.
inline constexpr double kKnotMergeTolerance = 1e-12;

// Refines the patches (all of one degree per direction, clamped) until the fixed point; fails if
// that takes more than maxPasses passes over the records (a network whose knot lines never close).
Status harmoniseKnots(std::span<Surface<double>> patches, std::span<const PatchBoundary> boundaries,
                      int maxPasses = 64);

// The curve refined so that, over every record's range, its knots are that record's side knots
// (and full multiplicity at the range's ends): its control points there are the patch's boundary
// row. The curve does not move.
Result<Curve<double>> refineCurveToBoundaries(const Curve<double>& curve, int curveId,
                                              std::span<const Surface<double>> patches,
                                              std::span<const PatchBoundary> boundaries);

}  // namespace mf
