#include "core/model/curve_plot.h"

#include "core/nurbs/curve.h"

#include <glm/common.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace mf {
namespace {

// Distinct, saturated colours; curve i takes kPalette[i % size].
constexpr std::array<std::array<uint8_t, 3>, 8> kPalette = {{
    {{220, 30, 30}}, {{30, 120, 220}}, {{20, 160, 60}}, {{200, 120, 0}},
    {{150, 40, 200}}, {{0, 160, 170}}, {{200, 40, 140}}, {{90, 90, 20}},
}};

struct Canvas {
    int width, height;
    std::vector<uint8_t>& rgba;
    void dot(int x, int y, std::array<uint8_t, 3> c, int radius) {
        for (int dy = -radius; dy <= radius; ++dy)
            for (int dx = -radius; dx <= radius; ++dx) {
                const int px = x + dx, py = y + dy;
                if (px < 0 || py < 0 || px >= width || py >= height) continue;
                uint8_t* p = &rgba[(static_cast<size_t>(py) * static_cast<size_t>(width) + static_cast<size_t>(px)) * 4];
                p[0] = c[0], p[1] = c[1], p[2] = c[2], p[3] = 255;
            }
    }
};

}  // namespace

CurvePlot plotCurvesXY(const CurveModel& model, std::span<const glm::dvec3> background,
                       std::span<const std::vector<glm::dvec3>> dataPoints, int width, const SurfaceModel* surfaces) {
    glm::dvec2 lo(1e300), hi(-1e300);
    auto grow = [&](const glm::dvec3& p) {
        lo = glm::min(lo, glm::dvec2(p));
        hi = glm::max(hi, glm::dvec2(p));
    };
    for (const auto& f : model.features)
        for (const auto& pw : f.curve.controlPoints) grow(cartesian(pw));
    if (!(hi.x > lo.x && hi.y > lo.y)) return {};
    const double margin = 0.03 * std::max(hi.x - lo.x, hi.y - lo.y);
    lo -= margin, hi += margin;
    const double scale = width / (hi.x - lo.x);
    CurvePlot plot{width, std::max(1, static_cast<int>(std::lround((hi.y - lo.y) * scale))), {}};
    plot.rgba.assign(static_cast<size_t>(plot.width) * static_cast<size_t>(plot.height) * 4, 255);
    Canvas canvas{plot.width, plot.height, plot.rgba};
    auto pixel = [&](const glm::dvec3& p) {
        return std::array<int, 2>{static_cast<int>(std::lround((p.x - lo.x) * scale)),
                                  static_cast<int>(std::lround((hi.y - p.y) * scale))};
    };
    for (const auto& p : background) {
        const auto [x, y] = pixel(p);
        canvas.dot(x, y, {{205, 205, 205}}, 0);
    }
    if (surfaces)
        for (size_t i = 0; i < surfaces->features.size(); ++i) {
            const Surface<double>& s = surfaces->features[i].surface;
            auto colour = kPalette[(i * 3) % kPalette.size()];
            for (auto& channel : colour) channel = static_cast<uint8_t>(255 - (255 - channel) * 2 / 5);
            constexpr int lines = 9, samples = 400;
            for (int l = 0; l < lines; ++l)
                for (int k = 0; k <= samples; ++k) {
                    const double a = static_cast<double>(l) / (lines - 1), b = static_cast<double>(k) / samples;
                    const double u0 = s.uStart() + (s.uEnd() - s.uStart()) * a, v0 = s.vStart() + (s.vEnd() - s.vStart()) * b;
                    const double u1 = s.uStart() + (s.uEnd() - s.uStart()) * b, v1 = s.vStart() + (s.vEnd() - s.vStart()) * a;
                    for (const auto& p : {surfacePoint(s, u0, v0), surfacePoint(s, u1, v1)}) {
                        const auto [x, y] = pixel(p);
                        canvas.dot(x, y, colour, 0);
                    }
                }
        }
    for (size_t i = 0; i < model.features.size(); ++i) {
        const Curve<double>& c = model.features[i].curve;
        const auto colour = kPalette[i % kPalette.size()];
        const int samples = 4 * width;
        for (int k = 0; k <= samples; ++k) {
            const double t = c.domainStart() + (c.domainEnd() - c.domainStart()) * k / samples;
            const auto [x, y] = pixel(curvePoint(c, t));
            canvas.dot(x, y, colour, 1);
        }
        if (i < dataPoints.size())
            for (const auto& q : dataPoints[i]) {
                const auto [x, y] = pixel(q);
                canvas.dot(x, y, {{0, 0, 0}}, 2);
            }
    }
    return plot;
}

}  // namespace mf
