#include "core/model/generic_surfaces.h"

#include "core/model/coons_patch.h"
#include "core/model/scan_cavities.h"
#include "core/model/scan_region.h"
#include "core/model/shared_points.h"
#include "core/nurbs/knot_ops.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace mf {
namespace {

struct BuiltSide {
    Curve<double> curve;
    std::vector<SurfaceBoundary> pieces;  // surface unset; s in [0, 1]
};

Result<BuiltSide> buildSide(const GenericCurves& curves, const PatchSide& side, PatchSideIndex index,
                            const std::vector<glm::dvec3>& scanVertex) {
    BuiltSide out;
    if (side.collapsedVertex >= 0) {
        out.curve = pointCurve(scanVertex[0]);
        return out;
    }
    std::vector<Curve<double>> pieces;
    for (const CurvePiece& p : side.pieces) {
        const GenericCurve& data = curves.curves[static_cast<size_t>(p.curve)];
        const double t0 = data.parameters[static_cast<size_t>(p.from)], t1 = data.parameters[static_cast<size_t>(p.to)];
        auto piece = curvePiece(curves.model.features[static_cast<size_t>(p.curve)].curve, t0, t1);
        if (!piece) return Error{"curve " + std::to_string(p.curve) + ": " + piece.error().message};
        pieces.push_back(std::move(*piece));
        out.pieces.push_back({sfNull, index, p.curve, t0, t1, 0, 0});
    }
    auto joined = joinCurves(pieces, kGenericJoinTolerance);
    if (!joined) return joined.error();
    for (size_t k = 0; k < out.pieces.size(); ++k)
        out.pieces[k].s0 = joined->breaks[k], out.pieces[k].s1 = joined->breaks[k + 1];
    out.curve = std::move(joined->curve);
    return out;
}

// The part of a boundary record inside side parameters [lo, hi], or nothing.
std::optional<SurfaceBoundary> clip(SurfaceBoundary b, double lo, double hi) {
    const double s0 = std::max(std::min(b.s0, b.s1), lo), s1 = std::min(std::max(b.s0, b.s1), hi);
    if (!(s0 < s1)) return std::nullopt;
    auto t = [&](double s) { return b.t0 + (s - b.s0) / (b.s1 - b.s0) * (b.t1 - b.t0); };
    const double t0 = s0 == b.s0 ? b.t0 : t(s0), t1 = s1 == b.s1 ? b.t1 : t(s1);
    b.s0 = s0, b.s1 = s1, b.t0 = t0, b.t1 = t1;
    return b;
}

// The control points of a side whose Greville abscissae lie in side parameters [lo, hi].
std::vector<Vec4<double>> sideControlPoints(const Surface<double>& s, PatchSideIndex side, double lo, double hi) {
    const bool alongU = side == kBottom || side == kTop;
    const std::vector<double>& knots = alongU ? s.knotsU : s.knotsV;
    const int degree = alongU ? s.degreeU : s.degreeV, count = alongU ? s.rows : s.cols;
    const double tolerance = 1e-9 * (knots.back() - knots.front());
    std::vector<Vec4<double>> out;
    for (int i = 0; i < count; ++i) {
        double greville = 0;
        for (int k = 1; k <= degree; ++k) greville += knots[static_cast<size_t>(i + k)];
        greville /= degree;
        if (greville < lo - tolerance || greville > hi + tolerance) continue;
        out.push_back(side == kBottom ? s.at(i, 0)
                      : side == kTop  ? s.at(i, s.cols - 1)
                      : side == kLeft ? s.at(0, i)
                                      : s.at(s.rows - 1, i));
    }
    return out;
}

glm::dvec3 boundaryPoint(const Surface<double>& s, PatchSideIndex side, double param) {
    switch (side) {
        case kBottom:
            return surfacePoint(s, param, s.vStart());
        case kTop:
            return surfacePoint(s, param, s.vEnd());
        case kLeft:
            return surfacePoint(s, s.uStart(), param);
        case kRight:
            return surfacePoint(s, s.uEnd(), param);
    }
    return {};
}

// The features from the patches: whole, or split at v = 1/2, with their boundary records.
Status splitIntoFeatures(GenericSurfaces& out) {
    out.model.features.clear();
    out.boundaries.clear();
    for (const SurfaceTopology& st : out.parts) {
        const Surface<double>& whole = out.patches[static_cast<size_t>(st.patch)];
        Surface<double> surface = whole;
        double vLo = 0, vHi = 1;
        if (st.part != PatchPart::Whole) {
            auto halves = splitSurfaceV(whole, 0.5);
            if (!halves) return halves.error();
            const bool lower = st.part == PatchPart::Lower;
            surface = lower ? std::move(halves->first) : std::move(halves->second);
            (lower ? vHi : vLo) = 0.5;
            out.boundaries.push_back({st.id, lower ? kTop : kBottom, -1 - st.patch, 0, 1, 0, 1});
        }
        for (const PatchBoundary& pb : out.patchBoundaries) {
            if (pb.patch != st.patch) continue;
            if (st.part == PatchPart::Lower && pb.side == kTop) continue;
            if (st.part == PatchPart::Upper && pb.side == kBottom) continue;
            const bool alongV = pb.side == kLeft || pb.side == kRight;
            if (auto c = clip({st.id, pb.side, pb.curve, pb.t0, pb.t1, pb.s0, pb.s1}, alongV ? vLo : 0.0,
                              alongV ? vHi : 1.0))
                out.boundaries.push_back(*c);
        }
        out.model.features.push_back({st.id, std::string(featureDescription(st.id)), std::move(surface)});
    }
    return {};
}

// Every copy of a logical point (a point on a seam, in surfaces and curves) takes the value of
// its first copy: harmonised knots make them equal up to rounding; this makes them bit-identical.
void unifyCopies(GenericSurfaces& out) {
    const SharedPoints shared = SharedPoints::find(&out.model, &out.curves);
    auto point = [&](const ControlPointRef& r) -> Vec4<double>& {
        return r.kind == ControlPointRef::Kind::Surface
                   ? out.model.features[static_cast<size_t>(r.feature)].surface.at(r.row, r.col)
                   : out.curves.features[static_cast<size_t>(r.feature)]
                         .curve.controlPoints[static_cast<size_t>(r.col)];
    };
    for (int l = 0; l < shared.logicalCount(); ++l) {
        const auto copies = shared.copies(l);
        const Vec4<double> value = point(copies.front());
        for (const ControlPointRef& r : copies) point(r) = value;
    }
}

// One knot across each lip beside the mouth line, after the neutral fit (knot insertion moves
// nothing). The lips' rims lie 0.05 to 0.07 of the lips' patch from the line in v, and with one
// cubic span across each lip an expression could not move a rim away from the closed line and
// keep the rest of the lip still: jawOpen and mouthClose fitted to 0.06-0.08 cm RMS, 0.005 with
// the knots. (Inserted before the fit, the knots let the neutral fit ripple instead.)
Status refineLips(GenericSurfaces& out) {
    constexpr double kFromMouthLine = 0.06;
    for (const SurfaceTopology& st : out.parts) {
        if (st.id != sfUpperLip && st.id != sfLowerLip) continue;
        Surface<double>& patch = out.patches[static_cast<size_t>(st.patch)];
        const double v = 0.5 + (st.id == sfUpperLip ? kFromMouthLine : -kFromMouthLine);
        auto refined = refineSurfaceKnots<double>(patch, Direction::V, std::span(&v, 1));
        if (!refined) return Error{"the lips' knot: " + refined.error().message};
        patch = std::move(*refined);
    }
    return {};
}

}  // namespace

