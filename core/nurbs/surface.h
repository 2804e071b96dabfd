#pragma once
// Rational tensor-product B-spline (NURBS) surfaces: validation, points, partial derivatives up to
// total order 2 (The NURBS Book A3.6 on the homogeneous surface, then A4.4) and unit normals.
//
// Layout: rows x cols control points, row-major; control point (i, j) is controlPoints[i * cols + j],
// i runs along u (knotsU, degreeU), j along v. This is the ZSM layout (`r` rows = u, `c` columns = v).
//
// Tangent-plane convention: the normal is N = (dS/du x dS/dv) / |dS/du x dS/dv|, right-handed. For
// S(u, v) = (u, v, 0) it is +z. The generic face orients u and v so that N points out of the face.
// Where dS/du x dS/dv vanishes (a collapsed edge or corner, e.g. a triangular patch; see
// normalIsDegenerate), the normal is taken at a parameter nudged towards the domain centre by 1e-7
// of its range (float: 1e-4), the limit of the normal at such points to that accuracy.

#include "core/nurbs/basis.h"
#include "core/nurbs/homogeneous.h"
#include "core/nurbs/knots.h"

#include <algorithm>
#include <array>
#include <limits>
#include <span>
#include <utility>
#include <vector>

namespace mf {

template <class T>
struct Surface {
    int degreeU = 3;
    int degreeV = 3;
    std::vector<T> knotsU;               // rows + degreeU + 1 values
    std::vector<T> knotsV;               // cols + degreeV + 1 values
    int rows = 0;                        // control points along u
    int cols = 0;                        // control points along v
    std::vector<Vec4<T>> controlPoints;  // homogeneous, row-major

