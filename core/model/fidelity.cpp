#include "core/model/fidelity.h"

#include "core/nurbs/curve.h"
#include "core/nurbs/iso_curve.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <thread>

namespace mf {
namespace {

// mapScanToSurfaces over chunks of the vertices on several threads (it keeps no state between
// vertices, so the chunks' feet concatenated are the single call's); vertex indices are global.
std::vector<ScanFoot> mapInParallel(const SurfaceModel& model, std::span<const glm::dvec3> vertices,
                                    std::span<const glm::dvec3> normals, const ScanMappingOptions& options,
                                    int threads) {
    const size_t n = std::min(vertices.size(), normals.size());
    const size_t chunks = std::clamp<size_t>(static_cast<size_t>(threads), 1, std::max<size_t>(1, n / 256));
    std::vector<std::vector<ScanFoot>> parts(chunks);
    std::vector<std::thread> workers;
    for (size_t c = 0; c < chunks; ++c) {
        const size_t begin = n * c / chunks, end = n * (c + 1) / chunks;
        auto work = [&, c, begin, end] {
            parts[c] = mapScanToSurfaces(model, vertices.subspan(begin, end - begin),
                                         normals.subspan(begin, end - begin), options);
            for (ScanFoot& f : parts[c]) f.vertex += static_cast<int>(begin);
        };
        if (c + 1 == chunks)
            work();  // the last chunk on this thread
        else
            workers.emplace_back(work);
    }
    for (std::thread& w : workers) w.join();
    std::vector<ScanFoot> feet;
    for (auto& p : parts) feet.insert(feet.end(), p.begin(), p.end());
    return feet;
}

// The vertices (indices into the full list) not among feet, with their positions and normals.
struct Subset {
    std::vector<int> index;
    std::vector<glm::dvec3> vertices, normals;
};

Subset notMapped(const Subset& from, const std::vector<ScanFoot>& feet) {
    std::vector<bool> mapped(from.index.size(), false);
    for (const ScanFoot& f : feet) mapped[static_cast<size_t>(f.vertex)] = true;
    Subset out;
    for (size_t k = 0; k < from.index.size(); ++k)
        if (!mapped[k])
            out.index.push_back(from.index[k]), out.vertices.push_back(from.vertices[k]),
                out.normals.push_back(from.normals[k]);
    return out;
}

}  // namespace

ScanFidelity measureScanFidelity(const SurfaceModel& model, std::span<const glm::dvec3> vertices,
                                 std::span<const glm::dvec3> normals, const ScanFidelityOptions& options,
                                 std::span<const char> cavities) {
    const int threads =
        options.threads > 0 ? options.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    ScanFidelity out;
    out.verticesTotal = static_cast<int>(vertices.size());
    out.surfaces.resize(model.features.size());

    Subset all;
    for (size_t k = 0; k < vertices.size(); ++k) {
        const glm::dvec3 n = k < normals.size() ? normals[k] : glm::dvec3(0);
        if (glm::length(n) == 0) {
            ++out.excludedNoNormal;
            continue;
        }
        if (k < cavities.size() && cavities[k]) {
            ++out.excludedCavity;
            continue;
        }
        all.index.push_back(static_cast<int>(k)), all.vertices.push_back(vertices[k]), all.normals.push_back(n);
    }
    const std::vector<ScanFoot> feet = mapInParallel(model, all.vertices, all.normals, options.mapping, threads);

    double sum2 = 0;
    std::vector<double> distances;
    std::vector<double> surfaceSum2(model.features.size(), 0);
    for (const ScanFoot& f : feet) {
        const double d2 = f.distance * f.distance;
        distances.push_back(f.distance);
        out.distances.push_back({all.index[static_cast<size_t>(f.vertex)], f.surface, f.distance});
        sum2 += d2;
        SurfaceScanFidelity& s = out.surfaces[static_cast<size_t>(f.surface)];
        ++s.vertices, surfaceSum2[static_cast<size_t>(f.surface)] += d2, s.max = std::max(s.max, f.distance);
        if (f.distance > out.max || out.maxVertex < 0)
            out.max = f.distance, out.maxVertex = all.index[static_cast<size_t>(f.vertex)], out.maxSurface = f.surface;
    }
    out.verticesUsed = static_cast<int>(feet.size());
    if (!distances.empty()) {
        const size_t k = std::min(distances.size() - 1,
                                  static_cast<size_t>(std::ceil(0.95 * static_cast<double>(distances.size()))) - 1);
        std::nth_element(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(k), distances.end());
        out.p95 = distances[k];
    }
    out.rms = feet.empty() ? 0 : std::sqrt(sum2 / static_cast<double>(feet.size()));
    for (size_t s = 0; s < out.surfaces.size(); ++s)
        if (out.surfaces[s].vertices > 0) out.surfaces[s].rms = std::sqrt(surfaceSum2[s] / out.surfaces[s].vertices);

    // The reasons, by relaxing one test at a time on the vertices still left out: those that a
    // mapping without the normal test takes failed only that; of the rest, those that one without
    // the cap takes lie inside a domain but far; what remains projects onto boundaries only.
    const Subset excluded = notMapped(all, feet);
    ScanMappingOptions anyNormal = options.mapping;
    anyNormal.minNormalCosine = -2;
    const std::vector<ScanFoot> normalOnly =
        mapInParallel(model, excluded.vertices, excluded.normals, anyNormal, threads);
    out.excludedNormal = static_cast<int>(normalOnly.size());
    const Subset rest = notMapped(excluded, normalOnly);
    ScanMappingOptions anyDistance = anyNormal;
    anyDistance.maxDistance = INFINITY;
    out.excludedFar = static_cast<int>(mapInParallel(model, rest.vertices, rest.normals, anyDistance, threads).size());
    out.excludedBeyondBoundary = static_cast<int>(rest.index.size()) - out.excludedFar;
    return out;
}

namespace {

// One side of a surface's boundary as an exact iso-curve (core/nurbs/iso_curve.h), oriented by
// the surface's counter-clockwise loop seen from its normal Su x Sv: v = vStart in +u, u = uEnd
// in +v, v = vEnd in -u, u = uStart in -v.
struct BoundarySide {
    int surface = 0;
    int side = 0;  // 0..3 as above
    Curve<double> curve;
    double loopSign = 1;
    glm::dvec3 lo{INFINITY}, hi{-INFINITY};  // the control points' box: contains the curve
    std::vector<double> t;                   // dense samples
    std::vector<glm::dvec3> points;
    double length = 0;  // of the dense polyline

