// Bezier curves: de Casteljau's construction, the Bernstein basis, the convex
// hull property and the tangent p'(t) = n * sum B_i^(n-1)(t) (P_(i+1) - P_i);
// splitting at t and degree elevation; and Bezier splines as in a vector
// drawing tool, with corner / aligned (G1) / smooth (C1) joints.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "bezier_spline_edit.hpp"
#include "math/bezier.hpp"
#include "math/closest_point.hpp"
#include "ui/curve_demo.hpp"
#include "ui/description.hpp"
#include "ui/function_plot.hpp"
#include "ui/handles.hpp"
#include "ui/scene_demo.hpp"
#include "ui/tessellate.hpp"

namespace splinelab::ui {
namespace {

using Curve = BezierCurve<glm::dvec2>;
using Scene = state::BezierScene<glm::dvec2>;
namespace edit = bezier_edit;

struct Doc {
    Scene curve;   // one curve: its control points
    Scene spline;  // the path: a0 out0 in1 a1 ..., one joint per anchor
    bool spline_mode = false;
    double t = 0.4;  // curve: t in [0, 1]; spline: u in [0, segments]
};

enum Overlay : std::size_t { polygon, hull, construction, tangent, split };

constexpr JointType kJoints[] = {JointType::Corner, JointType::Aligned, JointType::Smooth};
const char* const kJointNames[] = {"corner", "aligned", "smooth"};

std::size_t joint_index(JointType j) {
    return std::size_t(std::find(std::begin(kJoints), std::end(kJoints), j) - std::begin(kJoints));
}

bool all_coincide(const std::vector<glm::dvec2>& points) {
    return points.size() > 1 && std::all_of(points.begin(), points.end(), [&](auto p) { return p == points[0]; });
}

// Muted text that wraps at the panel's edge (for hints in any UI scale).
void hint(const char* text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("%s", text);
    ImGui::PopStyleColor();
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

class BezierDemo final : public SceneDemo<Doc> {
public:
    BezierDemo() {
        doc_.curve.points = {{-3.0, -1.5}, {-2.0, 1.5}, {1.0, 2.0}, {3.0, -1.0}};
        doc_.spline = default_spline();
        add_control({"mode", "Shape", ControlKind::choice, 0, 1, 0, {"One curve", "Spline path"},
                     "One Bezier curve of any degree, or a path of cubic segments."},
                    [this] { return doc_.spline_mode ? 1.0 : 0.0; }, [this](double v) { set_mode(v != 0.0); });
        declare_curve_controls();
        declare_spline_controls();
        bind({"t", "t", ControlKind::slider, 0, 1, 0.01, {}, "The parameter (u on a path) of the marked point."},
             &Doc::t)
            .range = [this] { return ControlRange{0.0, end()}; };
        mark_parameter_control();
        // Not declare_parameter: its key p is the polygon overlay's here.
        add_control({"play", "Play", ControlKind::checkbox, 0, 1, 0, {}, "Runs t along the curve, looping."},
                    [this] { return playing_ ? 1.0 : 0.0; }, [this](double v) { playing_ = v != 0.0; });
    }

    void declare_curve_controls() {
        const auto curve_mode = [this] { return !doc_.spline_mode; };
        add_button("add_point", "Add point", "A control point after the last one.", 0, curve_mode,
                   [this] { add_point(); });
        add_button("delete_point", "Delete point", "Deletes the selected (else the last) control point.", 0,
                   [this] { return !doc_.spline_mode && doc_.curve.points.size() > 1; }, [this] { delete_point(); });
        add_button("elevate", "Elevate degree", "The same curve with one more control point.", 'e', curve_mode,
                   [this] { elevate(); });
        const auto splittable = [this] {
            return !doc_.spline_mode && doc_.t > 0.01 && doc_.t < 0.99 && Curve::from_points(doc_.curve.points);
        };
        add_button("keep_left", "Keep [0, t]", "Replaces the curve by its part on [0, t].", 'l', splittable,
                   [this] { keep_half(true); });
        add_button("keep_right", "Keep [t, 1]", "Replaces the curve by its part on [t, 1].", 'r', splittable,
                   [this] { keep_half(false); });
        add_button("split_to_spline", "As 2-segment spline",
                   "Both halves as the segments of a spline joined at p(t) (needs degree 3 or less).", '2',
                   [this, splittable] { return splittable() && doc_.curve.points.size() <= 4; },
                   [this] { split_to_spline(); });
    }

    void declare_spline_controls() {
        add_control({"closed", "Closed path", ControlKind::checkbox, 0, 1, 0, {}, "Joins the last anchor to the first."},
                    [this] { return doc_.spline.closed ? 1.0 : 0.0; },
                    [this](double v) {
                        edit::set_closed(doc_.spline, v != 0.0);
                        clamp_t();
                    })
            .enabled = [this] { return doc_.spline_mode; };
        add_control({"joint", "Joint", ControlKind::choice, 0, 2, 0, {"Corner (C⁰)", "Aligned (G¹)", "Smooth (C¹)"},
                     "How the selected anchor ties its handles: free, on one line, or mirrored.", 'j'},
                    [this] { return double(joint_index(doc_.spline.joints[selected_joint()])); },
                    [this](double v) { edit::set_joint(doc_.spline, selected_joint(), kJoints[std::size_t(v)]); })
            .enabled = [this] {
                return selected_anchor() >= 0 && !edit::is_open_end(doc_.spline, std::size_t(selected_anchor()));
            };
        add_button("delete_anchor", "Delete anchor", "Deletes the selected anchor with its handles.", 0,
                   [this] { return selected_anchor() >= 0 && edit::anchor_count(doc_.spline) > 2; },
                   [this] { delete_anchor(std::size_t(selected_anchor())); });
        add_button("insert_anchor", "Insert anchor at u", "Splits the segment at u; the shape stays.", 'i',
                   [this] { return doc_.spline_mode; }, [this] { insert_at(doc_.t); });
    }

    void advance(double dt) override {
        if (!playing_) return;
        doc_.t += dt * (doc_.spline_mode ? 0.5 : 0.25);
        if (doc_.t > end()) doc_.t -= end();
    }

    void panel(Canvas& canvas, const Overlays&) override {
        if (!doc_.spline_mode) {
            ImGui::Text("Degree n = %d  (%d control points)", degree(), static_cast<int>(doc_.curve.points.size()));
            hint("Double-click: add, right-click: delete. Overlay [s] shows both halves of a split.");
            if (!Curve::from_points(doc_.curve.points)) return;
            PlotSpec spec;
            spec.title = "Bernstein basis Bᵢⁿ(t), n = " + std::to_string(degree());
            spec.function_count = degree() + 1;
            spec.marker = doc_.t;
            spec.highlight = editor_.hovered();
            const int n = degree();
            function_plot(spec, [n](int i, double x) { return bernstein(n, i, x); }, canvas.theme(), canvas.ui_scale(),
                          150.0f * canvas.ui_scale());
            return;
        }
        ImGui::Text("%d anchors, %d cubic segments", int(edit::anchor_count(doc_.spline)), int(segment_count()));
        const int sel = selected_anchor();
        if (sel < 0) hint("Click an anchor or a handle to choose its joint type.");
        else if (edit::is_open_end(doc_.spline, std::size_t(sel))) ImGui::Text("A%d is an end of the open path: no joint.", sel);
        else ImGui::Text("Joint at A%d", sel);
        hint("Double-click near the path: insert an anchor (the shape stays); elsewhere: append one. "
                            "Right-click an anchor: delete it.");
        const auto [segment, local] = locate(doc_.t);
        PlotSpec spec;
        spec.title = "Bernstein basis Bᵢ³(t) on segment " + std::to_string(segment);
        spec.function_count = 4;
        spec.marker = local;
        function_plot(spec, [](int i, double x) { return bernstein(3, i, x); }, canvas.theme(), canvas.ui_scale(),
                      150.0f * canvas.ui_scale());
    }

    void draw(Canvas& canvas, const Overlays& ov) override {
        shown_mode_ = doc_.spline_mode;
        if (doc_.spline_mode) draw_spline(canvas, ov);
        else draw_curve(canvas, ov);
    }

    std::optional<PiecewiseCurve<glm::dvec2>> inspected_curve() const override {
        return inspect_curve(doc_.spline_mode ? doc_.spline : doc_.curve, 1);
    }

    std::vector<glm::dvec2> handles(const Overlays&) const override { return scene().points; }

    std::string describe_scene(const Overlays&) const override {
        const auto& p = scene().points;
        if (doc_.spline_mode) {
            static const char* kinds[] = {"corner", "aligned", "smooth"};
            std::string joints;
            for (JointType j : doc_.spline.joints) joints += (joints.empty() ? "" : ", ") + std::string(kinds[int(j)]);
            return "A path of " + counted(p.size() / 3, "cubic segment") + "; anchor types: " + joints + ".";
        }
        static const char* names[] = {"Constant", "Linear", "Quadratic", "Cubic", "Quartic", "Quintic"};
        const int n = degree();
        if (n < 1) return "";
        const std::string name = n <= 5 ? names[n] : "Degree " + std::to_string(n);
        return name + " Bezier curve: it leaves P0 towards P1 and arrives at P" + std::to_string(n) + " from P" +
               std::to_string(n - 1) + ". It stays inside the convex hull of its control points, a polygon with " +
               std::to_string(convex_hull(p).size()) + " corners.";
    }

private:
    // [SECTION] canvas

    void draw_curve(Canvas& canvas, const Overlays& ov) {
        auto& points = doc_.curve.points;
        EditorOptions opts;
        opts.min_points = 1;
        editor_.update(canvas, points, opts);
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        const auto curve = Curve::from_points(points);
        if (!curve) return canvas.notice(curve.error());
        if (ov[hull]) draw_hull(canvas, points);
        if (ov[polygon]) canvas.dashed_polyline(points, th.polygon, 1.5f * s, 5.0f * s);
        canvas.polyline(sample_curve([&](double u) { return curve->evaluate(u); }, 0.0, 1.0,
                                     samples_for_polygon(canvas.view(), points)),
                        th.curve, 2.5f * s);
        char buf[32];
        std::snprintf(buf, sizeof buf, "p(%.2f)", doc_.t);
        draw_parameter_figure(canvas, ov, curve.value(), doc_.t, buf);
        draw_handles(canvas, points, editor_);
        if (points.size() == 1)
            canvas.notice("One control point: a Bezier curve of degree 0 is just that point. Double-click to add more.");
        else if (all_coincide(points))
            canvas.notice("All control points are in the same place, so the curve is a single point. Drag one away.");
    }

    void draw_spline(Canvas& canvas, const Overlays& ov) {
        Scene& sc = doc_.spline;
        std::vector<glm::dvec2> points = sc.points;
        EditorOptions opts;
        opts.min_points = 0;
        opts.closed = sc.closed;
        const EditEvents ev = editor_.update(canvas, points, opts);
        if (ev.added >= 0) add_at(canvas, points[std::size_t(ev.added)]);
        else if (ev.deleted >= 0) right_click(std::size_t(ev.deleted));
        else if (ev.moved && editor_.active() >= 0)
            edit::drag_point(sc, std::size_t(editor_.active()), points[std::size_t(editor_.active())]);

        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        const auto spline = state::make_bezier_spline(sc);
        if (!spline) return canvas.notice(spline.error());
        clamp_t();
        const auto segments = spline->segments();
        for (const auto& seg : segments) {
            if (ov[hull]) draw_hull(canvas, {seg.begin(), seg.end()});
            if (!ov[polygon]) continue;
            // The handles as a drawing tool shows them, and each segment's control polygon.
            canvas.dashed_polyline({seg[1], seg[2]}, th.polygon, 1.0f * s, 5.0f * s);
            canvas.polyline({seg[0], seg[1]}, th.polygon, 1.5f * s);
            canvas.polyline({seg[2], seg[3]}, th.polygon, 1.5f * s);
        }
        std::size_t collapsed = segments.size();
        for (std::size_t i = 0; i < segments.size(); ++i) {
            const std::vector<glm::dvec2> seg(segments[i].begin(), segments[i].end());
            if (all_coincide(seg)) collapsed = i;
            canvas.polyline(sample_curve([&](double u) { return spline->evaluate(u); }, double(i), double(i) + 1.0,
                                         samples_for_polygon(canvas.view(), seg)),
                            th.curve, 2.5f * s);
        }
        const auto [segment, local] = locate(doc_.t);
        if (auto c = Curve::from_points({segments[segment].begin(), segments[segment].end()})) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "p(u=%.2f)", doc_.t);
            draw_parameter_figure(canvas, ov, c.value(), local, buf);
        }
        const int sel = selected_anchor();
        for (std::size_t i = 0; i < sc.points.size(); ++i) {
            const auto role = edit::role_of(sc, i);
            const HandleState state = handle_state(editor_, int(i));
            if (role.role != edit::Role::Anchor) {  // a handle: smaller, unnamed
                canvas.point(sc.points[i], 0.75f * handle_radius(canvas, state), handle_fill(th, state), th.point_outline);
                continue;
            }
            if (int(role.anchor) == sel)
                canvas.point(sc.points[i], canvas.handle_radius() * 1.8f, th.point_active, th.point_outline);
            std::string name = "A" + std::to_string(role.anchor);
            if (!edit::is_open_end(sc, role.anchor)) name += std::string(" ") + kJointNames[joint_index(sc.joints[role.anchor])];
            draw_handle(canvas, sc.points[i], state, name);
        }
        if (collapsed < segments.size())
            canvas.notice("Segment " + std::to_string(collapsed) +
                          " has all four points in one place, so it is a single point. Drag one away.");
    }

