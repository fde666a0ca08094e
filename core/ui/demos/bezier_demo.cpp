// Bezier curves: de Casteljau's construction, the Bernstein basis, the convex
// hull property and the tangent p'(t) = n * sum B_i^(n-1)(t) (P_(i+1) - P_i);
// splitting at t and degree elevation; and Bezier splines as in a vector
// drawing tool, with corner / aligned (G1) / smooth (C1) joints.
#include <algorithm>

#include <imgui.h>

#include "bezier_drawing.hpp"
#include "bezier_spline_edit.hpp"
#include "exercise/scene_support.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "math/bezier.hpp"
#include "ui/curve_demo.hpp"
#include "ui/description.hpp"
#include "ui/handles.hpp"
#include "ui/scene_demo.hpp"
#include "ui/tessellate.hpp"
#include "ui/widgets.hpp"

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

class BezierDemo final : public SceneDemo<Doc> {
public:
    BezierDemo() {
        doc_.curve.points = {{-3.0, -1.5}, {-2.0, 1.5}, {1.0, 2.0}, {3.0, -1.0}};
        doc_.spline = edit::sample_path();
        add_control({"mode", N_("Shape"), ControlKind::choice, 0, 1, 0, {N_("One curve"), N_("Spline path")},
                     N_("One Bezier curve of any degree, or a path of cubic segments.")},
                    [this] { return doc_.spline_mode ? 1.0 : 0.0; }, [this](double v) { set_mode(v != 0.0); });
        declare_curve_controls();
        declare_spline_controls();
        // Play has no key: p is the polygon overlay's here.
        declare_parameter({"t", "t", ControlKind::slider, 0, 1, 0.01, {},
                           N_("The parameter (u on a path) of the marked point.")},
                          &Doc::t, [this] { return ControlRange{0.0, end()}; },
                          [this] { return doc_.spline_mode ? 0.5 : 0.25; }, 0);
    }

    void declare_curve_controls() {
        const auto curve_mode = [this] { return !doc_.spline_mode; };
        add_button("add_point", N_("Add point"), N_("A control point after the last one."), 0, curve_mode,
                   [this] { editor_.select(edit::append_control_point(doc_.curve)); });
        add_button("delete_point", N_("Delete point"), N_("Deletes the selected (else the last) control point."), 0,
                   [this] { return !doc_.spline_mode && doc_.curve.points.size() > 1; },
                   [this] { edit_curve([this](Scene& c) { edit::delete_control_point(c, editor_.selected()); }); });
        add_button("elevate", N_("Elevate degree"), N_("The same curve with one more control point."), 'e', curve_mode,
                   [this] { edit_curve(edit::elevate_degree); });
        const auto splittable = [this] {
            return !doc_.spline_mode && doc_.t > 0.01 && doc_.t < 0.99 && Curve::from_points(doc_.curve.points);
        };
        add_button("keep_left", N_("Keep [0, t]"), N_("Replaces the curve by its part on [0, t]."), 'l', splittable,
                   [this] { keep_part(true); });
        add_button("keep_right", N_("Keep [t, 1]"), N_("Replaces the curve by its part on [t, 1]."), 'r', splittable,
                   [this] { keep_part(false); });
        add_button("split_to_spline", N_("As 2-segment spline"),
                   N_("Both halves as the segments of a spline joined at p(t) (needs degree 3 or less)."), '2',
                   [this, splittable] { return splittable() && doc_.curve.points.size() <= 4; },
                   [this] { split_to_spline(); });
    }

