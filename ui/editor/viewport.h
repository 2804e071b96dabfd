#pragma once
// The editor's 3D view and its interaction: the orbit camera and the model's move (offset and
// scale, the Move menu), the control points drawn and pickable, the point under the cursor,
// clicks that select, drags that move the selection (eqs. 6.4-6.8, one undo step each), box
// selection, the wheel, the depth pick's answer and the view's keyboard shortcuts. Input that
// ImGui wants (a panel under the mouse, a text field) is left to it.

#include "core/edit/edit_script.h"
#include "core/edit/point_drag.h"
#include "core/edit/view_math.h"
#include "engine/camera.h"
#include "ui/editor/editor_commands.h"
#include "ui/editor/orbit_camera.h"

#include <vulkan/vulkan.h>
#include <glm/mat4x4.hpp>

#include <optional>
#include <vector>

namespace mf {

struct EditorState;

class ViewportController {
public:
    static constexpr double kPickRadius = 8.0;  // pixels

    // Each frame, between ImGui's new frame and its render: the mouse and keys ImGui leaves.
    void handleShortcuts(EditorState& state, EditorCommands& commands);
    void handleMouse(EditorState& state, EditorCommands& commands);
    // The surface feature at `pixel` whose depth there is `depth` (1: none), as the depth pick found it.
    void selectSurfaceAt(EditorState& state, EditorCommands& commands, const glm::dvec2& pixel, float depth) const;

    // The camera: a standard view of the whole face, or framing the selection (else the selected
    // feature, else everything).
    void setView(const EditorState& state, StandardView view);
    void frameSelection(const EditorState& state);
    void zoom(float factor) { camera_.zoom(factor); }

    // The points drawn and pickable: those of the selected feature, or with none selected the
    // curve model's; none while expressions pose the face. Refreshed every frame.
    void refreshVisiblePoints(const EditorState& state);
    const std::vector<char>& visiblePoints() const { return visiblePoints_; }
    bool pickable(const EditorState& state, int logical) const;
    int hoveredPoint() const { return hoveredPoint_; }
    bool dragging() const { return drag_.has_value(); }
    // A new document: no drag, nothing hovered.
    void reset();

    // The viewport is the window's framebuffer, `extent` pixels.
    void setExtent(VkExtent2D extent) { extent_ = extent; }
    ViewTransform viewTransform() const;  // camera x model transform, the viewport in pixels
    Camera sceneCamera() const;           // the same for the scene (model transform in the view)
    // Pixels per model unit at the camera's target: what the compute grid's density follows.
    double pixelsPerModelUnit() const;

    glm::vec3 modelOffset{0.0f};
    float modelScale = 1.0f;

private:
    float aspect() const;
    glm::mat4 modelMatrix() const;
    std::optional<int> pointUnderCursor(const EditorState& state, const glm::dvec2& cursor) const;
    void adjustWeight(EditorState& state, EditorCommands& commands, int logical, double factor) const;
    // The soft selection's radius times `factor` (a drag's neighbourhood found again).
    void scaleSoftRadius(EditorState& state, EditorCommands& commands, double factor) const;
    void dragInput(EditorState& state, EditorCommands& commands, const glm::dvec2& cursor);

    OrbitCamera camera_;
    VkExtent2D extent_{1, 1};
    std::vector<char> visiblePoints_;  // per logical point
    int hoveredPoint_ = -1;
    std::optional<PointDrag> drag_;
    bool boxSelecting_ = false;
    glm::dvec2 boxStart_{0.0};
    glm::dvec2 pressCursor_{0.0};  // where the left button went down
    int pressPoint_ = -1;          // the control point it went down on
};

}  // namespace mf
