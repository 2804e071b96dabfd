#include "ui/editor/scene_overlay.h"

#include "core/nurbs/curve.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mf {
namespace {

constexpr int kSamplesPerSpan = 12;
constexpr uint32_t kSelectedColour = packColour(1.0f, 0.85f, 0.0f);
constexpr uint32_t kHoverColour = packColour(0.1f, 0.9f, 1.0f);
constexpr uint32_t kHighlightColour = packColour(0.2f, 0.5f, 1.0f);

uint32_t pack(const glm::vec3& c) {
    return packColour(c.r, c.g, c.b);
}

void addLine(std::vector<LineVertex>& out, const glm::dvec3& a, const glm::dvec3& b, uint32_t colour) {
    out.push_back({glm::vec3(a), colour});
    out.push_back({glm::vec3(b), colour});
}

void addCurve(std::vector<LineVertex>& out, const Curve<double>& curve, uint32_t colour) {
    glm::dvec3 previous = curvePoint(curve, curve.domainStart());
    for (int span = curve.degree; span < curve.numControlPoints(); ++span) {
        const double t0 = curve.knots[static_cast<size_t>(span)], t1 = curve.knots[static_cast<size_t>(span) + 1];
        if (!(t1 > t0)) continue;
        for (int k = 1; k <= kSamplesPerSpan; ++k) {
            const glm::dvec3 p = curvePoint(curve, k == kSamplesPerSpan ? t1 : t0 + (t1 - t0) * k / kSamplesPerSpan);
            addLine(out, previous, p, colour);
            previous = p;
        }
    }
}

void addNet(std::vector<LineVertex>& out, const Surface<double>& s, uint32_t colour) {
    for (int i = 0; i < s.rows; ++i)
        for (int j = 0; j < s.cols; ++j) {
            const glm::dvec3 p = cartesian(s.at(i, j));
            if (j + 1 < s.cols) addLine(out, p, cartesian(s.at(i, j + 1)), colour);
            if (i + 1 < s.rows) addLine(out, p, cartesian(s.at(i + 1, j)), colour);
        }
}

void addAxes(std::vector<LineVertex>& out, const FaceDocument& document) {
    const auto positions = document.logicalPositions();
    glm::dvec3 lo(0.0), hi(0.0);
    for (const glm::dvec3& p : positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const double length = std::max(glm::length(hi - lo) * 0.25, 1e-3);
    addLine(out, glm::dvec3(0), glm::dvec3(length, 0, 0), packColour(0.9f, 0.1f, 0.1f));
    addLine(out, glm::dvec3(0), glm::dvec3(0, length, 0), packColour(0.1f, 0.8f, 0.1f));
    addLine(out, glm::dvec3(0), glm::dvec3(0, 0, length), packColour(0.1f, 0.3f, 1.0f));
}

}  // namespace

OverlayGeometry buildOverlay(const FaceDocument& document, const Selection& selection, const ViewSettings& settings,
                             const std::vector<char>& visiblePoints, int highlightSurface, int highlightCurve,
                             int hoveredPoint) {
    OverlayGeometry g;
    if (settings.showCurves && document.curves())
        for (const CurveFeature& f : document.curves()->features)
            addCurve(g.lines, f.curve, f.id == highlightCurve ? kHighlightColour : pack(settings.curveColour));
    if (document.surfaces())
        for (const SurfaceFeature& f : document.surfaces()->features)
            if (settings.showControlNet || f.id == highlightSurface)
                addNet(g.lines, f.surface, f.id == highlightSurface ? kHighlightColour : pack(settings.netColour));
    if (settings.showAxes) addAxes(g.lines, document);
    if (settings.showControlPoints) {
        const uint32_t colour = pack(settings.pointColour);
        for (int l = 0; l < document.logicalCount(); ++l) {
            if (!visiblePoints[size_t(l)] || selection.containsLogical(l) || l == hoveredPoint)
                continue;  // on top later
            g.points.push_back({glm::vec3(document.position(l)), colour});
        }
    }
    for (int l : selection.logicalPoints()) g.points.push_back({glm::vec3(document.position(l)), kSelectedColour});
    if (hoveredPoint >= 0 && !selection.containsLogical(hoveredPoint))
        g.points.push_back({glm::vec3(document.position(hoveredPoint)), kHoverColour});
    return g;
}

void addSoftSelection(OverlayGeometry& overlay, const FaceDocument& document, const EditHistory& history,
                      const Selection& selection) {
    const SoftSelection& soft = history.softSelection();
    const SelectedPoint* active = selection.active();
    if (!soft.enabled || !active) return;
    for (const auto& [l, weight] : history.movedPoints(selection.logicalPoints()))
        if (weight < 1.0) {
            const glm::vec3 colour = glm::mix(glm::vec3(0.3f, 0.3f, 0.9f), glm::vec3(1.0f, 0.45f, 0.0f), float(weight));
            overlay.points.push_back({glm::vec3(document.position(l)), pack(colour)});
        }
    // The circle's plane: the control net's normal at the active point's first surface copy.
    for (const ControlPointRef& ref : document.copies(active->logical)) {
        if (ref.kind != ControlPointRef::Kind::Surface) continue;
        const Surface<double>& s = document.surfaces()->features[size_t(ref.feature)].surface;
        const auto at = [&](int i, int j) {
            return cartesian(s.at(std::clamp(i, 0, s.rows - 1), std::clamp(j, 0, s.cols - 1)));
        };
        const glm::dvec3 du = at(ref.row + 1, ref.col) - at(ref.row - 1, ref.col);
        const glm::dvec3 dv = at(ref.row, ref.col + 1) - at(ref.row, ref.col - 1);
        const glm::dvec3 normal = glm::cross(du, dv);
        if (!(glm::length(normal) > 0) || !(glm::length(du) > 0)) return;
        const glm::dvec3 a = glm::normalize(du), b = glm::normalize(glm::cross(normal, du));
        const glm::dvec3 centre = document.position(active->logical);
        constexpr int kSegments = 48;
        for (int k = 0; k < kSegments; ++k) {
            const double t0 = 2 * std::numbers::pi * k / kSegments, t1 = 2 * std::numbers::pi * (k + 1) / kSegments;
            addLine(overlay.lines, centre + soft.radius * (std::cos(t0) * a + std::sin(t0) * b),
                    centre + soft.radius * (std::cos(t1) * a + std::sin(t1) * b), packColour(1.0f, 0.45f, 0.0f));
        }
        return;
    }
}

SceneView editorSceneView(const ViewSettings& settings, const ViewportController& viewport, int highlightSurface,
                          const OverlayGeometry& overlay) {
    SceneView v;
    v.camera = viewport.sceneCamera();
    v.path = settings.computePath ? SurfacePath::Compute : SurfacePath::Tessellation;
    v.tessellation.fixedLevel = settings.adaptiveTessellation ? 0 : std::clamp(settings.fixedLevel, 1, 64);
    v.tessellation.targetEdgePixels = settings.targetEdgePixels;
    v.shading = settings.lighting ? Shading::Lit : Shading::Flat;
    v.lighting.ambient = settings.ambient;
    v.lighting.diffuse = settings.diffuse;
    v.lighting.specular = settings.specular;
    v.lighting.surfaceColour = settings.surfaceColour;
    v.wireframePixels = settings.wireframe ? 1.0f : 0.0f;
    v.highlightSurface = highlightSurface;
    v.drawSurfaces = settings.showSurfaces;
    v.lines = overlay.lines;
    v.points = overlay.points;
    v.lineStyle.lineWidth = settings.lineWidth;
    v.lineStyle.pointSize = settings.pointSize;
    const float background[4] = {0.16f, 0.17f, 0.19f, 1.0f};
    std::copy(std::begin(background), std::end(background), v.background);
    return v;
}

}  // namespace mf
