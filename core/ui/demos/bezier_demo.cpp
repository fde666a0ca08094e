// Bezier curves: de Casteljau's construction, the Bernstein basis, the convex
// hull property and the tangent p'(t) = n * sum B_i^(n-1)(t) (P_(i+1) - P_i);
// splitting at t and degree elevation; and Bezier splines as in a vector
// drawing tool, with corner / aligned (G1) / smooth (C1) joints.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "bezier_spline_edit.hpp"
#include "math/bezier.hpp"
#include "math/closest_point.hpp"
#include "state/curve_scene.hpp"
#include "ui/legacy_demo.hpp"
#include "ui/function_plot.hpp"
#include "ui/point_editor.hpp"
#include "ui/tessellate.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

using Curve = BezierCurve<glm::dvec2>;
using Spline = BezierSpline<glm::dvec2>;
using Scene = state::BezierScene<glm::dvec2>;
namespace edit = bezier_edit;

const char* joint_name(JointType j) {
    switch (j) {
        case JointType::Corner: return "corner";
        case JointType::Aligned: return "aligned";
        case JointType::Smooth: return "smooth";
    }
    return "";
}

JointType next_joint(JointType j) {
    return j == JointType::Corner ? JointType::Aligned : j == JointType::Aligned ? JointType::Smooth
                                                                                 : JointType::Corner;
}

// Muted text that wraps at the panel's edge (for hints in any UI scale).
void hint(const char* text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("%s", text);
    ImGui::PopStyleColor();
}

bool all_coincide(const std::vector<glm::dvec2>& points) {
    for (const auto& p : points)
        if (p != points.front()) return false;
    return points.size() > 1;
}

// A path with one joint of each kind, so the continuity inspector shows C1, G1 and C0 side by side.
Scene default_spline() {
    Scene s;
    s.spline = true;
    s.points = {{-4, -1},   {-3.5, 1},    {-2.8, 1.5}, {-2, 1}, {-1.2, 0.5}, {-0.6, -1.2}, {0, -1},
                {1.2, -0.6}, {1.6, 0.6}, {2, 1.5},    {2.8, 1.2}, {3.5, -0.5}, {4, 0.5}};
    s.joints = {JointType::Smooth, JointType::Smooth, JointType::Aligned, JointType::Corner, JointType::Smooth};
    return s;
}

class BezierDemo final : public LegacyDemo {
public:
    BezierDemo() { reset(); }

    void reset() {
        curve_.points = {{-3.0, -1.5}, {-2.0, 1.5}, {1.0, 2.0}, {3.0, -1.0}};
        spline_ = default_spline();
        spline_mode_ = false;
        t_ = 0.4;
    }

    void advance(double dt) override {
        if (!playing_) return;
        const double end = spline_mode_ ? double(segment_count()) : 1.0;
        t_ += dt * 0.25 * (spline_mode_ ? 2.0 : 1.0);
        if (t_ > end) t_ -= end;
    }

    // [SECTION] panel

    void legacy_controls(Canvas& canvas) override {
        if (ImGui::RadioButton("One curve", !spline_mode_)) set_mode(false);
        same_line_if_fits("Spline path", ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x);
        if (ImGui::RadioButton("Spline path", spline_mode_)) set_mode(true);
        if (spline_mode_) spline_controls(canvas);
        else curve_controls(canvas);
    }