Result<GenericSurfaces> buildGenericSurfaces(const GenericCurves& curves, const FaceTopology& topology) {
    if (curves.model.features.size() != static_cast<size_t>(kCurveFeatureCount))
        return Error{"the curve model has " + std::to_string(curves.model.features.size()) + " curves, expected 34"};
    GenericSurfaces out;
    out.model.comments = {"MimicFace generic face: 21 surface features, Coons patches of pieces of the 34 curves of",
                          "generic_face.zcm (assets/generic_face_surfaces.txt) with interiors fitted to the scan;",
                          "neighbours share their boundary control points (same knots along every seam)"};
    out.parts = topology.surfaces;
    std::vector<bool> split(topology.patches.size(), false);
    for (const SurfaceTopology& st : topology.surfaces)
        split[static_cast<size_t>(st.patch)] = split[static_cast<size_t>(st.patch)] || st.part != PatchPart::Whole;
    for (size_t p = 0; p < topology.patches.size(); ++p) {
        const PatchTopology& patch = topology.patches[p];
        std::array<Curve<double>, 4> sides;
        for (size_t k = 0; k < 4; ++k) {
            const PatchSide& side = patch.sides[k];
            std::vector<glm::dvec3> collapsed;
            if (side.collapsedVertex >= 0) {
                // A collapsed side sits where the neighbouring side's curve ends, to the last bit.
                const PatchSide& next = patch.sides[k == kLeft || k == kRight ? kBottom : kLeft];
                if (next.pieces.empty()) return Error{"patch " + patch.name + ": two adjacent collapsed sides"};
                const bool atEnd = k == kRight;  // the right side is where the bottom ends
                const CurvePiece& piece = atEnd ? next.pieces.back() : next.pieces.front();
                const GenericCurve& data = curves.curves[static_cast<size_t>(piece.curve)];
                const double t = data.parameters[static_cast<size_t>(atEnd ? piece.to : piece.from)];
                collapsed.push_back(curvePoint(curves.model.features[static_cast<size_t>(piece.curve)].curve, t));
            }
            auto side_ = buildSide(curves, side, PatchSideIndex(static_cast<int>(k)), collapsed);
            if (!side_)
                return Error{"patch " + patch.name + " side " + std::to_string(k) + ": " + side_.error().message};
            sides[k] = std::move(side_->curve);
            for (const SurfaceBoundary& b : side_->pieces)
                out.patchBoundaries.push_back({static_cast<int>(p), b.side, b.curve, b.t0, b.t1, b.s0, b.s1});
        }
        auto surface = coonsPatch(sides[kBottom], sides[kRight], sides[kTop], sides[kLeft], kGenericJoinTolerance);
        if (!surface) return Error{"patch " + patch.name + ": " + surface.error().message};
        if (split[p]) {
            // The line between the halves is a seam of both halves' neighbours on the left and right.
            const int present = knotMultiplicity<double>(surface->knotsV, 0.5);
            auto withSplit = refineSurfaceKnots<double>(
                *surface, Direction::V, std::vector<double>(static_cast<size_t>(surface->degreeV - present), 0.5));
            if (!withSplit) return Error{"patch " + patch.name + ": " + withSplit.error().message};
            surface = std::move(withSplit);
        }
        out.patches.push_back(std::move(*surface));
    }
    if (Status s = harmoniseKnots(out.patches, out.patchBoundaries); !s) return s.error();
    out.curves = curves.model;
    for (CurveFeature& f : out.curves.features) {
        auto refined = refineCurveToBoundaries(f.curve, f.id, out.patches, out.patchBoundaries);
        if (!refined) return Error{"curve " + std::to_string(f.id) + ": " + refined.error().message};
        f.curve = std::move(*refined);
    }
    if (Status s = splitIntoFeatures(out); !s) return s.error();
    unifyCopies(out);
    return out;
}

