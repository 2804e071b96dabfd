#include "core/model/knot_harmonisation.h"

#include "core/nurbs/knot_ops.h"

#include <algorithm>
#include <cmath>

namespace mf {
namespace {

struct Knot {
    double value;
    int multiplicity;
};

bool alongU(PatchSideIndex side) {
    return side == kBottom || side == kTop;
}

const std::vector<double>& sideKnots(const Surface<double>& s, PatchSideIndex side) {
    return alongU(side) ? s.knotsU : s.knotsV;
}
int sideDegree(const Surface<double>& s, PatchSideIndex side) {
    return alongU(side) ? s.degreeU : s.degreeV;
}

double toCurve(const PatchBoundary& b, double s) {
    return b.t0 + (s - b.s0) / (b.s1 - b.s0) * (b.t1 - b.t0);
}
double toSide(const PatchBoundary& b, double t) {
    return b.s0 + (t - b.t0) / (b.t1 - b.t0) * (b.s1 - b.s0);
}

// Distinct values of a sorted knot vector with their multiplicities, capped at the degree (a
// clamped end has degree + 1; a neighbour needs degree there).
std::vector<Knot> distinctKnots(const std::vector<double>& knots, int degree) {
    std::vector<Knot> out;
    for (double k : knots)
        if (!out.empty() && out.back().value == k)
            out.back().multiplicity = std::min(degree, out.back().multiplicity + 1);
        else
            out.push_back({k, 1});
    return out;
}

// The knots of record b's side within curve parameters [lo, hi], in curve parameters.
std::vector<Knot> knotsOnCurve(const Surface<double>& patch, const PatchBoundary& b, double lo, double hi,
                               double tolerance) {
    std::vector<Knot> out;
    for (const Knot& k : distinctKnots(sideKnots(patch, b.side), sideDegree(patch, b.side))) {
        const double t = toCurve(b, k.value);
        if (t >= lo - tolerance && t <= hi + tolerance) out.push_back({t, k.multiplicity});
    }
    return out;
}

// Merges knot lists (values within tolerance are one knot; the larger multiplicity wins).
void mergeInto(std::vector<Knot>& into, const std::vector<Knot>& from, double tolerance) {
    for (const Knot& k : from) {
        auto same = std::find_if(into.begin(), into.end(),
                                 [&](const Knot& o) { return std::abs(o.value - k.value) <= tolerance; });
        if (same == into.end())
            into.push_back(k);
        else
            same->multiplicity = std::max(same->multiplicity, k.multiplicity);
    }
}

// The knots (values in `existing`'s parameters, repeated by multiplicity) that `existing` lacks
// to carry `wanted`; values inside `tolerance` of an existing knot take its exact value, and the
// domain's ends are skipped (they are clamped already).
std::vector<double> knotsToInsert(const std::vector<double>& existing, int degree, const std::vector<Knot>& wanted,
                                  double tolerance) {
    const double start = existing[static_cast<size_t>(degree)],
                 end = existing[existing.size() - 1 - static_cast<size_t>(degree)];
    const std::vector<Knot> have = distinctKnots(existing, degree + 1);
    std::vector<double> out;
    for (const Knot& w : wanted) {
        if (w.value <= start + tolerance || w.value >= end - tolerance) continue;
        double value = w.value;
        int present = 0;
        for (const Knot& h : have)
            if (std::abs(h.value - w.value) <= tolerance) value = h.value, present = h.multiplicity;
        for (int k = present; k < w.multiplicity; ++k) out.push_back(value);
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

Status harmoniseKnots(std::span<Surface<double>> patches, std::span<const PatchBoundary> boundaries, int maxPasses) {
    for (const PatchBoundary& b : boundaries)
        if (b.patch < 0 || static_cast<size_t>(b.patch) >= patches.size() || b.t0 == b.t1 || b.s0 == b.s1)
            return Error{"a boundary record names no patch or has an empty range"};
    for (int pass = 0; pass < maxPasses; ++pass) {
        bool changed = false;
        for (size_t i = 0; i < boundaries.size(); ++i)
            for (size_t j = i + 1; j < boundaries.size(); ++j) {
                const PatchBoundary &a = boundaries[i], &b = boundaries[j];
                if (a.curve != b.curve || a.patch == b.patch) continue;
                const double lo = std::max(std::min(a.t0, a.t1), std::min(b.t0, b.t1));
                const double hi = std::min(std::max(a.t0, a.t1), std::max(b.t0, b.t1));
                const double tolerance = kKnotMergeTolerance * std::max(std::abs(a.t1 - a.t0), std::abs(b.t1 - b.t0));
                if (!(hi - lo > tolerance)) continue;  // touching at a corner only
                std::vector<Knot> wanted = knotsOnCurve(patches[static_cast<size_t>(a.patch)], a, lo, hi, tolerance);
                mergeInto(wanted, knotsOnCurve(patches[static_cast<size_t>(b.patch)], b, lo, hi, tolerance), tolerance);
                for (const PatchBoundary* r : {&a, &b}) {
                    Surface<double>& patch = patches[static_cast<size_t>(r->patch)];
                    std::vector<Knot> mapped;
                    for (const Knot& k : wanted) mapped.push_back({toSide(*r, k.value), k.multiplicity});
                    const std::vector<double> x = knotsToInsert(sideKnots(patch, r->side), sideDegree(patch, r->side),
                                                                mapped, kKnotMergeTolerance * std::abs(r->s1 - r->s0));
                    if (x.empty()) continue;
                    auto refined = refineSurfaceKnots<double>(patch, alongU(r->side) ? Direction::U : Direction::V, x);
                    if (!refined) return Error{"patch " + std::to_string(r->patch) + ": " + refined.error().message};
                    patch = std::move(*refined);
                    changed = true;
                }
            }
        if (!changed) return {};
    }
    return Error{"the knots of the patches do not settle in " + std::to_string(maxPasses) + " passes"};
}

Result<Curve<double>> refineCurveToBoundaries(const Curve<double>& curve, int curveId,
                                              std::span<const Surface<double>> patches,
                                              std::span<const PatchBoundary> boundaries) {
    const double tolerance = kKnotMergeTolerance * (curve.domainEnd() - curve.domainStart());
    std::vector<Knot> wanted;
    for (const PatchBoundary& b : boundaries) {
        if (b.curve != curveId) continue;
        const Surface<double>& patch = patches[static_cast<size_t>(b.patch)];
        mergeInto(wanted, knotsOnCurve(patch, b, std::min(b.t0, b.t1), std::max(b.t0, b.t1), tolerance), tolerance);
        // The record's ends break the curve's control polygon (a piece starts and ends there).
        mergeInto(wanted, {{b.t0, curve.degree}, {b.t1, curve.degree}}, tolerance);
    }
    std::sort(wanted.begin(), wanted.end(), [](const Knot& x, const Knot& y) { return x.value < y.value; });
    const std::vector<double> x = knotsToInsert(curve.knots, curve.degree, wanted, tolerance);
    return refineKnots<double>(curve, x);
}

}  // namespace mf
