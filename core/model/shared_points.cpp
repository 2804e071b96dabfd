#include "core/model/shared_points.h"

#include "core/util/disjoint_sets.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mf {
namespace {

struct StoredPoint {
    ControlPointRef ref;
    glm::dvec3 position;
    double weight;
};

}  // namespace

SharedPoints SharedPoints::find(const SurfaceModel* surfaces, const CurveModel* curves, double relativeTolerance) {
    SharedPoints out;
    std::vector<StoredPoint> stored;
    auto add = [&stored](ControlPointRef ref, const Vec4<double>& pw) { stored.push_back({ref, cartesian(pw), pw.w}); };
    if (surfaces)
        for (const SurfaceFeature& f : surfaces->features) {
            out.surfaceOffset_.push_back(static_cast<int>(stored.size()));
            out.surfaceCols_.push_back(f.surface.cols);
            for (int i = 0; i < f.surface.rows; ++i)
                for (int j = 0; j < f.surface.cols; ++j)
                    add({ControlPointRef::Kind::Surface, f.id, i, j}, f.surface.at(i, j));
        }
    out.surfaceOffset_.push_back(static_cast<int>(stored.size()));
    if (curves)
        for (const CurveFeature& f : curves->features) {
            out.curveOffset_.push_back(static_cast<int>(stored.size()));
            for (int j = 0; j < f.curve.numControlPoints(); ++j)
                add({ControlPointRef::Kind::Curve, f.id, 0, j}, f.curve.controlPoints[static_cast<size_t>(j)]);
        }
    out.curveOffset_.push_back(static_cast<int>(stored.size()));

    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (const StoredPoint& p : stored) lo = glm::min(lo, p.position), hi = glm::max(hi, p.position);
    const double tolerance = stored.empty() ? 0.0 : relativeTolerance * glm::length(hi - lo);

    // Every pair closer than the tolerance (Chebyshev distance) whose weights agree is one point.
    DisjointSets sets = joinNear(
        stored.size(), [&](int i) { return stored[static_cast<size_t>(i)].position.x; }, tolerance,
        [&](int a, int b) {
            const StoredPoint &p = stored[static_cast<size_t>(a)], &q = stored[static_cast<size_t>(b)];
            const glm::dvec3 d = glm::abs(q.position - p.position);
            return std::max(d.y, d.z) <= tolerance &&
                   std::abs(q.weight - p.weight) <= relativeTolerance * std::max(p.weight, q.weight);
        });

    // Number logical points in order of their first stored copy, so surfaces come first.
    std::vector<int> logicalOfRoot(stored.size(), -1);
    out.logicalOf_.resize(stored.size());
    int logicalCount = 0;
    for (size_t i = 0; i < stored.size(); ++i) {
        int& l = logicalOfRoot[static_cast<size_t>(sets.find(static_cast<int>(i)))];
        if (l < 0) l = logicalCount++;
        out.logicalOf_[i] = l;
    }
    out.firstCopy_.assign(static_cast<size_t>(logicalCount) + 1, 0);
    for (int l : out.logicalOf_) ++out.firstCopy_[static_cast<size_t>(l) + 1];
    std::partial_sum(out.firstCopy_.begin(), out.firstCopy_.end(), out.firstCopy_.begin());
    out.refs_.resize(stored.size());
    std::vector<int> fill(out.firstCopy_.begin(), out.firstCopy_.end() - 1);
    for (size_t i = 0; i < stored.size(); ++i)
        out.refs_[static_cast<size_t>(fill[static_cast<size_t>(out.logicalOf_[i])]++)] = stored[i].ref;
    return out;
}

int SharedPoints::storedIndex(const ControlPointRef& ref) const {
    if (ref.kind == ControlPointRef::Kind::Surface) {
        const int features = static_cast<int>(surfaceCols_.size());
        if (ref.feature < 0 || ref.feature >= features || ref.row < 0 || ref.col < 0 ||
            ref.col >= surfaceCols_[static_cast<size_t>(ref.feature)])
            return -1;
        const auto f = static_cast<size_t>(ref.feature);
        const int index = surfaceOffset_[f] + ref.row * surfaceCols_[f] + ref.col;
        return index < surfaceOffset_[static_cast<size_t>(ref.feature) + 1] ? index : -1;
    }
    const int features = static_cast<int>(curveOffset_.size()) - 1;
    if (ref.feature < 0 || ref.feature >= features || ref.row != 0 || ref.col < 0) return -1;
    const int index = curveOffset_[static_cast<size_t>(ref.feature)] + ref.col;
    return index < curveOffset_[static_cast<size_t>(ref.feature) + 1] ? index : -1;
}

int SharedPoints::logicalPoint(const ControlPointRef& ref) const {
    const int index = storedIndex(ref);
    return index < 0 ? -1 : logicalOf_[static_cast<size_t>(index)];
}

std::span<const ControlPointRef> SharedPoints::copies(int logical) const {
    if (logical < 0 || logical >= logicalCount()) return {};
    const auto first = static_cast<size_t>(firstCopy_[static_cast<size_t>(logical)]);
    const auto last = static_cast<size_t>(firstCopy_[static_cast<size_t>(logical) + 1]);
    return std::span<const ControlPointRef>(refs_).subspan(first, last - first);
}

}  // namespace mf