Result<std::vector<SurfaceRegionFit>> fitGenericSurfaces(GenericSurfaces& surfaces, const ObjMesh& scan) {
    std::vector<glm::dvec3> normals = vertexNormals(scan);
    // Cavities (nostrils, the lips' slit) are spanned, not followed: their vertices get no normal,
    // which leaves them out of every region.
    const std::vector<char> cavities = cavityVertices(scan, normals);
    for (size_t k = 0; k < normals.size(); ++k)
        if (cavities[k]) normals[k] = glm::dvec3(0);
    std::vector<SurfaceRegionFit> fits;
    for (size_t p = 0; p < surfaces.patches.size(); ++p) {
        Surface<double>& patch = surfaces.patches[p];
        const ScanRegion region = scanRegion(patch, scan.vertices, normals);
        auto fit = fitSurfaceInterior(patch, region.samples, kGenericSurfaceFitOptions);
        if (!fit) return Error{"patch " + std::to_string(p) + ": " + fit.error().message};
        patch = std::move(fit->surface);
        fits.push_back({fit->pointsUsed, fit->fitted, fit->rmsBefore, fit->rmsAfter});
    }
    if (Status s = refineLips(surfaces); !s) return s.error();
    if (Status s = splitIntoFeatures(surfaces); !s) return s.error();
    unifyCopies(surfaces);
    return fits;
}

