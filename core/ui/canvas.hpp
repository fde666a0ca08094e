// The canvas a demo draws on in one frame: the view transform, the theme, the
// UI scale, the mouse in world coordinates, and drawing helpers that take
// world coordinates. Demos never touch screen pixels directly.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <imgui.h>

#include "svg_recorder.hpp"
#include "theme.hpp"
#include "view.hpp"

namespace splinelab::ui {

struct HandleEditChannel;

class Canvas {
public:
    Canvas(View2D& view, const Theme& theme, float ui_scale, ImDrawList* draw_list, bool hovered)
        : view_(view), theme_(theme), scale_(ui_scale), dl_(draw_list), hovered_(hovered) {}

    // Grid snapping for edits (0 = off), set by the App's "Snap to grid".
    void set_snap(double step) { snap_ = step; }
    double snap() const { return snap_; }
    // Keyboard and mirror edits for the demo's point editor (handle_edit.hpp).
    void set_handle_edits(HandleEditChannel* channel) { edits_ = channel; }
    HandleEditChannel* handle_edits() const { return edits_; }
    // While set, every drawing helper is also recorded as SVG.
    void set_recorder(SvgRecorder* recorder) { svg_ = recorder; }

    View2D& view() { return view_; }
    const View2D& view() const { return view_; }
    const Theme& theme() const { return theme_; }
    float ui_scale() const { return scale_; }
    ImDrawList* draw_list() { return dl_; }
    // The mouse is over the canvas and not over a widget.
    bool hovered() const { return hovered_; }
    glm::dvec2 mouse_world() const;

    // Sizes in pixels that follow the UI scale, so a projector gets big handles.
    float handle_radius() const { return 6.5f * scale_; }
    float pick_radius() const { return 16.0f * scale_; }  // generous: fingers are fat
    float line_width() const { return 2.0f * scale_; }

    ImVec2 screen(glm::dvec2 world) const;
    void polyline(const std::vector<glm::dvec2>& world, ImU32 color, float thickness, bool closed = false);
    void dashed_polyline(const std::vector<glm::dvec2>& world, ImU32 color, float thickness, float dash_px);
    // A control (or data) polygon: dashed in the polygon colour, closed back
    // to the first point when `closed` and it has three or more; `width` in
    // unscaled pixels.
    void control_polygon(const std::vector<glm::dvec2>& points, bool closed = false, float width = 1.2f);
    void filled_convex(const std::vector<glm::dvec2>& world, ImU32 fill);
    // The convex hull of the points, filled and outlined in the theme's hull colours.
    void convex_hull(const std::vector<glm::dvec2>& world);
    void point(glm::dvec2 world, float radius, ImU32 fill, ImU32 outline);
    void arrow(glm::dvec2 from, glm::dvec2 to, ImU32 color, float thickness);
    void label(glm::dvec2 world, const std::string& text, ImU32 color, glm::dvec2 offset_px = {8, -8});
    void grid();
    // The grid spacing grid() draws: 1, 2 or 5 times a power of ten, about 60 px apart.
    double grid_step() const;
    // A friendly message in the canvas, for degenerate input. Several in one
    // frame stack below each other.
    void notice(const std::string& text);
    // The notices of this frame, in order: the App speaks each new one, so a
    // refusal shown on the canvas is heard too.
    const std::vector<std::string>& notices() const { return notices_; }

private:
    View2D& view_;
    const Theme& theme_;
    float scale_;
    ImDrawList* dl_;
    bool hovered_;
    double snap_ = 0.0;
    SvgRecorder* svg_ = nullptr;
    HandleEditChannel* edits_ = nullptr;
    float notice_bottom_ = 0.0f;  // pixels below the first notice's top taken by notices so far
    std::vector<std::string> notices_;
};

}  // namespace splinelab::ui
