#include "engine/compute_grid.h"

#include "core/util/disjoint_sets.h"

#include <algorithm>
#include <cmath>

namespace mf {
namespace {

// One direction of one surface: its knots and, per knot span, its length, class, steps and first
// sample.
struct Direction {
    const std::vector<double>* knots = nullptr;
    int degree = 0, count = 0;  // control points along it
    int firstNode = 0;          // of its spans among all directions' spans
    std::vector<double> length;
    std::vector<int> spanClass, steps, firstSample;  // indexed by span
    bool nonEmpty(int k) const { return (*knots)[size_t(k)] < (*knots)[size_t(k + 1)]; }
    double knot(int k) const { return (*knots)[size_t(k)]; }
};
using Directions = std::vector<Direction>;  // surface s, direction d (0: u, 1: v) at 2 s + d

constexpr int kIsolines = 5;  // across the surface, where a span's length is measured
constexpr int kChords = 4;    // per span and isoline

// The longest of the span's isolines (along direction d, at kIsolines parameters across), by chords.
double spanLength(const Surface<double>& s, int d, double a, double b) {
    const double start = d == 0 ? s.vStart() : s.uStart(), end = d == 0 ? s.vEnd() : s.uEnd();
    double longest = 0;
    for (int l = 0; l < kIsolines; ++l) {
        const double across = start + (end - start) * l / (kIsolines - 1);
        const auto at = [&](double t) { return d == 0 ? surfacePoint(s, t, across) : surfacePoint(s, across, t); };
        double length = 0;
        Vec3<double> previous = at(a);
        for (int c = 1; c <= kChords; ++c) {
            const Vec3<double> next = at(a + (b - a) * c / kChords);
            length += glm::length(next - previous);
            previous = next;
        }
        longest = std::max(longest, length);
    }
    return longest;
}

Directions measureSpans(std::span<const Surface<double>> surfaces) {
    Directions directions;
    int nodes = 0;
    for (const Surface<double>& s : surfaces)
        for (int d = 0; d < 2; ++d) {
            Direction dir{d == 0 ? &s.knotsU : &s.knotsV, d == 0 ? s.degreeU : s.degreeV, d == 0 ? s.rows : s.cols,
                          nodes};
            dir.length.assign(size_t(dir.count), 0);
            dir.spanClass.assign(size_t(dir.count), -1);
            dir.steps.assign(size_t(dir.count), 0);
            dir.firstSample.assign(size_t(dir.count), -1);
            for (int k = dir.degree; k < dir.count; ++k)
                if (dir.nonEmpty(k)) dir.length[size_t(k)] = spanLength(s, d, dir.knot(k), dir.knot(k + 1));
            nodes += dir.count;
            directions.push_back(std::move(dir));
        }
    return directions;
}

// The span classes: each class's longest span, and whether it holds a surface's first or last span
// (which must have a step).
struct SpanClasses {
    std::vector<double> length;
    std::vector<char> atEnd;
    int steps(int c, double h) const {
        return std::max(int(std::lround(length[size_t(c)] / h)), int(atEnd[size_t(c)]));
    }
};

// Spans across a seam are one class; an edge u = const runs along v and the other way round.
SpanClasses classifySpans(Directions& directions, std::span<const gpu::GpuPatch> patches,
                          std::span<const gpu::GpuPatchSeams> seams) {
    const size_t nodes = size_t(directions.back().firstNode + directions.back().count);
    DisjointSets sets(nodes);
    const auto spanNode = [&](int patch, int edge) {
        const gpu::GpuPatch& p = patches[size_t(patch)];
        const Direction& dir = directions[size_t(2 * p.surface + (edge % 2 == 0 ? 1 : 0))];
        return dir.firstNode + (edge % 2 == 0 ? p.spanV : p.spanU);
    };
    for (size_t p = 0; p < patches.size(); ++p)
        for (int e = 0; e < 4; ++e)
            if (seams[p].edgePatch[e] >= 0 && seams[p].edgeMap[e] < gpu::kSeamCollapsedEdge)
                sets.join(spanNode(int(p), e), spanNode(seams[p].edgePatch[e], seams[p].edgeMap[e] & 3));
    SpanClasses classes{std::vector<double>(nodes, 0), std::vector<char>(nodes, 0)};
    for (Direction& dir : directions) {
        int first = -1, last = -1;
        for (int k = dir.degree; k < dir.count; ++k)
            if (dir.nonEmpty(k)) last = k, first = first < 0 ? k : first;
        for (int k = std::max(first, 0); k <= last; ++k) {
            if (!dir.nonEmpty(k)) continue;
            const int c = dir.spanClass[size_t(k)] = sets.find(dir.firstNode + k);
            classes.length[size_t(c)] = std::max(classes.length[size_t(c)], dir.length[size_t(k)]);
            if (k == first || k == last) classes.atEnd[size_t(c)] = 1;
        }
    }
    return classes;
}

// The spacing that gives about `wanted` vertices in all (their count falls as h grows).
double chooseSpacing(const Directions& directions, const SpanClasses& classes, double wanted) {
    const auto vertexCount = [&](double h) {
        double total = 0;
        for (size_t s = 0; s < directions.size(); s += 2) {
            double samples[2] = {1, 1};
            for (int d = 0; d < 2; ++d) {
                const Direction& dir = directions[s + size_t(d)];
                for (int k = dir.degree; k < dir.count; ++k)
                    if (dir.nonEmpty(k)) samples[d] += classes.steps(dir.spanClass[size_t(k)], h);
            }
            total += samples[0] * samples[1];
        }
        return total;
    };
    double low = 1e-9, high = 1e9;  // in the model's units
    for (int i = 0; i < 100 && high / low > 1 + 1e-9; ++i) {
        const double h = std::sqrt(low * high);
        (vertexCount(h) > wanted ? low : high) = h;
    }
    return high;
}

// Every surface's samples at spacing h, recording each span's steps and first sample.
ComputeGrid layGrids(Directions& directions, const SpanClasses& classes, double h) {
    ComputeGrid out;
    out.spacing = h;
    for (size_t s = 0; s < directions.size(); s += 2) {
        SurfaceGrid g;
        for (int d = 0; d < 2; ++d) {
            Direction& dir = directions[s + size_t(d)];
            std::vector<double>& samples = d == 0 ? g.u : g.v;
            samples.push_back(dir.knot(dir.degree));
            for (int k = dir.degree; k < dir.count; ++k) {
                if (!dir.nonEmpty(k)) continue;
                const double a = dir.knot(k), b = dir.knot(k + 1);
                const int n = dir.steps[size_t(k)] = classes.steps(dir.spanClass[size_t(k)], h);
                if (n == 0) continue;
                if (samples.back() != a) samples.push_back(a);  // after a span without steps
                dir.firstSample[size_t(k)] = int(samples.size()) - 1;
                for (int i = 1; i <= n; ++i) samples.push_back(i == n ? b : a + (b - a) * i / n);
            }
        }
        g.firstVertex = out.vertexCount;
        out.vertexCount += int(g.u.size() * g.v.size());
        out.surfaces.push_back(std::move(g));
    }
    return out;
}

// The copies that give a seam's vertices their owner's positions (engine/patch_seams.h).
void addSeamCopies(ComputeGrid& out, const Directions& directions, std::span<const gpu::GpuPatch> patches,
                   std::span<const gpu::GpuPatchSeams> seams) {
    // The grid vertex at (i, j) samples of a surface; -1 where it has no such sample.
    const auto vertex = [&](int surface, int i, int j) {
        const SurfaceGrid& g = out.surfaces[size_t(surface)];
        return i < 0 || j < 0 ? -1 : g.firstVertex + i * int(g.v.size()) + j;
    };
    // Sample index of the point at step `step` of span `span` (counted from its start), -1 if none;
    // the span's start or end is also found from a neighbour with steps.
    const auto sample = [&](int surface, int d, int span, int step) {
        const Direction& dir = directions[size_t(2 * surface + d)];
        const std::vector<double>& samples = d == 0 ? out.surfaces[size_t(surface)].u : out.surfaces[size_t(surface)].v;
        const int n = dir.steps[size_t(span)];
        if (n > 0) return dir.firstSample[size_t(span)] + step;
        const double at = dir.knot(step == 0 ? span : span + 1);
        const auto it = std::lower_bound(samples.begin(), samples.end(), at);
        return it != samples.end() && *it == at ? int(it - samples.begin()) : -1;
    };
    const auto steps = [&](int surface, int d, int span) {
        return directions[size_t(2 * surface + d)].steps[size_t(span)];
    };
    const auto spanEnd = [&](int surface, int d, int span) {
        return sample(surface, d, span, std::max(steps(surface, d, span), 1));
    };
    // The vertex at step k along edge e of a patch (gl_TessCoord's edge order), and at a corner.
    const auto edgeVertex = [&](int patch, int edge, int k) {
        const gpu::GpuPatch& p = patches[size_t(patch)];
        const int s = p.surface;
        if (edge % 2 == 0)  // u = const, along v
            return vertex(s, edge == 0 ? sample(s, 0, p.spanU, 0) : spanEnd(s, 0, p.spanU), sample(s, 1, p.spanV, k));
        return vertex(s, sample(s, 0, p.spanU, k), edge == 1 ? sample(s, 1, p.spanV, 0) : spanEnd(s, 1, p.spanV));
    };
    const auto cornerVertex = [&](int patch, int corner) {
        const gpu::GpuPatch& p = patches[size_t(patch)];
        return vertex(p.surface, (corner >> 1) ? spanEnd(p.surface, 0, p.spanU) : sample(p.surface, 0, p.spanU, 0),
                      (corner & 1) ? spanEnd(p.surface, 1, p.spanV) : sample(p.surface, 1, p.spanV, 0));
    };
    const auto copy = [&](int to, int from) {
        if (to >= 0 && from >= 0 && to != from) out.seamCopies.push_back({to, from});
    };
    for (size_t p = 0; p < patches.size(); ++p) {
        const gpu::GpuPatchSeams& seam = seams[p];
        for (int c = 0; c < 4; ++c)
            if (seam.cornerPatch[c] >= 0)
                copy(cornerVertex(int(p), c), cornerVertex(seam.cornerPatch[c], seam.cornerMap[c]));
        for (int e = 0; e < 4; ++e) {
            if (seam.edgePatch[e] < 0) continue;
            const gpu::GpuPatch& own = patches[p];
            const int n = e % 2 == 0 ? steps(own.surface, 1, own.spanV) : steps(own.surface, 0, own.spanU);
            const int map = seam.edgeMap[e];
            for (int k = 0; k <= n; ++k) {
                if (map >= gpu::kSeamCollapsedEdge)
                    copy(edgeVertex(int(p), e, k), cornerVertex(seam.edgePatch[e], map - gpu::kSeamCollapsedEdge));
                else if (k > 0 && k < n)  // the ends are corners
                    copy(edgeVertex(int(p), e, k), edgeVertex(seam.edgePatch[e], map & 3, map >= 4 ? n - k : k));
            }
        }
    }
}

}  // namespace

ComputeGrid planComputeGrid(std::span<const Surface<double>> surfaces, std::span<const gpu::GpuPatch> patches,
                            std::span<const gpu::GpuPatchSeams> seams, int grid) {
    Directions directions = measureSpans(surfaces);
    const SpanClasses classes = classifySpans(directions, patches, seams);
    const double h = chooseSpacing(directions, classes, double(surfaces.size()) * grid * grid);
    ComputeGrid out = layGrids(directions, classes, h);
    addSeamCopies(out, directions, patches, seams);
    return out;
}

std::vector<double> ladderSpacings(std::span<const Surface<double>> surfaces, std::span<const gpu::GpuPatch> patches,
                                   std::span<const gpu::GpuPatchSeams> seams) {
    Directions directions = measureSpans(surfaces);
    const SpanClasses classes = classifySpans(directions, patches, seams);
    std::vector<double> out;
    for (int grid : kComputeGridLadder) out.push_back(chooseSpacing(directions, classes, double(surfaces.size()) * grid * grid));
    return out;
}

int adaptiveComputeGrid(std::span<const double> spacings, double pixelsPerUnit, double edgePixels, int current) {
    const std::span<const int> ladder(kComputeGridLadder);
    for (size_t k = 0; k < ladder.size() && k < spacings.size(); ++k)
        if (ladder[k] == current && spacings[k] * pixelsPerUnit <= 1.1 * edgePixels &&
            spacings[k] * pixelsPerUnit >= edgePixels / 1.5)
            return current;
    for (size_t k = 0; k < ladder.size() && k < spacings.size(); ++k)
        if (spacings[k] * pixelsPerUnit <= edgePixels) return ladder[k];
    return ladder.back();
}

}  // namespace mf