    // de Casteljau's construction, the tangent and the split halves of one curve at t.
    void draw_parameter_figure(Canvas& canvas, const Overlays& ov, const Curve& curve, double t,
                               const std::string& label) const {
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        if (ov[construction]) {
            // Level k of the triangle holds the points after k rounds of
            // linear interpolation; each level gets its own colour.
            const auto levels = curve.de_casteljau_levels(t);
            for (std::size_t k = 1; k < levels.size(); ++k) {
                const ImU32 c = th.series_color(static_cast<int>(k) - 1);
                canvas.polyline(levels[k], c, 1.5f * s);
                for (const auto& p : levels[k]) canvas.point(p, 3.5f * s, c, th.point_outline);
            }
        }
        if (ov[split] && t > 0.0 && t < 1.0) {
            // The halves' control points are the outer edges of the de Casteljau
            // triangle: drawn over the construction, they trace its two sides.
            const auto [left, right] = curve.split(t);
            const ImU32 cl = th.series_color(3), cr = th.series_color(5);
            for (const auto& [half, colour] : {std::pair{&left, cl}, std::pair{&right, cr}}) {
                canvas.polyline(half->control(), colour, 3.0f * s);
                for (const auto& p : half->control()) canvas.point(p, 4.0f * s, colour, th.point_outline);
            }
            canvas.label(left.control()[left.control().size() / 2], "[0, t]", cl, {-40, 14});
            canvas.label(right.control()[right.control().size() / 2], "[t, 1]", cr, {8, 14});
        }
        if (ov[tangent]) {
            const glm::dvec2 p = curve.evaluate(t);
            // p'(t) spans the parameter interval: drawn at 1/n of its length it
            // matches the last de Casteljau segment.
            const glm::dvec2 d = curve.tangent(t) / std::max(1.0, double(curve.degree()));
            canvas.arrow(p, p + d, th.tangent, 2.5f * s);
            canvas.point(p, 5.0f * s, th.marker, th.point_outline);
            canvas.label(p, label, th.marker);
        }
    }

