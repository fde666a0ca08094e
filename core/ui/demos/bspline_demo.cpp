// B-splines: the Cox-de Boor basis on a knot vector, de Boor's construction,
// local control, knot multiplicity and continuity, Boehm knot insertion and
// the conversion into Bezier segments, open and closed (periodic) curves.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <imgui.h>

#include "bspline_common.hpp"
#include "bspline_drawing.hpp"
#include "exercise/scene_support.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "math/bspline.hpp"
#include "math/bspline_refine.hpp"
#include "math/bspline_sampling.hpp"
#include "ui/curve_marks.hpp"

namespace splinelab::ui {
namespace {

using Curve = BSpline<glm::dvec2>;
using Poly = PiecewisePolynomial<glm::dvec2>;

constexpr std::size_t kMaxBezierSteps = 300;  // control points for the step-by-step conversion

struct Doc {
    KnotScene scene;
    double t = 0.3;  // position along the domain, 0..1
    int bezier_step = 0;
};

enum Overlay : std::size_t { polygon, knot_points, segments, hull, construction, locality, bezier };

Result<Curve> build(const KnotScene& s) {
    if (s.closed) return Curve::closed(s.points, s.degree);
    auto kv = scene_knots(s);
    if (!kv) return kv.failure();
    return Curve::create(s.points, std::move(kv).value());
}

class BSplineDemo final : public KnotSceneDemo<Doc> {
public:
    BSplineDemo() {
        doc_.scene.points = {{-3.5, -1.0}, {-2.5, 1.5}, {-0.8, 2.0}, {0.2, -0.5}, {1.5, -1.8}, {2.8, 0.2}, {3.5, 2.0}};
        declare_knot_controls();
        add_control({"closed", N_("closed (periodic)"), ControlKind::checkbox, 0, 1, 1, {},
                     N_("Wraps the first p points around: a closed curve on uniform knots.")},
                    [this] { return doc_.scene.closed ? 1.0 : 0.0; },
                    [this](double v) {
                        doc_.scene.closed = v != 0.0;
                        insert_preview_ = false;
                        knot_editor_.select(-1);
                    });
        const auto has_curve = [this] { return curve().ok(); };
        button("preview", N_("Preview insertion"), N_("Shows the polygon Insert knot at u [i] would make, dashed."),
               [this] { insert_preview_ = true; }, has_curve);
        button("cancel", N_("Cancel preview"), N_("Drops the previewed insertion."), [this] { insert_preview_ = false; },
               [this] { return insert_preview_; });
        const auto steps_shown = [this] { return curve() && doc_.scene.points.size() <= kMaxBezierSteps; };
        Control& steps = bind({"bezier_step", N_("insertions"), ControlKind::integer, 0, 1, 1, {},
                               N_("Knot insertions of the conversion into Bezier segments shown (overlay [e]).")},
                              &Doc::bezier_step);
        steps.range = [this] { return ControlRange{0.0, double(total_steps())}; };
        steps.enabled = steps_shown;
        button("back", N_("Back"), N_("One insertion less."), [this] { step_to(doc_.bezier_step - 1); }, steps_shown);
        button("next", N_("Next"), N_("One insertion more."), [this] { step_to(doc_.bezier_step + 1); }, steps_shown);
        button("all", N_("All"), N_("Every insertion: the Bezier segments."), [this] { step_to(total_steps()); }, steps_shown);
        button("restart", N_("Restart"), N_("No insertion."), [this] { step_to(0); }, steps_shown);
    }