    glm::dvec2 surfaceParameters(const Surface<double>& s, double at) const {
        switch (side) {
            case 0:
                return {at, s.vStart()};
            case 1:
                return {s.uEnd(), at};
            case 2:
                return {at, s.vEnd()};
            default:
                return {s.uStart(), at};
        }
    }
};

std::vector<BoundarySide> boundarySides(const SurfaceModel& model, int dense) {
    std::vector<BoundarySide> sides;
    for (size_t i = 0; i < model.features.size(); ++i) {
        const Surface<double>& s = model.features[i].surface;
        const Curve<double> curves[4] = {isoCurveAtV(s, s.vStart()), isoCurveAtU(s, s.uEnd()), isoCurveAtV(s, s.vEnd()),
                                         isoCurveAtU(s, s.uStart())};
        for (int k = 0; k < 4; ++k) {
            BoundarySide b;
            b.surface = static_cast<int>(i), b.side = k, b.curve = curves[k], b.loopSign = k < 2 ? 1.0 : -1.0;
            for (const auto& pw : b.curve.controlPoints) {
                const glm::dvec3 p = cartesian(pw);
                b.lo = glm::min(b.lo, p), b.hi = glm::max(b.hi, p);
            }
            const double t0 = b.curve.domainStart(), t1 = b.curve.domainEnd();
            for (int j = 0; j <= dense; ++j) {
                b.t.push_back(j == dense ? t1 : t0 + (t1 - t0) * j / dense);
                b.points.push_back(curvePoint(b.curve, b.t.back()));
                if (j > 0) b.length += glm::distance(b.points[b.points.size() - 2], b.points.back());
            }
            sides.push_back(std::move(b));
        }
    }
    return sides;
}

double distance2(const Curve<double>& c, double t, const glm::dvec3& q) {
    const glm::dvec3 d = curvePoint(c, t) - q;
    return glm::dot(d, d);
}

// The closest point to q on the side: the nearest dense sample, then golden-section search on the
// parameter between its neighbours (|C(t) - q|^2 is unimodal there when the sampling resolves the
// curve), then Newton on C'(t) . (C(t) - q) = 0 to polish, each step kept only if it helps.
double closestParameter(const BoundarySide& b, const glm::dvec3& q, double& bestDistance2) {
    size_t nearest = 0;
    double best = INFINITY;
    for (size_t j = 0; j < b.points.size(); ++j) {
        const glm::dvec3 d = b.points[j] - q;
        if (const double d2 = glm::dot(d, d); d2 < best) best = d2, nearest = j;
    }
    double lo = b.t[nearest > 0 ? nearest - 1 : 0], hi = b.t[std::min(nearest + 1, b.t.size() - 1)];
    constexpr double kInvPhi = 0.6180339887498949;
    double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
    double f1 = distance2(b.curve, x1, q), f2 = distance2(b.curve, x2, q);
    for (int iteration = 0; iteration < 90 && hi - lo > 0; ++iteration) {
        if (f1 < f2)
            hi = x2, x2 = x1, f2 = f1, x1 = hi - kInvPhi * (hi - lo), f1 = distance2(b.curve, x1, q);
        else
            lo = x1, x1 = x2, f1 = f2, x2 = lo + kInvPhi * (hi - lo), f2 = distance2(b.curve, x2, q);
    }
    double t = f1 < f2 ? x1 : x2, f = std::min(f1, f2);
    if (best < f) t = b.t[nearest], f = best;
    for (int iteration = 0; iteration < 4; ++iteration) {
        const auto d = curveDerivatives(b.curve, t, 2);
        const glm::dvec3 r = d[0] - q;
        const double g = glm::dot(d[1], r), h = glm::dot(d[2], r) + glm::dot(d[1], d[1]);
        if (!(h > 0)) break;
        const double next = std::clamp(t - g / h, b.curve.domainStart(), b.curve.domainEnd());
        const double fNext = distance2(b.curve, next, q);
        if (!(fNext < f)) break;
        t = next, f = fNext;
    }
    bestDistance2 = f;
    return t;
}

// Boundaries count as running along each other where their tangents are within ~26 degrees.
constexpr double kAlongCosine = 0.9;

struct SharedSample {
    double gap = 0, angleDeg = 0;
    double loopDot = 0;  // the two loop tangents' dot product: < 0 where consistently oriented
    glm::dvec3 normalA{0}, normalB{0};
};

double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
    // atan2 of |a x b| and a . b: accurate near 0 and 180 degrees, where acos is not.
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 180 / std::numbers::pi;
}

double median(std::vector<double> values) {
    if (values.empty()) return 0;
    const size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
    const double upper = values[mid];
    if (values.size() % 2 == 1) return upper;
    return (*std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid)) + upper) / 2;
}

}  // namespace