    static void draw_hull(Canvas& canvas, const std::vector<glm::dvec2>& points) {
        const auto h = convex_hull(points);
        canvas.filled_convex(h, canvas.theme().hull_fill);
        canvas.polyline(h, canvas.theme().hull_edge, 1.0f * canvas.ui_scale(), true);
    }

    // [SECTION] state

    Result<Doc> read(const state::Json& fields) const override {
        auto parsed = read_curve_fields<Scene>("bezier", fields);
        if (!parsed) return parsed.failure();
        Scene bez = std::move(parsed).value();
        double t_end = 1.0;
        if (bez.spline) {
            auto spline = state::make_bezier_spline(bez);
            if (!spline) return spline.failure();
            bez.joints.resize(spline->anchors().size(), JointType::Corner);
            bez = state::bezier_scene_from_spline(spline.value(), bez.joints);  // joints enforced
            t_end = double(spline->segment_count());
        } else {
            if (auto c = Curve::from_points(bez.points); !c) return c.failure();
            if (bez.closed || !bez.joints.empty())
                return make_error(ErrorCode::invalid, "\"joints\" and \"closed\" belong to spline mode (\"spline\": true)",
                                  "joints");
        }
        auto t = state::read_number(fields, "t", bez.spline ? 0.5 : 0.4, 0.0, t_end);
        if (!t) return t.failure();
        Doc d = doc_;  // the other mode's scene stays
        d.spline_mode = bez.spline;
        (d.spline_mode ? d.spline : d.curve) = std::move(bez);
        d.t = t.value();
        return d;
    }