    void panel(Canvas& canvas, const Overlays&) override {
        const std::size_t n = doc_.scene.points.size();
        // TRANSLATORS: the order of a B-spline is its degree + 1.
        text(i18n::format(i18n::trn("{count} control point, degree p = {degree} (order {order})",
                                    "{count} control points, degree p = {degree} (order {order})", n),
                          {{"count", n}, {"degree", doc_.scene.degree}, {"order", doc_.scene.degree + 1}}));
        if (!curve()) return;
        knot_panel(canvas, i18n::tr("Basis Nᵢ,ₚ(u), bold: the p+1 non-zero at u"), nullptr, hovered_point());
        // Taken after the knot editor, which may have changed the scene (and so the cache).
        const Result<Curve>& c = curve();
        if (!c) return;
        if (insert_preview_) {
            const auto refined = insert_knot(*c, current_u());
            if (!refined) {
                text(i18n::format(i18n::tr("Cannot insert here: {reason}."),
                                  {{"reason", i18n::error_text(refined.failure())}}));
            } else if (doc_.scene.closed) {
                text(i18n::tr("Preview only: open the curve to apply the insertion."));
            } else {
                const std::size_t count = refined->control().size();
                text(i18n::format(i18n::trn("Dashed: the new polygon, {count} point. Same curve.",
                                            "Dashed: the new polygon, {count} points. Same curve.", count),
                                  {{"count", count}}));
            }
        }
        const int total = total_steps();
        if (doc_.scene.points.size() > kMaxBezierSteps) {
            text(i18n::format(i18n::trn("Bezier steps are shown for up to {count} control point.",
                                        "Bezier steps are shown for up to {count} control points.", kMaxBezierSteps),
                              {{"count", kMaxBezierSteps}}));
        } else if (doc_.bezier_step == total) {
            const std::size_t pieces = Poly::from_bspline(*c).piece_count();
            text(i18n::format(i18n::trn("Every knot has multiplicity {multiplicity}: {count} Bezier segment.",
                                        "Every knot has multiplicity {multiplicity}: {count} Bezier segments.", pieces),
                              {{"multiplicity", doc_.scene.degree}, {"count", pieces}}));
        } else if (doc_.bezier_step > 0 && doc_.bezier_step < total) {  // a step past a changed plan shows nothing
            text(i18n::format(i18n::tr("Step {step} of {total}: inserted u = {u}."),
                              {{"step", doc_.bezier_step},
                               {"total", total},
                               {"u", format_cell(bezier_plan(*c)[std::size_t(doc_.bezier_step - 1)], "%.3f")}}));
        }
        if (locality_.total > 0)
            text(i18n::format(i18n::trn("Last drag changed {changed} of {count} segment (at most p+1 = {limit}).",
                                        "Last drag changed {changed} of {count} segments (at most p+1 = {limit}).",
                                        static_cast<unsigned long long>(locality_.total)),
                              {{"changed", locality_.changed}, {"count", locality_.total}, {"limit", doc_.scene.degree + 1}}));
    }

    // Wrapped panel text, never a printf format (a translation may hold a '%').
    static void text(const std::string& s) { ImGui::TextWrapped("%s", s.c_str()); }

    std::vector<ResultTable> tables() const override {
        return knot_tables(nullptr);
    }

    void draw(Canvas& canvas, const Overlays& ov) override {
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        const int was_active = editor_.active();
        const EditEvents ev = editor_.update(canvas, doc_.scene.points, {true, true, 2, doc_.scene.closed, 0.0});
        if (ev.added >= 0 || ev.deleted >= 0) {
            insert_preview_ = false;
            point_count_changed();
        }
        const Result<Curve>& c = curve();
        if (editor_.active() >= 0 && was_active < 0 && c) drag_base_ = Poly::from_bspline(*c);
        if (editor_.active() < 0) drag_base_.reset();

        if (!c) {
            canvas.control_polygon(doc_.scene.points, doc_.scene.closed, 1.5f);
            draw_bspline_points(canvas, doc_.scene.points, editor_);
            canvas.notice(degenerate_message(c.failure()));
            return;
        }
        if (doc_.scene.points.size() <= kMaxBezierSteps) doc_.bezier_step = std::clamp(doc_.bezier_step, 0, total_steps());
        const Poly poly = Poly::from_bspline(*c);
        const double u = current_u();
        const std::size_t span = c->knots().find_span(u);
        const auto pu = static_cast<std::size_t>(doc_.scene.degree);

        if (ov[hull]) {
            // On span i the curve stays in the hull of P_(i-p)..P_i.
            const std::vector<glm::dvec2> active(c->control().begin() + static_cast<std::ptrdiff_t>(span - pu),
                                                 c->control().begin() + static_cast<std::ptrdiff_t>(span + 1));
            const auto h = convex_hull(active);
            canvas.filled_convex(h, th.hull_fill);
            canvas.polyline(h, th.hull_edge, 1.0f * s, true);
        }
        if (ov[bezier] && doc_.scene.points.size() <= kMaxBezierSteps) draw_bezier_conversion(canvas, *c, doc_.bezier_step);
        if (ov[polygon]) canvas.control_polygon(doc_.scene.points, doc_.scene.closed, 1.5f);

        const auto spans = sample_spans(canvas.view(), c->knots(), c->control(),
                                        [&poly](double x) { return poly.evaluate(x); });
        if (ov[locality] && drag_base_) {
            const glm::dvec2* dragged =
                editor_.active() >= 0 ? &doc_.scene.points[std::size_t(editor_.active())] : nullptr;
            locality_ = draw_locality(canvas, *c, poly, *drag_base_, spans, dragged);
        }
        if (ov[segments]) {
            for (const auto& sp : spans) canvas.polyline(sp.points, th.series_color(static_cast<int>(sp.piece)), 3.0f * s);
        } else {
            draw_span_samples(canvas, spans, th.curve, 2.5f * s);
        }
        if (ov[knot_points] && crowded_point_radius(canvas, doc_.scene.points) > 3.0f * s) {  // not where they would pave the curve
            const auto& t = c->knots().values();
            for (std::size_t i = pu; i + pu < t.size(); ++i)
                if (i == pu || t[i] != t[i - 1]) canvas.point(poly.evaluate(t[i]), 3.0f * s, th.curve, th.background);
        }
        if (insert_preview_) {
            if (const auto refined = insert_knot(*c, u)) {
                canvas.dashed_polyline(refined->control(), th.tangent, 2.0f * s, 4.0f * s);
                for (const auto& q : refined->control()) canvas.point(q, 3.5f * s, th.tangent, th.point_outline);
            }
        }
        if (ov[construction]) {
            draw_construction_levels(canvas, c->de_boor_triangle(u).levels);
            draw_point_at_u(canvas, poly.evaluate(u), u);
        }
        draw_bspline_points(canvas, doc_.scene.points, editor_);
        notice_.draw(canvas);
    }