    void curve_controls(Canvas& canvas) {
        auto& points = curve_.points;
        ImGui::Text("Degree n = %d  (%d control points)", degree(), static_cast<int>(points.size()));
        if (ImGui::Button("Add point")) {
            const glm::dvec2 last = points.back();
            const glm::dvec2 prev = points.size() > 1 ? points[points.size() - 2] : last - glm::dvec2(1, 0);
            points.push_back(last + (last - prev) * 0.5 + glm::dvec2(0.0, 0.5));
            editor_.select(static_cast<int>(points.size()) - 1);
        }
        same_line_if_fits("Delete point");
        const bool can_delete = points.size() > 1;
        if (!can_delete) ImGui::BeginDisabled();
        if (ImGui::Button("Delete point")) {
            const int sel = editor_.selected();
            points.erase(points.begin() + (sel >= 0 ? sel : static_cast<int>(points.size()) - 1));
            editor_.select(-1);
        }
        if (!can_delete) ImGui::EndDisabled();
        if (ImGui::Button("Elevate degree [e]")) elevate();
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("The same curve with one more control point: degree %d → %d", degree(), degree() + 1);
        hint("Double-click: add, right-click: delete");

        parameter_slider("t", 1.0);
        split_controls();

        if (!Curve::from_points(points)) return;
        PlotSpec spec;
        spec.title = "Bernstein basis Bᵢⁿ(t), n = " + std::to_string(degree());
        spec.function_count = degree() + 1;
        spec.marker = t_;
        spec.highlight = editor_.hovered();
        const int n = degree();
        function_plot(spec, [n](int i, double x) { return bernstein(n, i, x); }, canvas.theme(), canvas.ui_scale(),
                      150.0f * canvas.ui_scale());
    }

    void split_controls() {
        hint("Split at t (overlay [s] shows both halves)");
        const auto curve = Curve::from_points(curve_.points);
        const bool inside = t_ > 0.01 && t_ < 0.99;
        ImGui::BeginDisabled(!curve || !inside);
        if (ImGui::Button("Keep [0, t]  [l]")) keep_half(true);
        same_line_if_fits("Keep [t, 1]  [r]");
        if (ImGui::Button("Keep [t, 1]  [r]")) keep_half(false);
        ImGui::EndDisabled();
        const bool cubic_or_less = curve && curve->degree() <= 3;
        ImGui::BeginDisabled(!cubic_or_less || !inside);
        if (ImGui::Button("As 2-segment spline [2]")) split_to_spline();
        ImGui::EndDisabled();
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            ImGui::SetTooltip(cubic_or_less ? "Both halves as segments of a spline, joined at p(t)"
                                            : "Spline segments are cubics: this needs degree 3 or less");
    }

    void spline_controls(Canvas& canvas) {
        const int anchors = static_cast<int>(edit::anchor_count(spline_));
        ImGui::Text("%d anchors, %d cubic segments", anchors, static_cast<int>(segment_count()));
        bool closed = spline_.closed;
        if (ImGui::Checkbox("Closed path", &closed)) {
            edit::set_closed(spline_, closed);
            t_ = std::min(t_, double(segment_count()));
        }

        const int sel = selected_anchor();
        if (sel < 0) {
            hint("Click an anchor or a handle to choose its joint type.");
        } else if (edit::is_open_end(spline_, std::size_t(sel))) {
            ImGui::Text("A%d is an end of the open path: no joint.", sel);
        } else {
            ImGui::Text("Joint at A%d  [j cycles]", sel);
            const JointType current = spline_.joints[std::size_t(sel)];
            const std::pair<const char*, JointType> choices[] = {{"Corner (C⁰)", JointType::Corner},
                                                                 {"Aligned (G¹)", JointType::Aligned},
                                                                 {"Smooth (C¹)", JointType::Smooth}};
            for (const auto& [label, joint] : choices) {
                if (joint != JointType::Corner) same_line_if_fits(label, ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x);
                if (ImGui::RadioButton(label, current == joint)) edit::set_joint(spline_, std::size_t(sel), joint);
            }
        }
        ImGui::BeginDisabled(sel < 0 || anchors <= 2);
        if (ImGui::Button("Delete anchor") && sel >= 0) delete_anchor(std::size_t(sel));
        ImGui::EndDisabled();
        same_line_if_fits("Insert anchor at u [i]");
        if (ImGui::Button("Insert anchor at u [i]")) insert_at_parameter();
        hint("Double-click near the path: insert an anchor (the shape stays); elsewhere: append one. "
             "Right-click an anchor: delete it.");

        parameter_slider("u", double(segment_count()));

        const auto [segment, local] = locate(t_);
        PlotSpec spec;
        spec.title = "Bernstein basis Bᵢ³(t) on segment " + std::to_string(segment);
        spec.function_count = 4;
        spec.marker = local;
        function_plot(spec, [](int i, double x) { return bernstein(3, i, x); }, canvas.theme(), canvas.ui_scale(),
                      150.0f * canvas.ui_scale());
    }