    void declare_spline_controls() {
        add_control({"closed", N_("Closed path"), ControlKind::checkbox, 0, 1, 0, {},
                     N_("Joins the last anchor to the first.")},
                    [this] { return doc_.spline.closed ? 1.0 : 0.0; },
                    [this](double v) {
                        edit::set_closed(doc_.spline, v != 0.0);
                        clamp_parameter();
                    })
            .enabled = [this] { return doc_.spline_mode; };
        add_control({"joint", N_("Joint"), ControlKind::choice, 0, 2, 0,
                     {N_("Corner (C⁰)"), N_("Aligned (G¹)"), N_("Smooth (C¹)")},
                     N_("How the selected anchor ties its handles: free, on one line, or mirrored."), 'j'},
                    [this] { return double(doc_.spline.joints[selected_joint()]); },
                    [this](double v) { edit::set_joint(doc_.spline, selected_joint(), JointType(int(v))); })
            .enabled = [this] {
                return selected_anchor() >= 0 && !edit::is_open_end(doc_.spline, std::size_t(selected_anchor()));
            };
        add_button("delete_anchor", N_("Delete anchor"), N_("Deletes the selected anchor with its handles."), 0,
                   [this] { return selected_anchor() >= 0 && edit::anchor_count(doc_.spline) > 2; },
                   [this] {
                       if (edit::delete_anchor(doc_.spline, std::size_t(selected_anchor()))) editor_.select(-1);
                       clamp_parameter();
                   });
        add_button("insert_anchor", N_("Insert anchor at u"), N_("Splits the segment at u; the shape stays."), 'i',
                   [this] { return doc_.spline_mode; },
                   [this] { editor_.select(edit::insert_at(doc_.spline, doc_.t)); });
    }

