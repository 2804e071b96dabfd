#include "core/edit/soft_selection.h"

#include "core/util/disjoint_sets.h"
#include "core/util/format.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace mf {

const char* falloffName(Falloff f) {
    switch (f) {
        case Falloff::Smooth:
            return "smooth";
        case Falloff::Sphere:
            return "sphere";
        case Falloff::Root:
            return "root";
        case Falloff::Linear:
            return "linear";
        case Falloff::Sharp:
            return "sharp";
        case Falloff::Constant:
            return "constant";
    }
    return "smooth";
}

std::optional<Falloff> falloffFromName(std::string_view name) {
    for (Falloff f : kFalloffs)
        if (name == falloffName(f)) return f;
    return std::nullopt;
}

double falloffWeight(Falloff f, double distance, double radius) {
    if (!(distance < radius)) return 0.0;
    const double t = 1.0 - std::max(distance, 0.0) / radius;
    switch (f) {
        case Falloff::Smooth:
            return t * t * (3.0 - 2.0 * t);
        case Falloff::Sphere:
            return std::sqrt(t * (2.0 - t));
        case Falloff::Root:
            return std::sqrt(t);
        case Falloff::Linear:
            return t;
        case Falloff::Sharp:
            return t * t;
        case Falloff::Constant:
            return 1.0;
    }
    return t;
}

Status checkSoftRadius(double radius) {
    if (std::isfinite(radius) && radius > 0) return {};
    return Error{"soft selection radius " + formatNumber(radius) + " refused: it must be finite and > 0 cm"};
}

SurfaceGraph SurfaceGraph::build(const FaceDocument& document, std::span<const std::pair<int, int>> creases) {
    const auto isCrease = [&](int a, int b) {
        return std::any_of(creases.begin(), creases.end(), [&](const std::pair<int, int>& c) {
            return (c.first == a && c.second == b) || (c.first == b && c.second == a);
        });
    };
    SurfaceGraph g;
    const int count = document.logicalCount();
    g.plainNode_.resize(static_cast<size_t>(count));
    g.creaseNodes_.resize(static_cast<size_t>(count));
    // Per point, its surfaces grouped into sides: surfaces stay together unless they form a crease.
    std::vector<std::vector<std::pair<int, int>>> sideOf(static_cast<size_t>(count));  // (surface, node)
    for (int p = 0; p < count; ++p) {
        std::vector<int> surfaces;
        for (const ControlPointRef& ref : document.copies(p))
            if (ref.kind == ControlPointRef::Kind::Surface &&
                std::find(surfaces.begin(), surfaces.end(), ref.feature) == surfaces.end())
                surfaces.push_back(ref.feature);
        g.plainNode_[static_cast<size_t>(p)] = static_cast<int>(g.nodes_.size());
        DisjointSets sides(surfaces.size());
        for (size_t a = 0; a < surfaces.size(); ++a)
            for (size_t b = a + 1; b < surfaces.size(); ++b)
                if (!isCrease(surfaces[a], surfaces[b])) sides.join(static_cast<int>(a), static_cast<int>(b));
        std::vector<int> nodeOfRoot(surfaces.size(), -1);
        for (size_t a = 0; a < surfaces.size(); ++a) {
            const int root = sides.find(static_cast<int>(a));
            if (nodeOfRoot[static_cast<size_t>(root)] < 0) {
                nodeOfRoot[static_cast<size_t>(root)] = static_cast<int>(g.nodes_.size());
                g.nodes_.push_back({p, surfaces[a]});
            }
            sideOf[static_cast<size_t>(p)].emplace_back(surfaces[a], nodeOfRoot[static_cast<size_t>(root)]);
        }
        if (surfaces.empty()) g.nodes_.push_back({p, -1});  // a curve point no surface holds
        const int nodes = static_cast<int>(g.nodes_.size()) - g.plainNode_[static_cast<size_t>(p)];
        for (int k = 0; nodes > 1 && k < nodes; ++k)
            g.creaseNodes_[static_cast<size_t>(p)].push_back(g.plainNode_[static_cast<size_t>(p)] + k);
    }
    g.neighbours_.resize(g.nodes_.size());
    g.crossNeighbours_.resize(static_cast<size_t>(count));
    const auto nodeOn = [&](int p, int surface) {
        for (const auto& [s, node] : sideOf[static_cast<size_t>(p)])
            if (s == surface) return node;
        return g.plainNode_[static_cast<size_t>(p)];
    };
    const auto link = [](std::vector<std::vector<int>>& adjacency, int a, int b) {
        if (a == b) return;
        if (std::find(adjacency[static_cast<size_t>(a)].begin(), adjacency[static_cast<size_t>(a)].end(), b) !=
            adjacency[static_cast<size_t>(a)].end())
            return;
        adjacency[static_cast<size_t>(a)].push_back(b);
        adjacency[static_cast<size_t>(b)].push_back(a);
    };
    if (const SurfaceModel* model = document.surfaces())
        for (size_t s = 0; s < model->features.size(); ++s) {
            const Surface<double>& net = model->features[s].surface;
            const auto logical = [&](int i, int j) {
                return document.logicalPoint({ControlPointRef::Kind::Surface, static_cast<int>(s), i, j});
            };
            for (int i = 0; i < net.rows; ++i)
                for (int j = 0; j < net.cols; ++j) {
                    const int p = logical(i, j);
                    for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{0, 1}}) {
                        if (i + di >= net.rows || j + dj >= net.cols) continue;
                        const int q = logical(i + di, j + dj);
                        if (p < 0 || q < 0 || p == q) continue;
                        link(g.neighbours_, nodeOn(p, static_cast<int>(s)), nodeOn(q, static_cast<int>(s)));
                        link(g.crossNeighbours_, p, q);
                    }
                }
        }
    if (const CurveModel* curves = document.curves())
        for (size_t c = 0; c < curves->features.size(); ++c)
            for (int k = 0; k + 1 < curves->features[c].curve.numControlPoints(); ++k) {
                const int p = document.logicalPoint({ControlPointRef::Kind::Curve, static_cast<int>(c), 0, k});
                const int q = document.logicalPoint({ControlPointRef::Kind::Curve, static_cast<int>(c), 0, k + 1});
                if (p < 0 || q < 0 || p == q) continue;
                link(g.crossNeighbours_, p, q);
                // A curve along a crease would join its sides: its points are linked by the nets.
                if (g.creaseNodes_[static_cast<size_t>(p)].empty() && g.creaseNodes_[static_cast<size_t>(q)].empty())
                    link(g.neighbours_, g.plainNode_[static_cast<size_t>(p)], g.plainNode_[static_cast<size_t>(q)]);
            }
    return g;
}

