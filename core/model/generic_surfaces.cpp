#include "core/model/generic_surfaces.h"

#include "core/model/coons_patch.h"

#include <glm/geometric.hpp>

#include <algorithm>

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
    for (size_t k = 0; k < out.pieces.size(); ++k) out.pieces[k].s0 = joined->breaks[k], out.pieces[k].s1 = joined->breaks[k + 1];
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

glm::dvec3 boundaryPoint(const Surface<double>& s, PatchSideIndex side, double param) {
    switch (side) {
        case kBottom: return surfacePoint(s, param, s.vStart());
        case kTop: return surfacePoint(s, param, s.vEnd());
        case kLeft: return surfacePoint(s, s.uStart(), param);
        case kRight: return surfacePoint(s, s.uEnd(), param);
    }
    return {};
}

}  // namespace

Result<GenericSurfaces> buildGenericSurfaces(const GenericCurves& curves, const FaceTopology& topology) {
    if (curves.model.features.size() != static_cast<size_t>(kCurveFeatureCount))
        return Error{"the curve model has " + std::to_string(curves.model.features.size()) + " curves, expected 34"};
    GenericSurfaces out;
    out.model.comments = {"MimicFace generic face: 21 surface features, Coons patches of pieces of the 34 curves of",
                          "generic_face.zcm (assets/generic_face_surfaces.txt); shared edges are cut from the same curve"};
    struct BuiltPatch {
        Surface<double> whole;
        std::vector<SurfaceBoundary> boundaries;  // surface unset
        bool built = false;
    };
    std::vector<BuiltPatch> patches(topology.patches.size());
    for (const SurfaceTopology& st : topology.surfaces) {
        const size_t p = static_cast<size_t>(st.patch);
        const PatchTopology& patch = topology.patches[p];
        BuiltPatch& built = patches[p];
        if (!built.built) {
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
                if (!side_) return Error{"patch " + patch.name + " side " + std::to_string(k) + ": " + side_.error().message};
                sides[k] = std::move(side_->curve);
                built.boundaries.insert(built.boundaries.end(), side_->pieces.begin(), side_->pieces.end());
            }
            auto surface = coonsPatch(sides[kBottom], sides[kRight], sides[kTop], sides[kLeft], kGenericJoinTolerance);
            if (!surface) return Error{"patch " + patch.name + ": " + surface.error().message};
            built.whole = std::move(*surface);
            built.built = true;
        }
        Surface<double> surface = built.whole;
        double vLo = 0, vHi = 1;
        const int splitLine = -1 - st.patch;
        if (st.part != PatchPart::Whole) {
            auto halves = splitSurfaceV(built.whole, 0.5);
            if (!halves) return Error{"patch " + patch.name + ": " + halves.error().message};
            const bool lower = st.part == PatchPart::Lower;
            surface = lower ? std::move(halves->first) : std::move(halves->second);
            (lower ? vHi : vLo) = 0.5;
            out.boundaries.push_back({st.id, lower ? kTop : kBottom, splitLine, 0, 1, 0, 1});
        }
        for (const SurfaceBoundary& b : built.boundaries) {
            if (st.part == PatchPart::Lower && b.side == kTop) continue;
            if (st.part == PatchPart::Upper && b.side == kBottom) continue;
            const bool alongV = b.side == kLeft || b.side == kRight;
            if (auto c = clip(b, alongV ? vLo : 0.0, alongV ? vHi : 1.0)) {
                c->surface = st.id;
                out.boundaries.push_back(*c);
            }
        }
        out.model.features.push_back({st.id, std::string(featureDescription(st.id)), std::move(surface)});
    }
    return out;
}

Result<std::vector<SurfaceRegionFit>> fitGenericSurfaces(GenericSurfaces& surfaces, const ObjMesh& scan) {
    const std::vector<glm::dvec3> normals = vertexNormals(scan);
    std::vector<SurfaceRegionFit> fits;
    for (SurfaceFeature& f : surfaces.model.features) {
        auto fit = fitSurfaceInterior(f.surface, scan.vertices, normals, kGenericSurfaceFitOptions);
        if (!fit) return Error{"surface " + std::to_string(f.id) + " (" + std::string(featureName(f.id)) + "): " + fit.error().message};
        f.surface = std::move(fit->surface);
        fits.push_back({fit->pointsUsed, fit->fitted, fit->rmsBefore, fit->rmsAfter});
    }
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
            for (int k = 0; k < samples; ++k) {
                const double t = lo + (hi - lo) * k / (samples - 1);
                auto side = [t](const SurfaceBoundary& r) { return r.s0 + (t - r.t0) / (r.t1 - r.t0) * (r.s1 - r.s0); };
                e.gap = std::max(e.gap, glm::distance(boundaryPoint(sa, a.side, side(a)), boundaryPoint(sb, b.side, side(b))));
            }
            edges.push_back(e);
        }
    return edges;
}

std::string formatSharedEdges(std::span<const SharedEdge> edges) {
    static constexpr const char* kSides[] = {"bottom", "right", "top", "left"};
    std::string out =
        "# MimicFace generic face: where the 21 surfaces meet (written by mimicface build-generic).\n"
        "# SURFACE_A SIDE_A SURFACE_B SIDE_B CURVE: surface features A and B share part of curve feature\n"
        "# CURVE (or split:P, the line between the halves of patch P of generic_face_surfaces.txt)\n"
        "# along the named sides of their patches.\n";
    for (const SharedEdge& e : edges) {
        out += std::string(featureName(e.a));
        out += ' ';
        out += kSides[e.sideA];
        out += ' ';
        out += featureName(e.b);
        out += ' ';
        out += kSides[e.sideB];
        out += ' ';
        out += e.curve >= 0 ? std::string(featureName(CurveFeatureID{e.curve})) : "split:" + std::to_string(-1 - e.curve);
        out += '\n';
    }
    return out;
}

}  // namespace mf
