#pragma once
// A quick look at a curve model without a renderer: the curves projected on the XY plane (front
// view, +y up; the picture frames the curves), drawn over the scan's vertices in grey, data points as small squares, as an RGBA
// image for writePng. A review aid only; the renderer draws the real thing.

#include "core/model/face_model.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace mf {

struct CurvePlot {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // width * height * 4, rows top to bottom
};

// width in pixels; the height follows the model's aspect. dataPoints[i] (optional) are curve i's.
// With surfaces, each surface's isoparameter lines (9 per direction) are drawn first, in a light
// colour of its own.
CurvePlot plotCurvesXY(const CurveModel& model, std::span<const glm::dvec3> background,
                       std::span<const std::vector<glm::dvec3>> dataPoints, int width,
                       const SurfaceModel* surfaces = nullptr);

}  // namespace mf