BoundaryContinuity measureBoundaryContinuity(const SurfaceModel& model, const BoundaryContinuityOptions& options) {
    const int samples = std::max(1, options.samplesPerSide);
    const std::vector<BoundarySide> sides = boundarySides(model, std::max(2, options.denseSamplesPerSide));
    const double touching = options.touchingDistance;
    std::map<std::pair<int, int>, std::vector<SharedSample>> byPair;
    BoundaryContinuity out;
    for (const BoundarySide& a : sides) {
        // A side no longer than the threshold is a collapsed edge (a triangular patch's apex):
        // no boundary to share, and its normals are limits that depend on the direction.
        if (a.length <= touching) continue;
        const Surface<double>& sa = model.features[static_cast<size_t>(a.surface)].surface;
        for (int k = 0; k < samples; ++k) {
            const double t =
                a.curve.domainStart() + (a.curve.domainEnd() - a.curve.domainStart()) * (k + 0.5) / samples;
            const glm::dvec3 q = curvePoint(a.curve, t);
            ++out.samples;
            const glm::dvec3 ta = a.loopSign * curveDerivatives(a.curve, t, 1)[1];
            if (!(glm::length(ta) > 0)) continue;
            const BoundarySide* nearest = nullptr;
            double nearestT = 0, nearest2 = touching * touching, nearestDot = 0;
            for (const BoundarySide& b : sides) {
                if (b.surface == a.surface || b.length <= touching) continue;
                const glm::dvec3 outside = glm::max(glm::max(b.lo - q, q - b.hi), glm::dvec3(0));
                if (glm::dot(outside, outside) > touching * touching) continue;
                double d2 = 0;
                const double tb = closestParameter(b, q, d2);
                // A foot at an end of the other boundary is where that boundary stops short of
                // the sample (beyond a T-junction, or the corner of a surface that meets this one
                // only at a vertex): not along it, unless the sample is on that very end.
                const double t0 = b.curve.domainStart(), t1 = b.curve.domainEnd(), end = 1e-9 * (t1 - t0);
                const double onEnd = 1e-6 * touching;
                if ((tb - t0 <= end || t1 - tb <= end) && d2 > onEnd * onEnd) continue;
                if (d2 > nearest2) continue;
                // A shared boundary runs along this one; two sides that meet at a corner at an
                // angle come as close near it but cross.
                const glm::dvec3 tangent = b.loopSign * curveDerivatives(b.curve, tb, 1)[1];
                if (!(glm::length(tangent) > 0)) continue;
                const double loopDot = glm::dot(glm::normalize(ta), glm::normalize(tangent));
                if (std::abs(loopDot) < kAlongCosine) continue;
                nearest = &b, nearestT = tb, nearest2 = d2, nearestDot = loopDot;
            }
            if (!nearest) continue;
            const Surface<double>& sb = model.features[static_cast<size_t>(nearest->surface)].surface;
            const glm::dvec2 pa = a.surfaceParameters(sa, t), pb = nearest->surfaceParameters(sb, nearestT);
            SharedSample s;
            s.gap = std::sqrt(nearest2);
            s.normalA = surfaceNormal(sa, pa.x, pa.y), s.normalB = surfaceNormal(sb, pb.x, pb.y);
            s.loopDot = nearestDot;
            const int lowSurface = std::min(a.surface, nearest->surface);
            if (lowSurface != a.surface) std::swap(s.normalA, s.normalB);  // normalA: the pair's lower surface
            byPair[{lowSurface, std::max(a.surface, nearest->surface)}].push_back(s);
        }
    }
    // Orientation per pair, by the vote of all its samples (robust to a stray one).
    std::vector<double> allAngles;
    for (auto& [key, list] : byPair) {
        double vote = 0;
        for (const SharedSample& s : list) vote += s.loopDot;
        SharedBoundaryPair pair;
        pair.a = key.first, pair.b = key.second, pair.samples = static_cast<int>(list.size());
        pair.oppositeOrientation = vote > 0;
        std::vector<double> angles;
        for (SharedSample& s : list) {
            s.angleDeg = angleDeg(s.normalA, pair.oppositeOrientation ? -s.normalB : s.normalB);
            angles.push_back(s.angleDeg), allAngles.push_back(s.angleDeg);
            pair.maxGap = std::max(pair.maxGap, s.gap), pair.maxAngleDeg = std::max(pair.maxAngleDeg, s.angleDeg);
        }
        pair.medianAngleDeg = median(angles);
        out.sharedSamples += pair.samples;
        out.g0Max = std::max(out.g0Max, pair.maxGap), out.g1MaxDeg = std::max(out.g1MaxDeg, pair.maxAngleDeg);
        out.pairs.push_back(pair);
    }
    out.g1MedianDeg = median(std::move(allAngles));
    return out;
}

}  // namespace mf
