#pragma once
// Rational control points are stored homogeneous: (w*x, w*y, w*z, w) with weight w > 0, so that
// evaluation, knot insertion and degree elevation are the polynomial algorithms applied in 4D.

#include "core/util/format.h"
#include "core/util/result.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cmath>
#include <span>
#include <string>

namespace mf {

template <class T>
using Vec3 = glm::vec<3, T, glm::defaultp>;
template <class T>
using Vec4 = glm::vec<4, T, glm::defaultp>;

template <class T>
Vec4<T> homogeneous(const Vec3<T>& point, T weight) {
    return Vec4<T>(point * weight, weight);
}

template <class T>
Vec3<T> cartesian(const Vec4<T>& pw) {
    return Vec3<T>(pw) / pw.w;
}

// Every control point finite with a finite weight > 0; the error names the first offender
// through describe(index), e.g. "control point 7" or "control point (2,3)".
template <class T, class Describe>
Status validateControlPoints(std::span<const Vec4<T>> points, Describe describe) {
    for (size_t i = 0; i < points.size(); ++i) {
        const Vec4<T>& p = points[i];
        if (!std::isfinite(p.w) || !(p.w > T(0)))
            return Error{describe(i) + " has weight " + formatNumber(static_cast<double>(p.w)) +
                         ": weights must be finite and > 0"};
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return Error{describe(i) + " has a non-finite coordinate"};
    }
    return {};
}

}  // namespace mf
