#pragma once
// C0 joints of a B-spline's representation: an interior knot of full multiplicity (the degree)
// makes the curve, or a surface in that direction, only C0 there, interpolating control point k.
// Knot refinement puts such knots where a neighbour's corner meets a side, so a fit that should
// stay smooth across them adds the C1 condition at each (The NURBS Book eq. 2.10 on both sides):
//   (dl + dr) P_k - dr P_k-1 - dl P_k+1 = 0,  dl, dr the knot spans left and right of the joint.

#include <array>
#include <span>
#include <vector>

namespace mf {

struct C0Joint {
    int index = 0;               // the control point at the joint; its neighbours are index - 1 and index + 1
    double left = 0, right = 0;  // the knot spans beside it: dl, dr
};

// The joints of a clamped knot vector of `count` control points.
inline std::vector<C0Joint> c0Joints(std::span<const double> knots, int degree, int count) {
    std::vector<C0Joint> out;
    for (int k = 1; k + 1 < count; ++k) {
        const double x = knots[static_cast<size_t>(k + 1)];
        if (knots[static_cast<size_t>(k + degree)] != x) continue;  // knots k+1 .. k+degree equal
        const double dl = x - knots[static_cast<size_t>(k)], dr = knots[static_cast<size_t>(k + degree + 1)] - x;
        if (dl > 0 && dr > 0) out.push_back({k, dl, dr});
    }
    return out;
}

// Calls row(a, b, c, ca, cb, cc) for every C1 condition of a surface's rows x cols control net:
// for each joint in u (then in v) and each line of the other direction, the three control points
// (row, col) a, b, c across the joint and their coefficients, ca a + cb b + cc c = 0.
template <class Row>
void forEachC1Row(std::span<const double> knotsU, int degreeU, std::span<const double> knotsV, int degreeV, int rows,
                  int cols, Row&& row) {
    for (int dir = 0; dir < 2; ++dir) {
        const int other = dir == 0 ? cols : rows;
        for (const C0Joint& jt : dir == 0 ? c0Joints(knotsU, degreeU, rows) : c0Joints(knotsV, degreeV, cols))
            for (int o = 0; o < other; ++o) {
                auto at = [&](int i) { return dir == 0 ? std::array<int, 2>{i, o} : std::array<int, 2>{o, i}; };
                const double sum = jt.left + jt.right;
                row(at(jt.index - 1), at(jt.index), at(jt.index + 1), -jt.right / sum, 1.0, -jt.left / sum);
            }
    }
}

}  // namespace mf