    std::optional<PiecewiseCurve<glm::dvec2>> inspected_curve() const override {
        const auto c = build(doc_.scene);
        if (!c) return std::nullopt;
        return piecewise_from(c.value(), doc_.scene.closed);
    }

    std::vector<glm::dvec2> handles(const Overlays&) const override { return doc_.scene.points; }

private:
    Result<Doc> read(const state::Json& fields) const override {
        SPLINELAB_TRY(scene, read_knot_scene("bspline", fields, {"bezier_step"}));
        SPLINELAB_TRY(step, state::read_int(fields, "bezier_step", 0, 0, state::limits::kMaxBezierStep));
        return Doc{scene, parameter_within(fields, "t", 0.3, {0.0, 1.0}), step};
    }

    std::string shown_otherwise(const state::Json& fields) const override {
        return joined_notices({plane_notice(fields), parameter_notice(fields, "t", doc_.t)});
    }
    state::Json write(const Doc& d) const override {
        state::Json j = write_curve_fields(d.scene, {{"t", d.t}});
        if (d.bezier_step > 0) j["bezier_step"] = d.bezier_step;
        return j;
    }

    void loaded() override {
        insert_preview_ = false;
        clear_selection();
    }

    const Result<Curve>& curve() { return curve_.get(doc_.scene, build); }
    int total_steps() { return curve() ? static_cast<int>(bezier_plan(*curve()).size()) : 0; }
    void step_to(int step) { doc_.bezier_step = std::clamp(step, 0, total_steps()); }

    void knot_inserted() override { insert_preview_ = false; }