    void parameter_slider(const char* name, double end) {
        float t = static_cast<float>(t_);
        if (ImGui::SliderFloat(name, &t, 0.0f, static_cast<float>(end), "%.3f")) t_ = std::clamp(double(t), 0.0, end);
        ImGui::SameLine();
        if (ImGui::Button(playing_ ? "Pause" : "Play")) playing_ = !playing_;
    }

    // [SECTION] canvas

    void legacy_draw(Canvas& canvas) override {
        handle_action_keys();
        if (spline_mode_) draw_spline(canvas);
        else draw_curve(canvas);
    }

    void draw_curve(Canvas& canvas) {
        auto& points = curve_.points;
        EditorOptions opts;
        opts.min_points = 1;
        editor_.update(canvas, points, opts);

        const Theme& th = canvas.theme();
        const auto curve = Curve::from_points(points);
        if (!curve) {
            canvas.notice(curve.error());
            return;
        }
        if (show_hull_) draw_hull(canvas, points);
        if (show_polygon_) canvas.dashed_polyline(points, th.polygon, 1.5f * canvas.ui_scale(), 5.0f * canvas.ui_scale());

        const int samples = samples_for_polygon(canvas.view(), points);
        canvas.polyline(sample_curve([&](double t) { return curve->evaluate(t); }, 0.0, 1.0, samples), th.curve,
                        2.5f * canvas.ui_scale());
        char buf[32];
        std::snprintf(buf, sizeof buf, "p(%.2f)", t_);
        draw_parameter_figure(canvas, curve.value(), t_, buf);
        for (std::size_t i = 0; i < points.size(); ++i)
            draw_handle(canvas, points[i], static_cast<int>(i), canvas.handle_radius(), "P" + std::to_string(i));

        if (points.size() == 1)
            canvas.notice("One control point: a Bezier curve of degree 0 is just that point. "
                          "Double-click to add more.");
        else if (all_coincide(points))
            canvas.notice("All control points are in the same place, so the curve is a single point. "
                          "Drag one away.");
    }