std::vector<SharedEdge> sharedEdges(const GenericSurfaces& surfaces, int samples) {
    std::vector<SharedEdge> edges;
    const auto& bs = surfaces.boundaries;
    for (size_t i = 0; i < bs.size(); ++i)
        for (size_t j = i + 1; j < bs.size(); ++j) {
            const SurfaceBoundary &a = bs[i], &b = bs[j];
            if (a.curve != b.curve || a.surface == b.surface) continue;
            const double lo = std::max(std::min(a.t0, a.t1), std::min(b.t0, b.t1));
            const double hi = std::min(std::max(a.t0, a.t1), std::max(b.t0, b.t1));
            if (!(hi - lo > 1e-12)) continue;  // touching at a corner only
            const Surface<double>& sa = surfaces.model.features[static_cast<size_t>(a.surface)].surface;
            const Surface<double>& sb = surfaces.model.features[static_cast<size_t>(b.surface)].surface;
            SharedEdge e{a.surface, b.surface, a.side, b.side, a.curve, lo, hi, 0};
            auto side = [](const SurfaceBoundary& r, double t) {
                return r.s0 + (t - r.t0) / (r.t1 - r.t0) * (r.s1 - r.s0);
            };
            for (int k = 0; k < samples; ++k) {
                const double t = lo + (hi - lo) * k / (samples - 1);
                e.gap = std::max(
                    e.gap, glm::distance(boundaryPoint(sa, a.side, side(a, t)), boundaryPoint(sb, b.side, side(b, t))));
            }
            auto points = [&](const Surface<double>& s, const SurfaceBoundary& r) {
                const double s0 = side(r, lo), s1 = side(r, hi);
                auto p = sideControlPoints(s, r.side, std::min(s0, s1), std::max(s0, s1));
                if (s1 < s0) std::reverse(p.begin(), p.end());
                return p;
            };
            const auto pa = points(sa, a), pb = points(sb, b);
            e.sameControlPoints = pa == pb;
            e.controlPoints = static_cast<int>(pa.size());
            edges.push_back(e);
        }
    return edges;
}

std::string formatSharedEdges(std::span<const SharedEdge> edges) {
    static constexpr const char* kSides[] = {"bottom", "right", "top", "left"};
    std::string out =
        "# MimicFace generic face: where the 21 surfaces meet (written by mimicface build-generic).\n"
        "# SURFACE_A SIDE_A SURFACE_B SIDE_B CURVE SHARING: surface features A and B share part of curve feature\n"
        "# CURVE (or split:P, the line between the halves of patch P of generic_face_surfaces.txt)\n"
        "# along the named sides of their patches; SHARING: \"shared\" where both hold the same control\n"
        "# points along it (one logical point each: edits keep it closed), \"own\" where each has its own.\n";
    for (const SharedEdge& e : edges) {
        out += std::string(featureName(e.a));
        out += ' ';
        out += kSides[e.sideA];
        out += ' ';
        out += featureName(e.b);
        out += ' ';
        out += kSides[e.sideB];
        out += ' ';
        out +=
            e.curve >= 0 ? std::string(featureName(CurveFeatureID{e.curve})) : "split:" + std::to_string(-1 - e.curve);
        out += e.sameControlPoints ? " shared\n" : " own\n";
    }
    return out;
}

}  // namespace mf