std::vector<std::pair<int, double>> SurfaceGraph::within(std::span<const int> sources,
                                                         std::span<const glm::dvec3> positions, double radius,
                                                         bool crossesCreases) const {
    const std::vector<std::vector<int>>& adjacency = crossesCreases ? crossNeighbours_ : neighbours_;
    const auto logicalOf = [&](int node) { return crossesCreases ? node : nodes_[static_cast<size_t>(node)].logical; };
    std::vector<double> distance(adjacency.size(), std::numeric_limits<double>::infinity());
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    for (int p : sources) {
        std::vector<int> starts;
        if (crossesCreases)
            starts = {p};
        else if (!creaseNodes_[static_cast<size_t>(p)].empty())
            starts = creaseNodes_[static_cast<size_t>(p)];
        else
            starts = {plainNode_[static_cast<size_t>(p)]};
        for (int n : starts)
            if (distance[static_cast<size_t>(n)] > 0) distance[static_cast<size_t>(n)] = 0, queue.emplace(0.0, n);
    }
    std::vector<double> best(positions.size(), std::numeric_limits<double>::infinity());
    while (!queue.empty()) {
        const auto [d, n] = queue.top();
        queue.pop();
        if (d > distance[static_cast<size_t>(n)]) continue;
        const int p = logicalOf(n);
        best[static_cast<size_t>(p)] = std::min(best[static_cast<size_t>(p)], d);
        for (int m : adjacency[static_cast<size_t>(n)]) {
            const double next =
                d + glm::distance(positions[static_cast<size_t>(p)], positions[static_cast<size_t>(logicalOf(m))]);
            if (next < radius && next < distance[static_cast<size_t>(m)]) {
                distance[static_cast<size_t>(m)] = next;
                queue.emplace(next, m);
            }
        }
    }
    std::vector<std::pair<int, double>> out;
    for (size_t p = 0; p < best.size(); ++p)
        if (std::isfinite(best[p])) out.emplace_back(static_cast<int>(p), best[p]);
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    return out;
}

std::vector<std::pair<int, double>> softWeights(const SurfaceGraph& graph, const FaceDocument& document,
                                                std::span<const int> targets, const SoftSelection& soft) {
    std::vector<std::pair<int, double>> out;
    const std::vector<glm::dvec3> positions = document.logicalPositions();
    for (const auto& [p, d] : graph.within(targets, positions, soft.radius, soft.crossesCreases)) {
        const bool target = std::find(targets.begin(), targets.end(), p) != targets.end();
        const double w = target ? 1.0 : falloffWeight(soft.falloff, d, soft.radius);
        if (w > 0) out.emplace_back(p, w);
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace mf
