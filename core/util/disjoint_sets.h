#pragma once
// Disjoint sets (union-find with path halving), and the sweep that joins items lying near one
// another: the seams' shared control points (core/model/shared_points.h), the GPU's seam owners
// (engine/patch_seams.h) and compute-grid classes (engine/compute_grid.h).

#include <algorithm>
#include <numeric>
#include <vector>

namespace mf {

class DisjointSets {
public:
    explicit DisjointSets(size_t count) : parent_(count) { std::iota(parent_.begin(), parent_.end(), 0); }
    int find(int i) {
        while (parent_[static_cast<size_t>(i)] != i) {
            int& up = parent_[static_cast<size_t>(i)];
            up = parent_[static_cast<size_t>(up)];
            i = up;
        }
        return i;
    }
    void join(int a, int b) { parent_[static_cast<size_t>(find(a))] = find(b); }

private:
    std::vector<int> parent_;
};

// Items 0..count-1 joined wherever `same(a, b)` holds for two items whose x(i) differ by at most
// `tolerance`: a sweep in x order, so only near pairs are compared (seams hold few copies).
template <class X, class Same>
DisjointSets joinNear(size_t count, X x, double tolerance, Same same) {
    std::vector<int> order(count);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return x(a) < x(b); });
    DisjointSets sets(count);
    for (size_t a = 0; a < order.size(); ++a)
        for (size_t b = a + 1; b < order.size() && x(order[b]) - x(order[a]) <= tolerance; ++b)
            if (same(order[a], order[b])) sets.join(order[a], order[b]);
    return sets;
}

}  // namespace mf
