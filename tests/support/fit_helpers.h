#pragma once
// The cubic curve through points (core's reverse computation with its defaults), for tests that
// need realistic curves.

#include "core/nurbs/interpolate.h"

#include <catch2/catch.hpp>

#include <vector>

namespace mf::test {

inline Curve<double> curveThrough(std::vector<glm::dvec3> points) {
    auto fit = interpolateCurve(points);
    REQUIRE(fit.ok());
    return fit->curve;
}

}  // namespace mf::test
