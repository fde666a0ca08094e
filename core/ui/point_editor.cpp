#include "point_editor.hpp"

#include <algorithm>
#include <cmath>

#include "handle_edit.hpp"

namespace splinelab::ui {
namespace {

glm::dvec2 mouse_screen() {
    const ImVec2 m = ImGui::GetIO().MousePos;
    return {m.x, m.y};
}

glm::dvec2 snapped(glm::dvec2 p, double step) {
    return step > 0 ? glm::round(p / step) * step : p;
}

double distance_to_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double s = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + s * ab));
}

}  // namespace

std::vector<int> PointEditor::pick(const Canvas& canvas, const std::vector<glm::dvec2>& points, glm::dvec2 screen) {
    std::vector<std::pair<double, int>> hits;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double d = glm::length(canvas.view().to_screen(points[i]) - screen);
        if (d <= canvas.pick_radius()) hits.emplace_back(d, static_cast<int>(i));
    }
    std::stable_sort(hits.begin(), hits.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<int> out;
    for (const auto& h : hits) out.push_back(h.second);
    return out;
}

std::size_t PointEditor::insertion_index(const Canvas& canvas, const std::vector<glm::dvec2>& points,
                                         glm::dvec2 world, bool closed) {
    const std::size_t n = points.size();
    const std::size_t edges = closed ? n : (n > 0 ? n - 1 : 0);
    double best = canvas.pick_radius();
    std::size_t at = n;
    const glm::dvec2 s = canvas.view().to_screen(world);
    for (std::size_t i = 0; i < edges; ++i) {
        const double d = distance_to_segment(s, canvas.view().to_screen(points[i]),
                                             canvas.view().to_screen(points[(i + 1) % n]));
        if (d < best) { best = d; at = i + 1; }
    }
    return at;
}

EditEvents PointEditor::update(Canvas& canvas, std::vector<glm::dvec2>& points, const EditorOptions& options) {
    EditEvents ev;
    const ImGuiIO& io = ImGui::GetIO();
    const double snap = options.snap > 0 ? options.snap : canvas.snap();
    const glm::dvec2 mouse = mouse_screen();
    if (selected_ >= static_cast<int>(points.size())) selected_ = -1;
    if (keyboard_moved_) {  // a keyboard move ends like a drag, and never continues as one
        keyboard_moved_ = false;
        active_ = -1;
        dragged_ = false;
        ev.drag_finished = true;
    }

    // ---- continue a drag or pan
    if (active_ >= 0 && active_ < static_cast<int>(points.size())) {
        if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            const glm::dvec2 target = snapped(canvas.view().to_world(mouse) + grab_offset_, snap);
            if (target != points[std::size_t(active_)]) {
                points[std::size_t(active_)] = target;
                ev.moved = true;
                dragged_ = true;
            }
        } else {
            ev.drag_finished = dragged_;
            active_ = -1;
        }
    } else if (active_ >= 0) {
        active_ = -1;
    }
    if (panning_) {
        if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) canvas.view().pan_pixels({io.MouseDelta.x, io.MouseDelta.y});
        else panning_ = false;
    }

    // ---- hover
    hovered_ = -1;
    std::vector<int> under;
    if (canvas.hovered() && active_ < 0 && !panning_) {
        under = pick(canvas, points, mouse);
        if (!under.empty()) hovered_ = under.front();
    }

    // ---- press: grab a point (cycling through stacked ones) or start panning
    if (canvas.hovered() && active_ < 0 && !panning_ && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        if (!under.empty()) {
            const bool same_spot = glm::length(mouse - last_click_) < 3.0 * canvas.ui_scale();
            cycle_ = (same_spot && under == last_candidates_) ? (cycle_ + 1) % under.size() : 0;
            last_candidates_ = under;
            last_click_ = mouse;
            active_ = under[cycle_];
            hovered_ = active_;
            selected_ = active_;
            dragged_ = false;
            grab_offset_ = points[std::size_t(active_)] - canvas.view().to_world(mouse);
        } else if (!ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
            panning_ = true;
        }
    }

    // ---- double-click on empty canvas: add
    if (options.allow_add && canvas.hovered() && under.empty() && active_ < 0 &&
        ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
        panning_ = false;
        const glm::dvec2 world = snapped(canvas.view().to_world(mouse), snap);
        const std::size_t at = insertion_index(canvas, points, world, options.closed);
        points.insert(points.begin() + static_cast<std::ptrdiff_t>(at), world);
        ev.added = static_cast<int>(at);
        selected_ = ev.added;
    }

    // ---- right-click on a point: delete
    if (options.allow_delete && canvas.hovered() && hovered_ >= 0 && active_ < 0 &&
        ImGui::IsMouseClicked(ImGuiMouseButton_Right) && points.size() > options.min_points) {
        points.erase(points.begin() + hovered_);
        ev.deleted = hovered_;
        hovered_ = selected_ = -1;
    }

    // ---- wheel: zoom about the mouse
    if (canvas.hovered() && io.MouseWheel != 0.0f)
        canvas.view().zoom_at(mouse, std::pow(1.15, static_cast<double>(io.MouseWheel)));

    apply_queued_edit(canvas, points, options, ev);
    report(canvas, ev, points);
    if (active_ >= 0 && !keyboard_moved_) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeAll);
    else if (hovered_ >= 0) ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
    return ev;
}