    void draw_spline(Canvas& canvas) {
        std::vector<glm::dvec2> points = spline_.points;
        EditorOptions opts;
        opts.min_points = 0;
        opts.closed = spline_.closed;
        const EditEvents ev = editor_.update(canvas, points, opts);
        if (ev.added >= 0) add_at(canvas, points[std::size_t(ev.added)]);
        else if (ev.deleted >= 0) right_click(std::size_t(ev.deleted));
        else if (ev.moved && editor_.active() >= 0)
            edit::drag_point(spline_, std::size_t(editor_.active()), points[std::size_t(editor_.active())]);

        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        const auto spline = state::make_bezier_spline(spline_);
        if (!spline) {
            canvas.notice(spline.error());
            return;
        }
        t_ = std::clamp(t_, 0.0, double(spline->segment_count()));
        const auto segments = spline->segments();
        if (show_hull_)
            for (const auto& seg : segments) draw_hull(canvas, {seg.begin(), seg.end()});
        if (show_polygon_) {
            // The handles as a drawing tool shows them, and each segment's control polygon.
            for (const auto& seg : segments) {
                canvas.dashed_polyline({seg[1], seg[2]}, th.polygon, 1.0f * s, 5.0f * s);
                canvas.polyline({seg[0], seg[1]}, th.polygon, 1.5f * s);
                canvas.polyline({seg[2], seg[3]}, th.polygon, 1.5f * s);
            }
        }
        std::size_t collapsed = segments.size();
        for (std::size_t i = 0; i < segments.size(); ++i) {
            const std::vector<glm::dvec2> seg(segments[i].begin(), segments[i].end());
            if (all_coincide(seg)) collapsed = i;
            const double u0 = double(i);
            canvas.polyline(sample_curve([&](double u) { return spline->evaluate(u); }, u0, u0 + 1.0,
                                         samples_for_polygon(canvas.view(), seg)),
                            th.curve, 2.5f * s);
        }
        const auto [segment, local] = locate(t_);
        const auto piece = segments[segment];
        if (auto c = Curve::from_points({piece.begin(), piece.end()})) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "p(u=%.2f)", t_);
            draw_parameter_figure(canvas, c.value(), local, buf);
        }

        const int sel = selected_anchor();
        for (std::size_t i = 0; i < spline_.points.size(); ++i) {
            const auto role = edit::role_of(spline_, i);
            const bool anchor = role.role == edit::Role::Anchor;
            if (anchor && int(role.anchor) == sel)
                canvas.point(spline_.points[i], canvas.handle_radius() * 1.8f, th.point_active, th.point_outline);
            std::string label;
            if (anchor) {
                label = "A" + std::to_string(role.anchor);
                if (!edit::is_open_end(spline_, role.anchor))
                    label += std::string(" ") + joint_name(spline_.joints[role.anchor]);
            }
            draw_handle(canvas, spline_.points[i], int(i), canvas.handle_radius() * (anchor ? 1.0f : 0.75f), label);
        }
        if (collapsed < segments.size())
            canvas.notice("Segment " + std::to_string(collapsed) +
                          " has all four points in one place, so it is a single point. Drag one away.");
    }

    // de Casteljau's construction, the tangent and the split halves of one curve at t.
    void draw_parameter_figure(Canvas& canvas, const Curve& curve, double t, const std::string& label) {
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        if (show_construction_) {
            // Level k of the triangle holds the points after k rounds of
            // linear interpolation; each level gets its own colour.
            const auto levels = curve.de_casteljau_levels(t);
            for (std::size_t k = 1; k < levels.size(); ++k) {
                const ImU32 c = th.series_color(static_cast<int>(k) - 1);
                canvas.polyline(levels[k], c, 1.5f * s);
                for (const auto& p : levels[k]) canvas.point(p, 3.5f * s, c, th.point_outline);
            }
        }
        if (show_split_ && t > 0.0 && t < 1.0) {
            // The halves' control points are the outer edges of the de Casteljau
            // triangle: drawn over the construction, they trace its two sides.
            const auto [left, right] = curve.split(t);
            const ImU32 cl = th.series_color(3), cr = th.series_color(5);
            canvas.polyline(left.control(), cl, 3.0f * s);
            canvas.polyline(right.control(), cr, 3.0f * s);
            for (const auto& p : left.control()) canvas.point(p, 4.0f * s, cl, th.point_outline);
            for (const auto& p : right.control()) canvas.point(p, 4.0f * s, cr, th.point_outline);
            canvas.label(left.control()[left.control().size() / 2], "[0, t]", cl, {-40, 14});
            canvas.label(right.control()[right.control().size() / 2], "[t, 1]", cr, {8, 14});
        }
        if (show_tangent_) {
            const glm::dvec2 p = curve.evaluate(t);
            // p'(t) spans the parameter interval: drawn at 1/n of its length it
            // matches the last de Casteljau segment.
            const glm::dvec2 d = curve.tangent(t) / std::max(1.0, double(curve.degree()));
            canvas.arrow(p, p + d, th.tangent, 2.5f * s);
            canvas.point(p, 5.0f * s, th.marker, th.point_outline);
            canvas.label(p, label, th.marker);
        }
    }

    void draw_hull(Canvas& canvas, const std::vector<glm::dvec2>& points) {
        const Theme& th = canvas.theme();
        const auto hull = convex_hull(points);
        canvas.filled_convex(hull, th.hull_fill);
        canvas.polyline(hull, th.hull_edge, 1.0f * canvas.ui_scale(), true);
    }

    void draw_handle(Canvas& canvas, glm::dvec2 at, int index, float radius, const std::string& label) {
        const Theme& th = canvas.theme();
        const bool hot = index == editor_.hovered() || index == editor_.active();
        const ImU32 fill = index == editor_.active() ? th.point_active : hot ? th.point_hover : th.point;
        canvas.point(at, radius * (hot ? 1.35f : 1.0f), fill, th.point_outline);
        if (!label.empty()) canvas.label(at, label, th.text);
    }

    // [SECTION] state

    state::Json save_state() const override {
        state::Json j = state::curve_scene_fields<glm::dvec2>(spline_mode_ ? spline_ : curve_);
        j["t"] = t_;
        return j;
    }

    std::string load_state(const state::Json& doc) override {
        auto parsed = state::parse_curve_scene<glm::dvec2>({"bezier", doc});
        if (!parsed) return parsed.error();
        Scene bez = std::get<Scene>(parsed.value());
        double t_end = 1.0;
        if (bez.spline) {
            auto spline = state::make_bezier_spline(bez);
            if (!spline) return spline.error();
            bez.joints.resize(spline->anchors().size(), JointType::Corner);
            bez = state::bezier_scene_from_spline(spline.value(), bez.joints);  // joints enforced
            t_end = double(spline->segment_count());
        } else {
            if (auto c = Curve::from_points(bez.points); !c) return c.error();
            if (bez.closed || !bez.joints.empty())
                return "\"joints\" and \"closed\" belong to spline mode (\"spline\": true)";
        }
        auto t = state::read_number(doc, "t", bez.spline ? 0.5 : 0.4, 0.0, t_end);
        if (!t) return t.error();
        if (bez.spline != spline_mode_) editor_.select(-1);
        spline_mode_ = bez.spline;
        (spline_mode_ ? spline_ : curve_) = std::move(bez);
        t_ = t.value();
        return "";
    }

    OverlayList overlays() override {
        return {{"polygon", "Control polygon / handles", 'p', &show_polygon_},
                {"hull", "Convex hull", 'h', &show_hull_},
                {"construction", "de Casteljau construction", 'c', &show_construction_},
                {"tangent", "Point and tangent at t", 't', &show_tangent_},
                {"split", "Split at t: both halves", 's', &show_split_}};
    }

    std::string explanation() const override {
        std::string text =
            "A Bezier curve of degree n blends its n+1 control points with the Bernstein "
            "polynomials: p(t) = Σ Bᵢⁿ(t) Pᵢ, with Bᵢⁿ(t) = C(n,i) tⁱ (1−t)ⁿ⁻ⁱ. The weights are "
            "never negative and always sum to 1, so the curve stays inside the convex hull of its "
            "points. It starts at P₀ and ends at Pₙ, leaving along P₀P₁ and arriving along Pₙ₋₁Pₙ.\n\n"
            "de Casteljau's construction finds p(t) by repeated linear interpolation: split every "
            "edge of the polygon at ratio t, join the new points, and repeat until one point is "
            "left. The last segment it draws is tangent to the curve, and the derivative is itself a "
            "Bezier curve of degree n−1: p'(t) = n Σ Bᵢⁿ⁻¹(t) (Pᵢ₊₁ − Pᵢ).\n\n"
            "The same triangle splits the curve: the first point of every level gives the control "
            "polygon of the part on [0, t], the last point of every level the part on [t, 1]. "
            "Degree elevation adds a control point without changing the curve: "
            "Qᵢ = i/(n+1) Pᵢ₋₁ + (1 − i/(n+1)) Pᵢ.";
        if (spline_mode_)
            text += "\n\nA spline path joins cubic segments (Aᵢ, outᵢ, inᵢ₊₁, Aᵢ₊₁), each on a unit "
                    "interval of u. At an anchor the derivatives from the two sides are 3(outᵢ − Aᵢ) and "
                    "3(Aᵢ − inᵢ). A corner leaves both handles free (C⁰ only). An aligned joint keeps "
                    "them on one line through the anchor, so the tangent direction is shared (G¹) while "
                    "the lengths may differ. A smooth joint mirrors them, inᵢ = 2Aᵢ − outᵢ, so the "
                    "derivative itself is continuous (C¹). Dragging a handle moves its partner to keep "
                    "the joint's rule.";
        return text;
    }

    std::vector<std::string> formulas() const override {
        return {R"(p(t) = \sum_{i=0}^{n} B_i^n(t)\,P_i,\qquad B_i^n(t) = \binom{n}{i} t^i (1-t)^{n-i})",
                R"(P_i^{(k)} = (1-t)\,P_i^{(k-1)} + t\,P_{i+1}^{(k-1)},\qquad p(t) = P_0^{(n)})",
                R"(p'(t) = n \sum_{i=0}^{n-1} B_i^{n-1}(t)\,(P_{i+1} - P_i))",
                R"(Q_i = \tfrac{i}{n+1}\,P_{i-1} + \left(1 - \tfrac{i}{n+1}\right) P_i,\qquad i = 0, \dots, n+1)",
                R"(p'(A_i^-) = 3\,(A_i - \mathrm{in}_i),\quad p'(A_i^+) = 3\,(\mathrm{out}_i - A_i),\qquad )"
                R"(\text{smooth: } \mathrm{in}_i = 2A_i - \mathrm{out}_i)"};
    }

    std::vector<Preset> presets() const override {
        const auto spline_preset = [](const Scene& s, double u) {
            state::Json j = state::curve_scene_fields<glm::dvec2>(s);
            j["t"] = u;
            return j;
        };
        Scene closed;
        closed.spline = true;
        closed.closed = true;
        // A circle of four smooth anchors: handles 0.5523 r long (the usual cubic circle constant).
        const double k = 0.5523 * 2.5;
        closed.points = {{2.5, 0}, {2.5, k}, {k, 2.5}, {0, 2.5}, {-k, 2.5}, {-2.5, k},
                         {-2.5, 0}, {-2.5, -k}, {-k, -2.5}, {0, -2.5}, {k, -2.5}, {2.5, -k}};
        closed.joints = std::vector<JointType>(4, JointType::Smooth);
        return {{"Cubic arch", {{"points", {{-3, -1.5}, {-2, 1.5}, {1, 2}, {3, -1}}}, {"t", 0.4}}},
                {"S-curve", {{"points", {{-3, -1}, {-1, 3}, {1, -3}, {3, 1}}}, {"t", 0.5}}},
                {"Quadratic", {{"points", {{-2, -1}, {0, 2}, {2, -1}}}, {"t", 0.5}}},
                {"Loop", {{"points", {{-2, 0}, {3, 2.5}, {-3, 2.5}, {2, 0}}}, {"t", 0.5}}},
                {"Degree 6", {{"points", {{-3, 0}, {-2.5, 2}, {-1, -1}, {0, 2.5}, {1, -1}, {2.5, 2}, {3, 0}}},
                              {"t", 0.5}}},
                {"Split a cubic at t",
                 {{"points", {{-3, -1.5}, {-2, 1.5}, {1, 2}, {3, -1}}},
                  {"t", 0.4},
                  {"overlays", {{"split", true}, {"construction", true}, {"hull", false}}}}},
                {"Spline: corner, aligned, smooth", spline_preset(default_spline(), 0.5)},
                {"Spline: closed circle", spline_preset(closed, 0.5)}};
    }

    std::optional<PiecewiseCurve<glm::dvec2>> inspected_curve() const override {
        if (spline_mode_) {
            auto s = state::make_bezier_spline(spline_);
            if (!s) return std::nullopt;
            return piecewise_from(s.value());
        }
        auto c = Curve::from_points(curve_.points);
        if (!c) return std::nullopt;
        return piecewise_from(c.value());
    }

    std::vector<glm::dvec2> legacy_handles() const override { return spline_mode_ ? spline_.points : curve_.points; }