    Vec4<T>& at(int i, int j) { return controlPoints[static_cast<size_t>(i) * cols + j]; }
    const Vec4<T>& at(int i, int j) const { return controlPoints[static_cast<size_t>(i) * cols + j]; }
    T uStart() const { return knotsU[static_cast<size_t>(degreeU)]; }
    T uEnd() const { return knotsU[static_cast<size_t>(rows)]; }
    T vStart() const { return knotsV[static_cast<size_t>(degreeV)]; }
    T vEnd() const { return knotsV[static_cast<size_t>(cols)]; }
};

// The same surface in another scalar type (e.g. the float twin of a double reference).
template <class To, class From>
Surface<To> castSurface(const Surface<From>& s) {
    Surface<To> out;
    out.degreeU = s.degreeU;
    out.degreeV = s.degreeV;
    out.rows = s.rows;
    out.cols = s.cols;
    out.knotsU.assign(s.knotsU.begin(), s.knotsU.end());
    out.knotsV.assign(s.knotsV.begin(), s.knotsV.end());
    for (const auto& p : s.controlPoints) out.controlPoints.push_back(Vec4<To>(p));
    return out;
}

template <class T>
Status validateSurface(const Surface<T>& s) {
    if (s.rows < 1 || s.cols < 1 || s.controlPoints.size() != static_cast<size_t>(s.rows) * static_cast<size_t>(s.cols))
        return Error{"the control net holds " + std::to_string(s.controlPoints.size()) +
                     " points, not rows x cols = " + std::to_string(s.rows) + " x " + std::to_string(s.cols)};
    if (Status k = validateKnots<T>(s.knotsU, s.degreeU, s.rows); !k) return Error{"u knots: " + k.message()};
    if (Status k = validateKnots<T>(s.knotsV, s.degreeV, s.cols); !k) return Error{"v knots: " + k.message()};
    const int cols = s.cols;
    return validateControlPoints<T>(s.controlPoints, [cols](size_t i) {
        return "control point (" + std::to_string(i / cols) + "," + std::to_string(i % cols) + ")";
    });
}

// derivs[k][l] = d^(k+l) S / du^k dv^l for k + l <= order (order is clamped to kMaxDerivative;
// u and v to the domain).
template <class T>
using SurfaceDerivs = std::array<std::array<Vec3<T>, kMaxDerivative + 1>, kMaxDerivative + 1>;

template <class T>
SurfaceDerivs<T> surfaceDerivatives(const Surface<T>& s, T u, T v, int order) {
    order = std::clamp(order, 0, kMaxDerivative);
    u = clampToDomain(u, s.uStart(), s.uEnd());
    v = clampToDomain(v, s.vStart(), s.vEnd());
    const int p = s.degreeU, q = s.degreeV;
    const int spanU = findSpan<T>(s.knotsU, p, u);
    const int spanV = findSpan<T>(s.knotsV, q, v);
    BasisDerivs<T> nu, nv;
    basisDerivatives<T>(s.knotsU, spanU, u, p, order, nu);
    basisDerivatives<T>(s.knotsV, spanV, v, q, order, nv);

    // Homogeneous derivatives A[k][l] (The NURBS Book A3.6).
    std::array<std::array<Vec4<T>, kMaxDerivative + 1>, kMaxDerivative + 1> a{};
    for (int k = 0; k <= order; ++k) {
        Vec4<T> temp[kMaxOrder];
        for (int sv = 0; sv <= q; ++sv) {
            temp[sv] = Vec4<T>(0);
            for (int r = 0; r <= p; ++r) temp[sv] += nu[k][r] * s.at(spanU - p + r, spanV - q + sv);
        }
        for (int l = 0; l <= order - k; ++l)
            for (int sv = 0; sv <= q; ++sv) a[k][l] += nv[l][sv] * temp[sv];
    }

    // Rational derivatives (The NURBS Book eq. 4.20, A4.4).
    SurfaceDerivs<T> skl{};
    for (int k = 0; k <= order; ++k) {
        for (int l = 0; l <= order - k; ++l) {
            Vec3<T> v3(a[k][l]);
            for (int j = 1; j <= l; ++j) v3 -= T(kBinomial[l][j]) * a[0][j].w * skl[k][l - j];
            for (int i = 1; i <= k; ++i) {
                v3 -= T(kBinomial[k][i]) * a[i][0].w * skl[k - i][l];
                Vec3<T> v2(0);
                for (int j = 1; j <= l; ++j) v2 += T(kBinomial[l][j]) * a[i][j].w * skl[k - i][l - j];
                v3 -= T(kBinomial[k][i]) * v2;
            }
            skl[k][l] = v3 / a[0][0].w;
        }
    }
    return skl;
}

template <class T>
Vec3<T> surfacePoint(const Surface<T>& s, T u, T v) {
    return surfaceDerivatives(s, u, v, 0)[0][0];
}

// The bounding box (low, high corners) of the surfaces' control points; none: an empty box.
template <class T>
std::pair<Vec3<T>, Vec3<T>> controlPointBounds(std::span<const Surface<T>> surfaces) {
    Vec3<T> lo(std::numeric_limits<T>::infinity()), hi(-std::numeric_limits<T>::infinity());
    for (const Surface<T>& s : surfaces)
        for (const auto& p : s.controlPoints) {
            lo = glm::min(lo, cartesian(p));
            hi = glm::max(hi, cartesian(p));
        }
    return {lo, hi};
}

// The diagonal of the control points' bounding box: the surface's size, for absolute tolerances.
template <class T>
T controlNetDiagonal(const Surface<T>& s) {
    const auto [lo, hi] = controlPointBounds(std::span(&s, 1));
    return glm::length(hi - lo);
}

// When du x dv gives no direction: du and dv (nearly) parallel, or either of them no longer than
// rounding noise (at a collapsed edge a derivative is a sum of terms that cancel, and what
// remains, though not zero, points anywhere). du2 = |du|^2 uRange^2 and dv2 = |dv|^2 vRange^2
// are the derivatives' squared lengths over the whole domain, compared with the net's size.
template <class T>
bool normalIsDegenerate(T cross2, T du2, T dv2, T uRange2, T vRange2, T diagonal2) {
    constexpr T relative = T(64) * std::numeric_limits<T>::epsilon();
    const T absolute2 = std::sqrt(std::numeric_limits<T>::epsilon()) * std::sqrt(std::numeric_limits<T>::epsilon());
    return !(cross2 > relative * relative * du2 * dv2) || !(du2 * uRange2 > absolute2 * diagonal2) ||
           !(dv2 * vRange2 > absolute2 * diagonal2);
}

template <class T>
Vec3<T> surfaceNormal(const Surface<T>& s, T u, T v) {
    u = clampToDomain(u, s.uStart(), s.uEnd());
    v = clampToDomain(v, s.vStart(), s.vEnd());
    auto d = surfaceDerivatives(s, u, v, 1);
    Vec3<T> n = glm::cross(d[1][0], d[0][1]);
    const T uRange = s.uEnd() - s.uStart(), vRange = s.vEnd() - s.vStart(), diagonal = controlNetDiagonal(s);
    if (normalIsDegenerate(glm::dot(n, n), glm::dot(d[1][0], d[1][0]), glm::dot(d[0][1], d[0][1]), uRange * uRange,
                           vRange * vRange, diagonal * diagonal)) {
        const T nudge = std::numeric_limits<T>::digits > 24 ? T(1e-7) : T(1e-4);
        const T uMid = (s.uStart() + s.uEnd()) / 2, vMid = (s.vStart() + s.vEnd()) / 2;
        u += (uMid - u) * nudge * T(2);
        v += (vMid - v) * nudge * T(2);
        d = surfaceDerivatives(s, u, v, 1);
        n = glm::cross(d[1][0], d[0][1]);
    }
    const T length = glm::length(n);
    return length > T(0) ? n / length : Vec3<T>(0);
}

}  // namespace mf
