#include "bezier_spline_edit.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <imgui.h>

#include "i18n/translate.hpp"
#include "math/closest_point.hpp"
#include "ui/demos/bezier_drawing.hpp"
#include "ui/tessellate.hpp"
#include "ui/widgets.hpp"
#include "ui/handles.hpp"

namespace splinelab::ui::bezier_edit {

std::optional<int> add_at(Scene& scene, const Canvas& canvas, glm::dvec2 world) {
    const auto spline = state::make_bezier_spline(scene);
    if (!spline) return std::nullopt;
    const auto& sp = spline.value();
    const auto path = function_curve([&](double u) { return sp.evaluate(u); },
                                     [&](double u) { return sp.derivative(u); },
                                     [&](double u) { return sp.second_derivative(u); }, 0.0,
                                     double(sp.segment_count()));
    const auto nearest = closest_point(path, world, 32 * sp.segment_count());
    if (nearest.distance * canvas.view().pixels_per_unit() <= 1.5 * double(canvas.pick_radius()))
        return insert_at(scene, nearest.parameter);
    if (append_anchor(scene, world)) return int(anchor_point(anchor_count(scene) - 1));
    return std::nullopt;
}

void apply_events(Scene& scene, const Canvas& canvas, PointEditor& editor, const EditEvents& ev,
                  const std::vector<glm::dvec2>& moved) {
    if (ev.added >= 0) {
        if (auto select = add_at(scene, canvas, moved[std::size_t(ev.added)])) editor.select(*select);
    } else if (ev.deleted >= 0) {
        delete_point(scene, std::size_t(ev.deleted));
        editor.select(-1);
    } else if (ev.moved && editor.active() >= 0) {
        drag_point(scene, std::size_t(editor.active()), moved[std::size_t(editor.active())]);
    }
}

void draw_path(Canvas& canvas, const Spline& spline, bool hulls, bool handles) {
    const Theme& th = canvas.theme();
    const float s = canvas.ui_scale();
    const auto segments = spline.segments();
    std::size_t collapsed = segments.size();
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const std::vector<glm::dvec2> seg(segments[i].begin(), segments[i].end());
        if (hulls) canvas.convex_hull(seg);
        if (handles) {
            canvas.dashed_polyline({seg[1], seg[2]}, th.polygon, 1.0f * s, 5.0f * s);
            canvas.polyline({seg[0], seg[1]}, th.polygon, 1.5f * s);
            canvas.polyline({seg[2], seg[3]}, th.polygon, 1.5f * s);
        }
        if (std::all_of(seg.begin(), seg.end(), [&](glm::dvec2 p) { return p == seg[0]; })) collapsed = i;
    }
    for (std::size_t i = 0; i < segments.size(); ++i)
        canvas.polyline(sample_curve([&](double u) { return spline.evaluate(u); }, double(i), double(i) + 1.0,
                                     samples_for_polygon(canvas.view(), {segments[i].begin(), segments[i].end()})),
                        th.curve, 2.5f * s);
    if (collapsed < segments.size())
        canvas.notice(i18n::format(
            i18n::tr("Segment {index} has all four points in one place, so it is a single point. Drag one away."),
            {{"index", collapsed}}));
}

void path_panel(const Canvas& canvas, const Scene& scene, int sel, double u) {
    const std::size_t segments = segment_count(scene);
    const char* text =
        // TRANSLATORS: a path of {anchors} anchors (always two or more) and {count} cubic segments.
        i18n::trn("{anchors} anchors, {count} cubic segment", "{anchors} anchors, {count} cubic segments", segments);
    const std::string summary = i18n::format(text, {{"anchors", anchor_count(scene)}, {"count", segments}});
    fitting_text(summary);
    if (sel < 0) {
        hint_text(i18n::tr("Click an anchor or a handle to choose its joint type."));
    } else {
        const char* joint = is_open_end(scene, std::size_t(sel)) ? i18n::tr("A{index} is an end of the open path: no joint.")
                                                                 : i18n::tr("Joint at A{index}");
        fitting_text(i18n::format(joint, {{"index", sel}}));
    }
    hint_text(i18n::tr("Double-click near the path: insert an anchor (the shape stays); elsewhere: append one. "
                       "Right-click an anchor: delete it."));
    const auto [segment, local] = locate(scene, u);
    bernstein_plot(canvas, i18n::format(i18n::tr("Bernstein basis Bᵢ³(t) on segment {index}"), {{"index", segment}}), 3,
                   local);
}

namespace {

// "A2 smooth": an anchor's name with its joint type; an open end has none.
std::string anchor_label(const Scene& scene, std::size_t anchor) {
    const i18n::Arg index{"index", anchor};
    if (is_open_end(scene, anchor)) return i18n::format("A{index}", {index});
    // One whole label per joint type (JointType's order), so a translation may
    // put the type before the name.
    switch (scene.joints[anchor]) {
    // TRANSLATORS: the label of anchor A{index} with its joint type (free handles).
    case JointType::Corner: return i18n::format(i18n::tr("A{index} corner"), {index});
    // TRANSLATORS: the label of anchor A{index} with its joint type (handles on one line, G1).
    case JointType::Aligned: return i18n::format(i18n::tr("A{index} aligned"), {index});
    // TRANSLATORS: the label of anchor A{index} with its joint type (mirrored handles, C1).
    case JointType::Smooth: return i18n::format(i18n::tr("A{index} smooth"), {index});
    }
    return i18n::format("A{index}", {index});
}

}  // namespace

void draw_path_points(Canvas& canvas, const Scene& scene, const PointEditor& editor, int selected) {
    const Theme& th = canvas.theme();
    for (std::size_t i = 0; i < scene.points.size(); ++i) {
        const PointRole role = role_of(scene, i);
        const HandleState state = handle_state(editor, int(i));
        if (role.role != Role::Anchor) {
            const float r = 0.75f * handle_radius(canvas, state);
            canvas.point(scene.points[i], r, handle_fill(th, state), th.point_outline);
            continue;
        }
        if (int(role.anchor) == selected)
            canvas.point(scene.points[i], canvas.handle_radius() * 1.8f, th.point_active, th.point_outline);
        draw_handle(canvas, scene.points[i], state, anchor_label(scene, role.anchor));
    }
}

}  // namespace splinelab::ui::bezier_edit