    void panel(Canvas& canvas, const Overlays&) override {
        if (!doc_.spline_mode) {
            const std::size_t count = doc_.curve.points.size();
            // TRANSLATORS: a Bezier curve of degree {degree} has {count} (= degree + 1) control points.
            const std::string summary = i18n::format(i18n::trn("Degree n = {degree}  ({count} control point)",
                                                               "Degree n = {degree}  ({count} control points)", count),
                                                     {{"degree", degree()}, {"count", count}});
            fitting_text(summary);
            hint_text(i18n::tr("Double-click: add, right-click: delete. Overlay [s] shows both halves of a split."));
            if (Curve::from_points(doc_.curve.points))
                bernstein_plot(canvas,
                               i18n::format(i18n::tr("Bernstein basis Bᵢⁿ(t), n = {degree}"), {{"degree", degree()}}),
                               degree(), doc_.t, editor_.hovered());
            return;
        }
        edit::path_panel(canvas, doc_.spline, selected_anchor(), doc_.t);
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

    std::string describe_scene(const Overlays&) const override { return bezier_sentence(scene(), doc_.spline_mode); }

private:
    // [SECTION] canvas

    void draw_curve(Canvas& canvas, const Overlays& ov) {
        auto& points = doc_.curve.points;
        editor_.update(canvas, points);
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        const auto curve = Curve::from_points(points);
        if (!curve) return canvas.notice(i18n::error_text(curve.failure()));
        if (ov[hull]) canvas.convex_hull(points);
        if (ov[polygon]) canvas.control_polygon(points, false, 1.5f);
        canvas.polyline(sample_curve([&](double u) { return curve->evaluate(u); }, 0.0, 1.0,
                                     samples_for_polygon(canvas.view(), points)),
                        th.curve, 2.5f * s);
        draw_bezier_figure(canvas, curve.value(), doc_.t, format_cell(doc_.t, "p(%.2f)"), figure(ov));
        draw_handles(canvas, points, editor_);
        degenerate_curve_notice(canvas, points);
    }

    void draw_spline(Canvas& canvas, const Overlays& ov) {
        Scene& sc = doc_.spline;
        std::vector<glm::dvec2> points = sc.points;
        edit::apply_events(sc, canvas, editor_, editor_.update(canvas, points, {true, true, 0, sc.closed, 0.0}), points);
        const auto spline = state::make_bezier_spline(sc);
        if (!spline) return canvas.notice(i18n::error_text(spline.failure()));
        clamp_parameter();
        edit::draw_path(canvas, spline.value(), ov[hull], ov[polygon]);
        const auto [segment, local] = edit::locate(sc, doc_.t);
        const auto control = spline->segments()[segment];
        if (auto c = Curve::from_points({control.begin(), control.end()}))
            draw_bezier_figure(canvas, c.value(), local, format_cell(doc_.t, "p(u=%.2f)"), figure(ov));
        edit::draw_path_points(canvas, sc, editor_, selected_anchor());
    }

    // [SECTION] state

    Result<Doc> read(const state::Json& fields) const override {
        SPLINELAB_TRY(bez, read_curve_fields<Scene>("bezier", fields));
        double t_end = 1.0;
        if (bez.spline) {
            // The reader has checked the layout (3k+1 points, closed 3k).
            t_end = double(edit::segment_count(bez));
            if (auto spline = state::make_bezier_spline(bez)) {
                bez.joints.resize(spline->anchors().size(), JointType::Corner);
                bez = state::bezier_scene_from_spline(spline.value(), bez.joints);  // joints enforced
            }
        } else {
            bez.closed = false;  // one curve: joints and closing are the path's (shown_otherwise)
            bez.joints.clear();
        }
        const double t = parameter_within(fields, "t", bez.spline ? 0.5 : 0.4, {0.0, t_end});
        Doc d = doc_;  // the other mode's scene stays
        d.spline_mode = bez.spline;
        (d.spline_mode ? d.spline : d.curve) = std::move(bez);
        d.t = t;
        return d;
    }

    state::Json write(const Doc& d) const override {
        return write_curve_fields(d.spline_mode ? d.spline : d.curve, {{"t", d.t}});
    }

    void loaded() override { if (doc_.spline_mode != shown_mode_) editor_.select(-1); }

    std::string shown_otherwise(const state::Json& fields) const override {
        const bool path_fields = !doc_.spline_mode && (fields.contains("joints") || fields.value("closed", false));
        return joined_notices(
            {plane_notice(fields), parameter_notice(fields, "t", doc_.t),
             path_fields ? i18n::tr("This scene is one Bezier curve, so its \"joints\" and \"closed\" are not used: they "
                                    "belong to a spline path (\"spline\": true).")
                         : std::string()});
    }

    // [SECTION] edits

    const Scene& scene() const { return doc_.spline_mode ? doc_.spline : doc_.curve; }
    static BezierFigure figure(const Overlays& ov) { return {ov[construction], ov[split], ov[tangent]}; }
    int degree() const { return static_cast<int>(doc_.curve.points.size()) - 1; }
    double end() const { return doc_.spline_mode ? double(edit::segment_count(doc_.spline)) : 1.0; }
    int selected_anchor() const {
        return doc_.spline_mode ? edit::selected_anchor(doc_.spline, editor_.selected()) : -1;
    }
    std::size_t selected_joint() const { return std::size_t(std::max(0, selected_anchor())); }

    void set_mode(bool spline) {
        if (spline == doc_.spline_mode) return;
        doc_.spline_mode = spline;
        editor_.select(-1);
        doc_.t = spline ? std::min(0.5, end()) : 0.4;
    }

    // An edit of the one curve: its points renumber, so the selection drops.
    template <class Edit>
    void edit_curve(Edit&& change) {
        change(doc_.curve);
        editor_.select(-1);
    }

    void keep_part(bool left) {
        edit::keep_part(doc_.curve, doc_.t, left);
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

    bool shown_mode_ = false;  // the mode of the last frame: a load into the other one drops the selection
};

state::Json spline_preset(const Scene& s, double u) { return write_curve_fields(s, {{"t", u}}); }

DemoDescriptor describe() {
    return {
        "bezier", N_("Bezier curves"),
        N_("de Casteljau's construction, the Bernstein basis, splitting, degree elevation and spline paths with "
           "corner, aligned and smooth joints"),
        30,
        N_("A Bezier curve of degree n blends its n+1 control points with the Bernstein polynomials: p(t) = Σ Bᵢⁿ(t) "
        "Pᵢ, with Bᵢⁿ(t) = C(n,i) tⁱ (1−t)ⁿ⁻ⁱ. The weights are never negative and always sum to 1, so the curve "
        "stays inside the convex hull of its points. It starts at P₀ and ends at Pₙ, leaving along P₀P₁ and "
        "arriving along Pₙ₋₁Pₙ.\n\n"
        "de Casteljau's construction finds p(t) by repeated linear interpolation: split every edge of the polygon "
        "at ratio t, join the new points, and repeat until one point is left. The last segment it draws is tangent "
        "to the curve, and the derivative is itself a Bezier curve of degree n−1: p'(t) = n Σ Bᵢⁿ⁻¹(t) (Pᵢ₊₁ − Pᵢ).\n\n"
        "The same triangle splits the curve: the first point of every level gives the control polygon of the part "
        "on [0, t], the last point of every level the part on [t, 1]. Degree elevation adds a control point without "
        "changing the curve: Qᵢ = i/(n+1) Pᵢ₋₁ + (1 − i/(n+1)) Pᵢ.\n\n"
        "A spline path joins cubic segments (Aᵢ, outᵢ, inᵢ₊₁, Aᵢ₊₁), each on a unit interval of u. At an anchor the "
        "derivatives from the two sides are 3(outᵢ − Aᵢ) and 3(Aᵢ − inᵢ). A corner leaves both handles free (C⁰ "
        "only). An aligned joint keeps them on one line through the anchor, so the tangent direction is shared (G¹) "
        "while the lengths may differ. A smooth joint mirrors them, inᵢ = 2Aᵢ − outᵢ, so the derivative itself is "
        "continuous (C¹). Dragging a handle moves its partner to keep the joint's rule."),
        {R"(p(t) = \sum_{i=0}^{n} B_i^n(t)\,P_i,\qquad B_i^n(t) = \binom{n}{i} t^i (1-t)^{n-i})",
         R"(P_i^{(k)} = (1-t)\,P_i^{(k-1)} + t\,P_{i+1}^{(k-1)},\qquad p(t) = P_0^{(n)})",
         R"(p'(t) = n \sum_{i=0}^{n-1} B_i^{n-1}(t)\,(P_{i+1} - P_i))",
         R"(Q_i = \tfrac{i}{n+1}\,P_{i-1} + \left(1 - \tfrac{i}{n+1}\right) P_i,\qquad i = 0, \dots, n+1)",
         N_(R"(p'(A_i^-) = 3\,(A_i - \mathrm{in}_i),\quad p'(A_i^+) = 3\,(\mathrm{out}_i - A_i),\qquad )"
            R"(\text{smooth: } \mathrm{in}_i = 2A_i - \mathrm{out}_i)")},
        {{N_("Cubic arch"), {{"points", {{-3, -1.5}, {-2, 1.5}, {1, 2}, {3, -1}}}, {"t", 0.4}}},
         {N_("S-curve"), {{"points", {{-3, -1}, {-1, 3}, {1, -3}, {3, 1}}}, {"t", 0.5}}},
         {N_("Quadratic"), {{"points", {{-2, -1}, {0, 2}, {2, -1}}}, {"t", 0.5}}},
         {N_("Loop"), {{"points", {{-2, 0}, {3, 2.5}, {-3, 2.5}, {2, 0}}}, {"t", 0.5}}},
         {N_("Degree 6"), {{"points", {{-3, 0}, {-2.5, 2}, {-1, -1}, {0, 2.5}, {1, -1}, {2.5, 2}, {3, 0}}}, {"t", 0.5}}},
         {N_("Split a cubic at t"),
          {{"points", {{-3, -1.5}, {-2, 1.5}, {1, 2}, {3, -1}}},
           {"t", 0.4},
           {"overlays", {{"split", true}, {"construction", true}, {"hull", false}}}}},
         {N_("Spline: corner, aligned, smooth"), spline_preset(edit::sample_path(), 0.5)},
         {N_("Spline: closed circle"), spline_preset(edit::circle_path(2.5), 0.5)}},
        {{"polygon", N_("Control polygon / handles"), 'p', true},
         {"hull", N_("Convex hull"), 'h', true},
         {"construction", N_("de Casteljau construction"), 'c', true},
         {"tangent", N_("Point and tangent at t"), 't', true},
         {"split", N_("Split at t: both halves"), 's', false}}};
}

}  // namespace

SPLINELAB_REGISTER_DEMO(BezierDemo, describe);
SPLINELAB_USE_EXERCISE_SUPPORT(curve_scene_support);

}  // namespace splinelab::ui
