#pragma once
// What the editor draws: the lines and points over (and with) the surfaces (the curve model as
// polylines, the control nets (the document's "bounding polygon"), the control points, selected
// ones highlighted, and the axes, as LineRenderer vertices), and the scene view of a frame.

#include "core/edit/edit_history.h"
#include "core/edit/face_document.h"
#include "core/edit/selection.h"
#include "engine/line_renderer.h"
#include "engine/scene_view.h"
#include "ui/editor/view_settings.h"
#include "ui/editor/viewport.h"

#include <vector>

namespace mf {

struct OverlayGeometry {
    std::vector<LineVertex> lines;  // pairs
    std::vector<LineVertex> points;
};

// highlightSurface / highlightCurve: a feature drawn in the selection colour (-1: none).
// visiblePoints[l]: whether logical point l is drawn (selected points always are).
// hoveredPoint: a logical point drawn in the hover colour (-1: none).
OverlayGeometry buildOverlay(const FaceDocument& document, const Selection& selection, const ViewSettings& settings,
                             const std::vector<char>& visiblePoints, int highlightSurface, int highlightCurve,
                             int hoveredPoint);

// The soft selection's reach while it is on and points are selected: the points a move would take
// along tinted by their share of it (towards orange), and a circle of its radius in the surface's
// tangent plane at the active point.
void addSoftSelection(OverlayGeometry& overlay, const FaceDocument& document, const EditHistory& history,
                      const Selection& selection);

// A frame of the editor's 3D view: its camera and options, the overlay, the selected surface tinted.
SceneView editorSceneView(const ViewSettings& settings, const ViewportController& viewport, int highlightSurface,
                          const OverlayGeometry& overlay);

}  // namespace mf