    state::Json write(const Doc& d) const override {
        state::Json j = write_curve_fields(d.spline_mode ? d.spline : d.curve);
        j["t"] = d.t;
        return j;
    }

    void loaded() override {
        if (doc_.spline_mode != shown_mode_) editor_.select(-1);
    }

    // [SECTION] edits

    const Scene& scene() const { return doc_.spline_mode ? doc_.spline : doc_.curve; }
    int degree() const { return static_cast<int>(doc_.curve.points.size()) - 1; }
    std::size_t segment_count() const {
        const std::size_t a = edit::anchor_count(doc_.spline);
        return doc_.spline.closed ? a : a - 1;
    }
    double end() const { return doc_.spline_mode ? double(segment_count()) : 1.0; }
    void clamp_t() { doc_.t = std::clamp(doc_.t, 0.0, end()); }
    // The segment holding u and the local parameter in it.
    std::pair<std::size_t, double> locate(double u) const {
        const auto i = std::min(static_cast<std::size_t>(std::max(0.0, std::floor(u))), segment_count() - 1);
        return {i, std::clamp(u - double(i), 0.0, 1.0)};
    }
    int selected_anchor() const {
        const int sel = editor_.selected();
        if (!doc_.spline_mode || sel < 0 || std::size_t(sel) >= doc_.spline.points.size()) return -1;
        return int(edit::role_of(doc_.spline, std::size_t(sel)).anchor);
    }
    std::size_t selected_joint() const { return std::size_t(std::max(0, selected_anchor())); }

