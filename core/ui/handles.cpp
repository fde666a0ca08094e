#include "handles.hpp"

namespace splinelab::ui {

HandleState handle_state(const PointEditor& editor, int index) {
    if (index == editor.active()) return HandleState::active;
    if (index == editor.hovered()) return HandleState::hovered;
    return HandleState::idle;
}

ImU32 handle_fill(const Theme& theme, HandleState state) {
    switch (state) {
        case HandleState::active: return theme.point_active;
        case HandleState::hovered: return theme.point_hover;
        case HandleState::idle: break;
    }
    return theme.point;
}

float handle_radius(const Canvas& canvas, HandleState state) {
    // A hot handle grows, so the finger or pointer sees what it holds.
    return canvas.handle_radius() * (state == HandleState::idle ? 1.0f : 1.35f);
}

void draw_handle(Canvas& canvas, glm::dvec2 at, HandleState state, const std::string& name, glm::dvec2 label_offset) {
    const Theme& th = canvas.theme();
    canvas.point(at, handle_radius(canvas, state), handle_fill(th, state), th.point_outline);
    if (name.empty()) return;
    // Near the canvas's right edge a label right of its point would be cut
    // off: it goes to the left instead.
    const View2D& v = canvas.view();
    const double s = canvas.ui_scale(), width = ImGui::CalcTextSize(name.c_str()).x;
    if (label_offset.x > 0.0 &&
        v.to_screen(at).x + (label_offset.x + 4.0) * s + width > v.viewport_origin().x + v.viewport_size().x)
        label_offset.x = -label_offset.x - width / s;
    canvas.label(at, name, th.text, label_offset);
}

void draw_handles(Canvas& canvas, const std::vector<glm::dvec2>& points, const PointEditor& editor,
                  const HandleRow& row) {
    const bool named = points.size() <= row.max_named;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const int index = row.first_index + static_cast<int>(i);
        draw_handle(canvas, points[i], handle_state(editor, index), named ? row.prefix + std::to_string(i) : "",
                    row.label_offset);
    }
}

}  // namespace splinelab::ui