    bool insert_preview_ = false;
    std::optional<Poly> drag_base_;
    LocalityCount locality_;
    Cached<KnotScene, Result<Curve>> curve_;
};

DemoDescriptor describe() {
    const auto points_json = [](const std::vector<glm::dvec2>& pts) { return state::write_points(pts); };
    const state::Json seven =
        points_json({{-3.5, -1.0}, {-2.5, 1.5}, {-0.8, 2.0}, {0.2, -0.5}, {1.5, -1.8}, {2.8, 0.2}, {3.5, 2.0}});
    const state::Json eight = points_json(
        {{-3.5, -1.0}, {-2.6, 1.6}, {-1.2, 2.0}, {-0.2, 0.2}, {0.4, -1.2}, {1.6, -1.8}, {2.8, 0.2}, {3.5, 2.0}});
    const state::Json hexagon = points_json({{2, 0}, {1, 1.8}, {-1, 1.8}, {-2, 0}, {-1, -1.8}, {1, -1.8}});
    return {
        "bspline",
        N_("B-splines"),
        N_("Knots, the Cox-de Boor basis, de Boor's construction, local control and knot insertion"),
        60,
        N_("A B-spline of degree p mixes its control points with basis functions that live on a knot "
        "vector t₀ ≤ t₁ ≤ …: "
        "C(u) = Σ Nᵢ,ₚ(u) Pᵢ. They are built by the Cox-de Boor recursion\n"
        "Nᵢ,ₚ(u) = (u−tᵢ)/(tᵢ₊ₚ−tᵢ) Nᵢ,ₚ₋₁(u)"
        " + (tᵢ₊ₚ₊₁−u)/(tᵢ₊ₚ₊₁−tᵢ₊₁) Nᵢ₊₁,ₚ₋₁(u).\n\n"
        "Each Nᵢ,ₚ is non-zero only on [tᵢ, tᵢ₊ₚ₊₁): "
        "moving one point changes at most p+1 segments (local control), and at any u only p+1 "
        "points matter, so the curve stays in their convex hull. The functions are never negative and "
        "add up to 1 on the domain [tₚ, tₙ].\n\n"
        "A knot repeated k times lowers the smoothness there to Cᵖ⁻ᵏ. Open-uniform "
        "knots repeat the end knots p+1 times so the curve starts at the first point and ends at the "
        "last. de Boor's construction evaluates C(u) by repeated interpolation of the p+1 active points "
        "with knot ratios. Inserting a knot (Boehm) adds one control point and keeps the curve; inserting "
        "every knot until it has multiplicity p splits the curve into Bezier segments."),
        {R"(C(u) = \sum_{i=0}^{n-1} N_{i,p}(u)\,P_i)",
         R"(N_{i,p}(u) = \frac{u - t_i}{t_{i+p} - t_i}\,N_{i,p-1}(u) + \frac{t_{i+p+1} - u}{t_{i+p+1} - t_{i+1}}\,N_{i+1,p-1}(u))",
         R"(P_i^{[r]} = (1 - \alpha_{i,r})\,P_{i-1}^{[r-1]} + \alpha_{i,r}\,P_i^{[r-1]},\qquad \alpha_{i,r} = \frac{u - t_i}{t_{i+p+1-r} - t_i})",
         R"(p(t) = \frac{1}{6} \begin{bmatrix} t^3 & t^2 & t & 1 \end{bmatrix} \begin{bmatrix} -1 & 3 & -3 & 1 \\ 3 & -6 & 3 & 0 \\ -3 & 0 & 3 & 0 \\ 1 & 4 & 1 & 0 \end{bmatrix} \begin{bmatrix} P_0 \\ P_1 \\ P_2 \\ P_3 \end{bmatrix})"},
        {
            {N_("Cubic, open uniform"), {{"points", seven}, {"degree", 3}, {"knots", "open-uniform"}, {"t", 0.3}}},
            {N_("Cubic, uniform knots"), {{"points", seven}, {"degree", 3}, {"knots", "uniform"}, {"t", 0.3}}},
            {N_("Quadratic"), {{"points", seven}, {"degree", 2}, {"knots", "open-uniform"}, {"t", 0.3}}},
            {N_("Linear (the polygon)"), {{"points", seven}, {"degree", 1}, {"knots", "open-uniform"}, {"t", 0.3}}},
            {N_("Double knot: C¹ at u = 0.5"),
             {{"points", eight}, {"degree", 3}, {"knots", {0, 0, 0, 0, 0.25, 0.5, 0.5, 0.75, 1, 1, 1, 1}}, {"t", 0.5}}},
            {N_("Triple knot: a corner (C⁰)"),
             {{"points", seven}, {"degree", 3}, {"knots", {0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1}}, {"t", 0.5}}},
            {N_("Non-uniform knots"),
             {{"points", eight}, {"degree", 3}, {"knots", {0, 0, 0, 0, 0.1, 0.2, 0.3, 0.8, 1, 1, 1, 1}}, {"t", 0.3}}},
            {N_("Closed cubic"), {{"points", hexagon}, {"degree", 3}, {"closed", true}, {"t", 0.2}}},
            {N_("Closed quintic"), {{"points", hexagon}, {"degree", 5}, {"closed", true}, {"t", 0.2}}},
            {N_("Long curve (2000 points)"),
             {{"points", points_json(long_curve(2000))}, {"degree", 3}, {"knots", "uniform"}, {"t", 0.5}}},
        },
        {{"polygon", N_("Control polygon"), 'o', true},
         {"knots", N_("Knot points C(tᵢ) on the curve"), 'k', true},
         {"segments", N_("Colour the segments"), 's', false},
         {"hull", N_("Convex hull of the active points"), 'h', false},
         {"construction", N_("de Boor construction at u"), 'c', true},
         {"locality", N_("Local control while dragging"), 'l', true},
         {"bezier", N_("Bezier segments (knot insertion)"), 'e', false}}};
}

}  // namespace

SPLINELAB_REGISTER_DEMO(BSplineDemo, describe);
SPLINELAB_USE_EXERCISE_SUPPORT(curve_scene_support);

}  // namespace splinelab::ui