void PointEditor::apply_queued_edit(Canvas& canvas, std::vector<glm::dvec2>& points, const EditorOptions& options,
                                    EditEvents& ev) {
    HandleEditChannel* channel = canvas.handle_edits();
    if (!channel) return;
    channel->refused = false;
    channel->applied_edit = false;
    if (channel->queue.empty()) return;
    const HandleEdit edit = channel->queue.front();
    channel->queue.pop_front();
    channel->applied_edit = true;
    channel->last = edit;
    const int n = static_cast<int>(points.size());
    const bool valid = edit.index >= 0 && edit.index < n;
    switch (edit.kind) {
        case HandleEdit::Kind::select:
            selected_ = valid ? edit.index : -1;
            break;
        case HandleEdit::Kind::move:
            if (!valid || active_ >= 0) { channel->refused = true; break; }
            points[std::size_t(edit.index)] = edit.world;
            ev.moved = true;
            active_ = selected_ = edit.index;
            keyboard_moved_ = true;
            break;
        case HandleEdit::Kind::add: {
            if (!options.allow_add || active_ >= 0) { channel->refused = true; break; }
            const std::size_t at = insertion_index(canvas, points, edit.world, options.closed);
            points.insert(points.begin() + static_cast<std::ptrdiff_t>(at), edit.world);
            ev.added = static_cast<int>(at);
            selected_ = ev.added;
            break;
        }
        case HandleEdit::Kind::remove:
            if (!valid || !options.allow_delete || points.size() <= options.min_points || active_ >= 0) {
                channel->refused = true;
                break;
            }
            points.erase(points.begin() + edit.index);
            ev.deleted = edit.index;
            hovered_ = selected_ = -1;
            break;
        case HandleEdit::Kind::cancel_drag:
            // The App restores the state from before the drag; the held
            // button does nothing more until it is released.
            active_ = -1;
            dragged_ = false;
            panning_ = false;
            break;
    }
}

void PointEditor::report(Canvas& canvas, const EditEvents& ev, const std::vector<glm::dvec2>& points) const {
    HandleEditChannel* channel = canvas.handle_edits();
    if (!channel) return;
    channel->served = true;
    channel->events = ev;
    channel->active = active_;
    channel->selected = selected_;
    channel->selected_at.reset();
    if (selected_ >= 0 && std::size_t(selected_) < points.size()) channel->selected_at = points[std::size_t(selected_)];
    channel->dragging = active_ >= 0 && !keyboard_moved_;
}

}  // namespace splinelab::ui