private:
    int degree() const { return static_cast<int>(curve_.points.size()) - 1; }
    std::size_t segment_count() const {
        const std::size_t a = edit::anchor_count(spline_);
        return spline_.closed ? a : a - 1;
    }
    // The segment holding u and the local parameter in it.
    std::pair<std::size_t, double> locate(double u) const {
        const std::size_t segs = segment_count();
        const auto i = std::min(static_cast<std::size_t>(std::max(0.0, std::floor(u))), segs - 1);
        return {i, std::clamp(u - double(i), 0.0, 1.0)};
    }
    int selected_anchor() const {
        const int sel = editor_.selected();
        if (!spline_mode_ || sel < 0 || std::size_t(sel) >= spline_.points.size()) return -1;
        return int(edit::role_of(spline_, std::size_t(sel)).anchor);
    }

    void set_mode(bool spline) {
        if (spline == spline_mode_) return;
        spline_mode_ = spline;
        editor_.select(-1);
        t_ = spline ? std::min(0.5, double(segment_count())) : 0.4;
    }

    void keep_half(bool left) {
        const auto curve = Curve::from_points(curve_.points);
        if (!curve) return;
        const auto halves = curve->split(t_);
        curve_.points = left ? halves.first.control() : halves.second.control();
        t_ = 0.5;
        editor_.select(-1);
    }

    void insert_at_parameter() {
        const auto [segment, local] = locate(t_);
        if (edit::split_segment(spline_, segment, local)) editor_.select(int(edit::anchor_point(segment + 1)));
    }

    void delete_anchor(std::size_t anchor) {
        if (edit::delete_anchor(spline_, anchor)) editor_.select(-1);
        t_ = std::min(t_, double(segment_count()));
    }

    // Double-click: on the path, split the segment there; elsewhere, append.
    void add_at(const Canvas& canvas, glm::dvec2 world) {
        const auto spline = state::make_bezier_spline(spline_);
        if (!spline) return;
        const Spline& sp = spline.value();
        const double end = double(sp.segment_count());
        const auto path = function_curve([&](double u) { return sp.evaluate(u); },
                                         [&](double u) { return sp.derivative(u); },
                                         [&](double u) { return sp.second_derivative(u); }, 0.0, end);
        const auto nearest = closest_point(path, world, 32 * sp.segment_count());
        const double px = nearest.distance * canvas.view().pixels_per_unit();
        if (px <= 1.5 * double(canvas.pick_radius())) {
            const auto [segment, local] = locate(nearest.parameter);
            if (edit::split_segment(spline_, segment, local)) editor_.select(int(edit::anchor_point(segment + 1)));
            else editor_.select(-1);
        } else if (edit::append_anchor(spline_, world)) {
            editor_.select(int(edit::anchor_point(edit::anchor_count(spline_) - 1)));
        }
    }

    // Right-click deletes an anchor (with its handles); handles stay.
    void right_click(std::size_t point) {
        const auto role = edit::role_of(spline_, point);
        if (role.role == edit::Role::Anchor) delete_anchor(role.anchor);
        editor_.select(-1);
    }

    // The panel's actions on keys, for presenting: e l r 2 (one curve), j i (spline).
    void handle_action_keys() {
        const ImGuiIO& io = ImGui::GetIO();
        if (io.WantTextInput || io.KeyCtrl || io.KeyAlt || io.KeySuper) return;
        for (int i = 0; i < io.InputQueueCharacters.Size; ++i) {
            const auto c = static_cast<char>(std::tolower(static_cast<int>(io.InputQueueCharacters[i])));
            if (spline_mode_) {
                const int sel = selected_anchor();
                if (c == 'j' && sel >= 0 && !edit::is_open_end(spline_, std::size_t(sel)))
                    edit::set_joint(spline_, std::size_t(sel), next_joint(spline_.joints[std::size_t(sel)]));
                if (c == 'i') insert_at_parameter();
            } else if (c == 'e') {
                elevate();
            } else if ((c == 'l' || c == 'r') && t_ > 0.01 && t_ < 0.99) {
                keep_half(c == 'l');
            } else if (c == '2') {
                split_to_spline();
            }
        }
    }

    void elevate() {
        if (auto c = Curve::from_points(curve_.points)) curve_.points = c->elevated().control();
        editor_.select(-1);
    }

    void split_to_spline() {
        const auto curve = Curve::from_points(curve_.points);
        if (!curve) return;
        if (auto s = edit::spline_from_split(curve.value(), t_)) {
            spline_ = *s;
            spline_mode_ = true;
            t_ = 1.0;
            editor_.select(int(edit::anchor_point(1)));
        }
    }

    Scene curve_;    // one curve: its control points
    Scene spline_;   // the path: a0 out0 in1 a1 ..., one joint per anchor
    bool spline_mode_ = false;
    double t_ = 0.4; // curve: t in [0, 1]; spline: u in [0, segments]
    bool playing_ = false;
    bool show_polygon_ = true;
    bool show_hull_ = true;
    bool show_construction_ = true;
    bool show_tangent_ = true;
    bool show_split_ = false;
    PointEditor editor_;
};

}  // namespace

SPLINELAB_REGISTER_LEGACY_DEMO(30, "bezier", "Bezier curves",
                        "de Casteljau's construction, the Bernstein basis, splitting, degree elevation and "
                        "spline paths with corner, aligned and smooth joints",
                        BezierDemo);

}  // namespace splinelab::ui
