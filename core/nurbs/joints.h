#pragma once
// C0 joints of a B-spline's representation: an interior knot of full multiplicity (the degree)
// makes the curve, or a surface in that direction, only C0 there, interpolating control point k.
// Knot refinement puts such knots where a neighbour's corner meets a side, so a fit that should
// stay smooth across them adds the C1 condition at each (The NURBS Book eq. 2.10 on both sides):
//   (dl + dr) P_k - dr P_k-1 - dl P_k+1 = 0,  dl, dr the knot spans left and right of the joint.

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

}  // namespace mf
