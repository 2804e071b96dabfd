#include "engine/patch_seams.h"

#include "core/util/disjoint_sets.h"

#include <algorithm>
#include <array>
#include <map>

namespace mf {
namespace {

constexpr int kEdgeSamples = 5;      // at 0, 1/4, 1/2, 3/4, 1 along an edge
constexpr double kTolerance = 1e-7;  // of the model's bounding-box diagonal

struct Span {
    double u0, u1, v0, v1;
};

Span spanOf(const Surface<double>& s, const gpu::GpuPatch& p) {
    return {s.knotsU[static_cast<size_t>(p.spanU)], s.knotsU[static_cast<size_t>(p.spanU + 1)],
            s.knotsV[static_cast<size_t>(p.spanV)], s.knotsV[static_cast<size_t>(p.spanV + 1)]};
}

// Tessellation coordinates of the point at c along edge e (gl_TessCoord's convention).
std::array<double, 2> edgeCoordinates(int edge, double c) {
    switch (edge) {
        case 0:
            return {0, c};
        case 1:
            return {c, 0};
        case 2:
            return {1, c};
        default:
            return {c, 1};
    }
}

Vec3<double> pointAt(const Surface<double>& s, const Span& span, std::array<double, 2> t) {
    return surfacePoint(s, span.u0 + (span.u1 - span.u0) * t[0], span.v0 + (span.v1 - span.v0) * t[1]);
}

// Whether the patch's edge e lies on its surface's boundary.
bool onBoundary(const Surface<double>& s, const Span& span, int edge) {
    switch (edge) {
        case 0:
            return span.u0 == s.uStart();
        case 1:
            return span.v0 == s.vStart();
        case 2:
            return span.u1 == s.uEnd();
        default:
            return span.v1 == s.vEnd();
    }
}

struct Item {
    int patch, index;                               // index: the edge or the corner
    std::array<Vec3<double>, kEdgeSamples> points;  // a corner uses points[0]
};

bool near(const Vec3<double>& a, const Vec3<double>& b, double tolerance) {
    return std::abs(a.x - b.x) <= tolerance && std::abs(a.y - b.y) <= tolerance && std::abs(a.z - b.z) <= tolerance;
}

// Groups (of two or more) of the items that `same` joins, transitively, comparing items whose
// points[key] lie within the tolerance in x; each group lists its items in input order.
template <class Same>
std::vector<std::vector<int>> groupItems(const std::vector<Item>& items, int key, double tolerance, Same same) {
    DisjointSets sets = joinNear(
        items.size(), [&](int i) { return items[static_cast<size_t>(i)].points[static_cast<size_t>(key)].x; },
        tolerance, [&](int a, int b) { return same(items[static_cast<size_t>(a)], items[static_cast<size_t>(b)]); });
    std::vector<std::vector<int>> groups(items.size());
    for (int i = 0; i < static_cast<int>(items.size()); ++i) groups[static_cast<size_t>(sets.find(i))].push_back(i);
    std::erase_if(groups, [](const std::vector<int>& g) { return g.size() < 2; });
    return groups;
}

}  // namespace

std::vector<gpu::GpuPatchSeams> findPatchSeams(std::span<const Surface<double>> surfaces,
                                               std::span<const gpu::GpuPatch> patches) {
    gpu::GpuPatchSeams none{};
    std::fill(std::begin(none.edgePatch), std::end(none.edgePatch), -1);
    std::fill(std::begin(none.cornerPatch), std::end(none.cornerPatch), -1);
    std::vector<gpu::GpuPatchSeams> seams(patches.size(), none);

    const auto [low, high] = controlPointBounds(surfaces);
    const double tolerance = kTolerance * glm::length(high - low);

    // A collapsed edge is a point: every vertex on it takes that point's corner owner's position.
    const auto collapsed = [&](const Item& edge) {
        return near(edge.points[0], edge.points[kEdgeSamples - 1], tolerance) &&
               near(edge.points[0], edge.points[kEdgeSamples / 2], tolerance);
    };
    std::vector<Item> edges, collapsedEdges, corners;
    for (int i = 0; i < static_cast<int>(patches.size()); ++i) {
        const gpu::GpuPatch& p = patches[static_cast<size_t>(i)];
        const Surface<double>& s = surfaces[static_cast<size_t>(p.surface)];
        const Span span = spanOf(s, p);
        bool edgeOnBoundary[4];
        for (int e = 0; e < 4; ++e) {
            edgeOnBoundary[e] = onBoundary(s, span, e);
            if (!edgeOnBoundary[e]) continue;
            Item item{i, e, {}};
            for (int k = 0; k < kEdgeSamples; ++k)
                item.points[static_cast<size_t>(k)] =
                    pointAt(s, span, edgeCoordinates(e, k / double(kEdgeSamples - 1)));
            (collapsed(item) ? collapsedEdges : edges).push_back(item);
        }
        for (int c = 0; c < 4; ++c) {
            const int cu = c >> 1, cv = c & 1;
            // Corner (cu, cv) lies on edges u = cu (edge 2 cu) and v = cv (edge 1 + 2 cv).
            if (edgeOnBoundary[2 * cu] || edgeOnBoundary[1 + 2 * cv])
                corners.push_back({i, c, {pointAt(s, span, {double(cu), double(cv)})}});
        }
    }

    const auto sameEdge = [&](const Item& a, const Item& b, bool reversed) {
        for (int k = 0; k < kEdgeSamples; ++k)
            if (!near(a.points[static_cast<size_t>(k)],
                      b.points[static_cast<size_t>(reversed ? kEdgeSamples - 1 - k : k)], tolerance))
                return false;
        return true;
    };
    for (const std::vector<int>&group : groupItems(edges, kEdgeSamples / 2, tolerance, [&](const Item&a, const Item&b) {
             return sameEdge(a, b, false) || sameEdge(a, b, true);
         })) {
        const Item& owner = edges[static_cast<size_t>(group.front())];
        for (size_t k = 1; k < group.size(); ++k) {
            const Item& e = edges[static_cast<size_t>(group[k])];
            gpu::GpuPatchSeams& seam = seams[static_cast<size_t>(e.patch)];
            seam.edgePatch[e.index] = owner.patch;
            seam.edgeMap[e.index] = owner.index + (sameEdge(e, owner, false) ? 0 : 4);
        }
    }
    std::map<int, const Item*> cornerOwner;  // patch * 4 + corner: its group's owner
    for (const std::vector<int>&group : groupItems(corners, 0, tolerance, [&](const Item&a, const Item&b) {
             return near(a.points[0], b.points[0], tolerance);
         })) {
        const Item& owner = corners[static_cast<size_t>(group.front())];
        for (int k : group)
            cornerOwner[corners[static_cast<size_t>(k)].patch * 4 + corners[static_cast<size_t>(k)].index] = &owner;
        const gpu::GpuPatch& ownerPatch = patches[static_cast<size_t>(owner.patch)];
        const Span ownerSpan = spanOf(surfaces[static_cast<size_t>(ownerPatch.surface)], ownerPatch);
        for (size_t k = 1; k < group.size(); ++k) {
            const Item& c = corners[static_cast<size_t>(group[k])];
            const gpu::GpuPatch& p = patches[static_cast<size_t>(c.patch)];
            const Span span = spanOf(surfaces[static_cast<size_t>(p.surface)], p);
            // The owner's surface at the same parameters computes the same bits already.
            const bool sameParameters =
                p.surface == ownerPatch.surface &&
                ((c.index >> 1) ? span.u1 : span.u0) == ((owner.index >> 1) ? ownerSpan.u1 : ownerSpan.u0) &&
                ((c.index & 1) ? span.v1 : span.v0) == ((owner.index & 1) ? ownerSpan.v1 : ownerSpan.v0);
            if (sameParameters) continue;
            gpu::GpuPatchSeams& seam = seams[static_cast<size_t>(c.patch)];
            seam.cornerPatch[c.index] = owner.patch;
            seam.cornerMap[c.index] = owner.index;
        }
    }
    for (const Item& e : collapsedEdges) {
        // The edge's corner at 0 along it: (u, v) of edgeCoordinates(e, 0).
        const auto start = edgeCoordinates(e.index, 0);
        const auto owner = cornerOwner.find(e.patch * 4 + 2 * int(start[0]) + int(start[1]));
        if (owner == cornerOwner.end()) continue;  // a single patch's corner: nothing else is there
        seams[static_cast<size_t>(e.patch)].edgePatch[e.index] = owner->second->patch;
        seams[static_cast<size_t>(e.patch)].edgeMap[e.index] = gpu::kSeamCollapsedEdge + owner->second->index;
    }
    return seams;
}

}  // namespace mf
