#include "engine/compute_grid.h"

#include "core/util/disjoint_sets.h"

#include <algorithm>
#include <cmath>

namespace mf {
namespace {

// One direction of one surface: its knots and, per knot span, its length, steps and first sample.
struct Direction {
    const std::vector<double>* knots = nullptr;
    int degree = 0, count = 0;  // control points along it
    std::vector<double> length;
    std::vector<int> steps, firstSample;  // indexed by span
    bool nonEmpty(int k) const { return (*knots)[size_t(k)] < (*knots)[size_t(k + 1)]; }
};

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

}  // namespace

ComputeGrid planComputeGrid(std::span<const Surface<double>> surfaces, std::span<const gpu::GpuPatch> patches,
                            std::span<const gpu::GpuPatchSeams> seams, int grid) {
    // Spans as union-find nodes: surface s, direction d (0: u, 1: v), span k.
    std::vector<Direction> directions;
    std::vector<int> firstNode;
    int nodes = 0;
    for (const Surface<double>& s : surfaces)
        for (int d = 0; d < 2; ++d) {
            Direction dir{d == 0 ? &s.knotsU : &s.knotsV, d == 0 ? s.degreeU : s.degreeV, d == 0 ? s.rows : s.cols};
            dir.length.assign(size_t(dir.count), 0);
            dir.steps.assign(size_t(dir.count), 0);
            dir.firstSample.assign(size_t(dir.count), -1);
            for (int k = dir.degree; k < dir.count; ++k)
                if (dir.nonEmpty(k))
                    dir.length[size_t(k)] = spanLength(s, d, (*dir.knots)[size_t(k)], (*dir.knots)[size_t(k + 1)]);
            directions.push_back(std::move(dir));
            firstNode.push_back(nodes);
            nodes += directions.back().count;
        }
    const auto node = [&](int surface, int d, int span) { return firstNode[size_t(2 * surface + d)] + span; };

    // Spans across a seam are one class; an edge u = const runs along v and the other way round.
    DisjointSets classes(static_cast<size_t>(nodes));
    const auto spanNode = [&](int patch, int edge) {
        const gpu::GpuPatch& p = patches[size_t(patch)];
        return edge % 2 == 0 ? node(p.surface, 1, p.spanV) : node(p.surface, 0, p.spanU);
    };
    for (size_t p = 0; p < patches.size(); ++p)
        for (int e = 0; e < 4; ++e)
            if (seams[p].edgePatch[e] >= 0 && seams[p].edgeMap[e] < gpu::kSeamCollapsedEdge)
                classes.join(spanNode(int(p), e), spanNode(seams[p].edgePatch[e], seams[p].edgeMap[e] & 3));
    // Each class's longest span, and whether it holds a surface's first or last span.
    std::vector<double> classLength(static_cast<size_t>(nodes), 0);
    std::vector<char> classAtEnd(static_cast<size_t>(nodes), 0);
    for (size_t s = 0; s < surfaces.size(); ++s)
        for (int d = 0; d < 2; ++d) {
            const Direction& dir = directions[2 * s + size_t(d)];
            int first = -1, last = -1;
            for (int k = dir.degree; k < dir.count; ++k)
                if (dir.nonEmpty(k)) last = k, first = first < 0 ? k : first;
            for (int k = first; k <= last; ++k) {
                if (!dir.nonEmpty(k)) continue;
                const auto c = size_t(classes.find(node(int(s), d, k)));
                classLength[c] = std::max(classLength[c], dir.length[size_t(k)]);
                if (k == first || k == last) classAtEnd[c] = 1;
            }
        }
    const auto classSteps = [&](size_t c, double h) {
        return std::max(int(std::lround(classLength[c] / h)), int(classAtEnd[c]));
    };
    // The spacing: about grid x grid vertices per surface (their count falls as h grows).
    const auto vertexCount = [&](double h) {
        double total = 0;
        for (size_t s = 0; s < surfaces.size(); ++s) {
            double samples[2] = {1, 1};
            for (int d = 0; d < 2; ++d) {
                const Direction& dir = directions[2 * s + size_t(d)];
                for (int k = dir.degree; k < dir.count; ++k)
                    if (dir.nonEmpty(k)) samples[d] += classSteps(size_t(classes.find(node(int(s), d, k))), h);
            }
            total += samples[0] * samples[1];
        }
        return total;
    };
    const double wanted = double(surfaces.size()) * grid * grid;
    double low = 1e-9, high = 1e9;  // in the model's units
    for (int i = 0; i < 100 && high / low > 1 + 1e-9; ++i) {
        const double h = std::sqrt(low * high);
        (vertexCount(h) > wanted ? low : high) = h;
    }

    ComputeGrid out;
    for (size_t s = 0; s < surfaces.size(); ++s) {
        SurfaceGrid g;
        for (int d = 0; d < 2; ++d) {
            Direction& dir = directions[2 * s + size_t(d)];
            std::vector<double>& samples = d == 0 ? g.u : g.v;
            samples.push_back((*dir.knots)[size_t(dir.degree)]);
            for (int k = dir.degree; k < dir.count; ++k) {
                if (!dir.nonEmpty(k)) continue;
                const double a = (*dir.knots)[size_t(k)], b = (*dir.knots)[size_t(k + 1)];
                const int n = classSteps(size_t(classes.find(node(int(s), d, k))), high);
                dir.steps[size_t(k)] = n;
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
        const double at = (*dir.knots)[size_t(step == 0 ? span : span + 1)];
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
    return out;
}

}  // namespace mf
