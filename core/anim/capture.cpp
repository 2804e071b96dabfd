#include "core/anim/capture.h"

#include "core/io/expression_file.h"
#include "core/util/text_reader.h"
#include "core/model/morph.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>

namespace mf {
namespace {

constexpr int kSearchUlps = 8;  // how far from the plain difference the exact delta is looked for

// Bit for bit: -0.0 and +0.0 differ (x + 0.0 turns -0.0 into +0.0; x + -0.0 keeps it).
bool sameBits(double a, double b) {
    return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

// The double next to `start` that `accept` takes, trying start, then 1, 2, ... ulps either side.
template <class Accept>
std::optional<double> nearestAccepted(double start, Accept accept) {
    if (accept(start)) return start;
    if (start == 0 && accept(-start)) return -start;
    double up = start, down = start;
    for (int k = 0; k < kSearchUlps; ++k) {
        up = std::nextafter(up, HUGE_VAL);
        down = std::nextafter(down, -HUGE_VAL);
        if (accept(up)) return up;
        if (accept(down)) return down;
    }
    return std::nullopt;
}

// d with fl(a + d) == target, where one exists near target - a.
std::optional<double> exactAddend(double a, double target) {
    return nearestAccepted(target - a, [&](double d) { return sameBits(a + d, target); });
}

// The delta of one control point: blendMorphs computes b = (x/w, y/w, z/w, w) of the neutral
// point, b + delta, then (x' w', y' w', z' w', w') with w' = max(b.w + dw, kMinimumBlendedWeight).
// x' must satisfy fl(x' w') == the posed homogeneous coordinate and be reachable as fl(b.x + dx)
// (not every double is: sums can fall on ties), so both are searched together.
glm::dvec4 exactDelta(const Vec4<double>& neutral, const Vec4<double>& posed) {
    const Vec3<double> base = cartesian(neutral);
    glm::dvec4 d;
    d.w = exactAddend(neutral.w, posed.w).value_or(posed.w - neutral.w);
    const double w = std::max(neutral.w + d.w, kMinimumBlendedWeight);
    for (int c = 0; c < 3; ++c) {
        const double target = posed[c];
        d[c] = target / w - base[c];  // the plain difference, where nothing exact exists
        std::optional<double> addend;
        (void)nearestAccepted(target / w, [&](double x) {
            if (!sameBits(x * w, target)) return false;
            addend = exactAddend(base[c], x);
            return addend.has_value();
        });
        if (addend) d[c] = *addend;
    }
    return d;
}

Status sameShape(const Surface<double>& a, const Surface<double>& b, size_t index) {
    const std::string where = "surface " + std::to_string(index);
    if (a.degreeU != b.degreeU || a.degreeV != b.degreeV)
        return Error{where + ": degrees " + std::to_string(b.degreeU) + " x " + std::to_string(b.degreeV) +
                     " differ from the neutral's " + std::to_string(a.degreeU) + " x " + std::to_string(a.degreeV)};
    if (a.rows != b.rows || a.cols != b.cols || b.controlPoints.size() != a.controlPoints.size())
        return Error{where + ": the " + std::to_string(b.rows) + " x " + std::to_string(b.cols) +
                     " net differs from the neutral's " + std::to_string(a.rows) + " x " + std::to_string(a.cols)};
    if (a.knotsU != b.knotsU || a.knotsV != b.knotsV)
        return Error{where + ": knots differ from the neutral's (an expression moves control points only)"};
    return {};
}

}  // namespace

Result<ExpressionUnit> captureExpression(const SurfaceModel& neutral, const SurfaceModel& posed,
                                         const std::string& name, CaptureReport* report) {
    if (!text::isName(name)) return Error{"expression name '" + name + "' " + text::kNameRule};
    if (Status s = validateSurfaceModel(neutral); !s) return Error{"the neutral model: " + s.message()};
    if (Status s = validateSurfaceModel(posed); !s) return Error{"the posed model: " + s.message()};
    if (neutral.features.size() != posed.features.size())
        return Error{"the posed model has " + std::to_string(posed.features.size()) + " surfaces, the neutral " +
                     std::to_string(neutral.features.size())};
    CaptureReport r;
    ExpressionUnit unit{name, {}};
    for (size_t s = 0; s < neutral.features.size(); ++s) {
        const Surface<double>& a = neutral.features[s].surface;
        const Surface<double>& b = posed.features[s].surface;
        if (Status st = sameShape(a, b, s); !st) return st.error();
        DeltaNet net(a.controlPoints.size());
        for (size_t i = 0; i < net.size(); ++i) {
            net[i] = exactDelta(a.controlPoints[i], b.controlPoints[i]);
            if (net[i] != glm::dvec4(0.0)) ++r.moved;
        }
        // What applying it at weight 1 gives, by the blend itself: the report is measured, not assumed.
        const DeltaNet* nets = &net;
        const double one = 1.0;
        auto blended = blendMorphs(a.controlPoints, std::span(nets, 1), std::span(&one, 1));
        if (!blended) return Error{"surface " + std::to_string(s) + ": " + blended.error().message};
        for (size_t i = 0; i < net.size(); ++i)
            for (int c = 0; c < 4; ++c) {
                const double error = std::abs((*blended)[i][c] - b.controlPoints[i][c]);
                if (!sameBits((*blended)[i][c], b.controlPoints[i][c])) ++r.inexact;
                r.maxError = std::max(r.maxError, error);
            }
        r.controlPoints += net.size();
        unit.surfaceDeltas.push_back(std::move(net));
    }
    if (report) *report = r;
    return unit;
}

}  // namespace mf