    void set_mode(bool spline) {
        if (spline == doc_.spline_mode) return;
        doc_.spline_mode = spline;
        editor_.select(-1);
        doc_.t = spline ? std::min(0.5, double(segment_count())) : 0.4;
    }

    void add_point() {
        auto& points = doc_.curve.points;
        const glm::dvec2 last = points.back();
        const glm::dvec2 prev = points.size() > 1 ? points[points.size() - 2] : last - glm::dvec2(1, 0);
        points.push_back(last + (last - prev) * 0.5 + glm::dvec2(0.0, 0.5));
        editor_.select(static_cast<int>(points.size()) - 1);
    }

    void delete_point() {
        auto& points = doc_.curve.points;
        const int sel = editor_.selected();
        points.erase(points.begin() + (sel >= 0 && sel < int(points.size()) ? sel : int(points.size()) - 1));
        editor_.select(-1);
    }

    void elevate() {
        if (auto c = Curve::from_points(doc_.curve.points)) doc_.curve.points = c->elevated().control();
        editor_.select(-1);
    }

    void keep_half(bool left) {
        const auto halves = Curve::from_points(doc_.curve.points)->split(doc_.t);
        doc_.curve.points = left ? halves.first.control() : halves.second.control();
        doc_.t = 0.5;
        editor_.select(-1);
    }

    void split_to_spline() {
        if (auto s = edit::spline_from_split(Curve::from_points(doc_.curve.points).value(), doc_.t)) {
            doc_.spline = *s;
            doc_.spline_mode = true;
            doc_.t = 1.0;
            editor_.select(int(edit::anchor_point(1)));
        }
    }

    void insert_at(double u) {
        const auto [segment, local] = locate(u);
        editor_.select(edit::split_segment(doc_.spline, segment, local) ? int(edit::anchor_point(segment + 1)) : -1);
    }

    void delete_anchor(std::size_t anchor) {
        if (edit::delete_anchor(doc_.spline, anchor)) editor_.select(-1);
        clamp_t();
    }

    // Double-click: on the path, split the segment there; elsewhere, append.
    void add_at(const Canvas& canvas, glm::dvec2 world) {
        const auto spline = state::make_bezier_spline(doc_.spline);
        if (!spline) return;
        const auto& sp = spline.value();
        const auto path = function_curve([&](double u) { return sp.evaluate(u); },
                                         [&](double u) { return sp.derivative(u); },
                                         [&](double u) { return sp.second_derivative(u); }, 0.0,
                                         double(sp.segment_count()));
        const auto nearest = closest_point(path, world, 32 * sp.segment_count());
        if (nearest.distance * canvas.view().pixels_per_unit() <= 1.5 * double(canvas.pick_radius()))
            insert_at(nearest.parameter);
        else if (edit::append_anchor(doc_.spline, world))
            editor_.select(int(edit::anchor_point(edit::anchor_count(doc_.spline) - 1)));
    }

    // Right-click deletes an anchor (with its handles); handles stay.
    void right_click(std::size_t point) {
        const auto role = edit::role_of(doc_.spline, point);
        if (role.role == edit::Role::Anchor) delete_anchor(role.anchor);
        editor_.select(-1);
    }

