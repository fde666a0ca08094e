#include "orbit_drag.hpp"

#include <cmath>

#include <imgui.h>

#include "handle_edit.hpp"
#include "view3d.hpp"

namespace splinelab::ui {

EditEvents OrbitDrag::update(Canvas& canvas, PointEditor& editor, OrbitCamera& camera, std::vector<glm::dvec3>& points,
                             double bound, std::optional<glm::dvec3> axis) {
    std::vector<glm::dvec2> image = view3d::projected(camera, points);
    // The editor's own pan and zoom of the 2D view are undone, and snapping is off.
    const View2D view = canvas.view();
    const double snap = canvas.snap();
    canvas.set_snap(0.0);
    EditorOptions opts;
    opts.allow_add = false;
    opts.allow_delete = false;
    const EditEvents ev = editor.update(canvas, image, opts);
    canvas.set_snap(snap);
    canvas.view() = view;

    const int active = editor.active();
    if (ev.moved && active >= 0 && std::size_t(active) < points.size()) {
        glm::dvec3& p = points[std::size_t(active)];
        const glm::dvec2 to = image[std::size_t(active)];
        const glm::dvec3 moved = glm::clamp(axis ? camera.closest_on_line(to, p, *axis) : camera.unproject(to, p),
                                            glm::dvec3(-bound), glm::dvec3(bound));
        const bool finite = std::isfinite(moved.x) && std::isfinite(moved.y) && std::isfinite(moved.z);
        if (finite && camera.project(moved).visible) p = moved;
    }
    const ImGuiIO& io = ImGui::GetIO();
    if (orbiting_ && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) orbiting_ = false;
    if (orbiting_) {
        camera.orbit(-0.4 * double(io.MouseDelta.x), 0.4 * double(io.MouseDelta.y));
        ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeAll);
    }
    if (canvas.hovered() && active < 0 && editor.hovered() < 0 && ImGui::IsMouseClicked(ImGuiMouseButton_Left))
        orbiting_ = true;
    if (canvas.hovered() && io.MouseWheel != 0.0f) camera.zoom(std::pow(1.15, -double(io.MouseWheel)));
    // The editor reported the selected handle where the mouse put it, before
    // the point was held to its plane or axis and before the camera turned:
    // the handle the demo draws is the projection of the point now.
    HandleEditChannel* channel = canvas.handle_edits();
    const int selected = editor.selected();
    if (channel && selected >= 0 && std::size_t(selected) < points.size())
        channel->selected_at = camera.project(points[std::size_t(selected)]).image;
    return ev;
}

}  // namespace splinelab::ui