    PointEditor editor_;
    bool shown_mode_ = false;  // the mode of the last frame: a load into the other one drops the selection
};

state::Json spline_preset(const Scene& s, double u) {
    state::Json j = write_curve_fields(s);
    j["t"] = u;
    return j;
}

DemoDescriptor describe() {
    DemoDescriptor d;
    d.id = "bezier";
    d.title = "Bezier curves";
    d.summary = "de Casteljau's construction, the Bernstein basis, splitting, degree elevation and "
                "spline paths with corner, aligned and smooth joints";
    d.order = 30;
    d.overlays = {{"polygon", "Control polygon / handles", 'p', true},
                  {"hull", "Convex hull", 'h', true},
                  {"construction", "de Casteljau construction", 'c', true},
                  {"tangent", "Point and tangent at t", 't', true},
                  {"split", "Split at t: both halves", 's', false}};
    d.explanation =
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
        "Qᵢ = i/(n+1) Pᵢ₋₁ + (1 − i/(n+1)) Pᵢ.\n\n"
        "A spline path joins cubic segments (Aᵢ, outᵢ, inᵢ₊₁, Aᵢ₊₁), each on a unit "
        "interval of u. At an anchor the derivatives from the two sides are 3(outᵢ − Aᵢ) and "
        "3(Aᵢ − inᵢ). A corner leaves both handles free (C⁰ only). An aligned joint keeps "
        "them on one line through the anchor, so the tangent direction is shared (G¹) while "
        "the lengths may differ. A smooth joint mirrors them, inᵢ = 2Aᵢ − outᵢ, so the "
        "derivative itself is continuous (C¹). Dragging a handle moves its partner to keep "
        "the joint's rule.";
    d.formulas = {R"(p(t) = \sum_{i=0}^{n} B_i^n(t)\,P_i,\qquad B_i^n(t) = \binom{n}{i} t^i (1-t)^{n-i})",
                  R"(P_i^{(k)} = (1-t)\,P_i^{(k-1)} + t\,P_{i+1}^{(k-1)},\qquad p(t) = P_0^{(n)})",
                  R"(p'(t) = n \sum_{i=0}^{n-1} B_i^{n-1}(t)\,(P_{i+1} - P_i))",
                  R"(Q_i = \tfrac{i}{n+1}\,P_{i-1} + \left(1 - \tfrac{i}{n+1}\right) P_i,\qquad i = 0, \dots, n+1)",
                  R"(p'(A_i^-) = 3\,(A_i - \mathrm{in}_i),\quad p'(A_i^+) = 3\,(\mathrm{out}_i - A_i),\qquad )"
                  R"(\text{smooth: } \mathrm{in}_i = 2A_i - \mathrm{out}_i)"};
    Scene closed;
    closed.spline = true;
    closed.closed = true;
    // A circle of four smooth anchors: handles 0.5523 r long (the usual cubic circle constant).
    const double k = 0.5523 * 2.5;
    closed.points = {{2.5, 0}, {2.5, k},   {k, 2.5},   {0, 2.5},   {-k, 2.5}, {-2.5, k},
                     {-2.5, 0}, {-2.5, -k}, {-k, -2.5}, {0, -2.5}, {k, -2.5}, {2.5, -k}};
    closed.joints = std::vector<JointType>(4, JointType::Smooth);
    d.presets = {{"Cubic arch", {{"points", {{-3, -1.5}, {-2, 1.5}, {1, 2}, {3, -1}}}, {"t", 0.4}}},
                 {"S-curve", {{"points", {{-3, -1}, {-1, 3}, {1, -3}, {3, 1}}}, {"t", 0.5}}},
                 {"Quadratic", {{"points", {{-2, -1}, {0, 2}, {2, -1}}}, {"t", 0.5}}},
                 {"Loop", {{"points", {{-2, 0}, {3, 2.5}, {-3, 2.5}, {2, 0}}}, {"t", 0.5}}},
                 {"Degree 6",
                  {{"points", {{-3, 0}, {-2.5, 2}, {-1, -1}, {0, 2.5}, {1, -1}, {2.5, 2}, {3, 0}}}, {"t", 0.5}}},
                 {"Split a cubic at t",
                  {{"points", {{-3, -1.5}, {-2, 1.5}, {1, 2}, {3, -1}}},
                   {"t", 0.4},
                   {"overlays", {{"split", true}, {"construction", true}, {"hull", false}}}}},
                 {"Spline: corner, aligned, smooth", spline_preset(default_spline(), 0.5)},
                 {"Spline: closed circle", spline_preset(closed, 0.5)}};
    return d;
}

}  // namespace

SPLINELAB_REGISTER_DEMO(BezierDemo, describe);

}  // namespace splinelab::ui
