// NURBS: a weight per control point, the rational basis
// R_i = N_i w_i / Σ N_j w_j, and exact circles and ellipses (compared with
// the true conic, to rounding error).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <imgui.h>

#include "exercise/scene_support.hpp"
#include "i18n/translate.hpp"
#include "state/limits.hpp"
#include "bspline_common.hpp"
#include "nurbs_conic.hpp"
#include "math/bspline.hpp"
#include "math/bspline_sampling.hpp"
#include "math/nurbs.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

using Curve = NurbsCurve<glm::dvec2>;
using HomogeneousPoly = PiecewisePolynomial<glm::dvec3>;
using state::Json;

// The weight control's range and the Shift+drag limits: the state format's bounds.
constexpr double kMinWeight = state::limits::kMinWeight, kMaxWeight = state::limits::kMaxWeight;

// A preset from a curve the math library builds, with its reference conic.
Json conic_preset(const Result<Curve>& curve, const std::optional<Conic>& ref) {
    if (!curve) return Json::object();
    Json j = {{"points", state::write_points(curve->control())},
              {"weights", curve->weights()},
              {"degree", curve->degree()},
              {"knots", curve->knots().values()},
              {"t", 0.1}};
    if (ref) j["reference"] = conic_json(*ref);
    return j;
}


struct Doc {
    KnotScene scene;
    double t = 0.1;  // position along the domain, 0..1
    std::optional<Conic> reference;
};

enum Overlay : std::size_t { polygon, weights, unweighted, reference, point_at_u };

Result<Curve> build(const KnotScene& s) {
    auto kv = scene_knots(s);
    if (!kv) return kv.failure();
    return Curve::create(s.points, s.weights, std::move(kv).value());
}

std::vector<Preset> nurbs_presets();

class NurbsDemo final : public KnotSceneDemo<Doc> {
public:
    NurbsDemo() {
        declare_knot_controls();
        add_control({"weight", N_("weight wᵢ"), ControlKind::number, kMinWeight, kMaxWeight, 0.1, {},
                     N_("wᵢ of the selected point: larger pulls the curve towards it."), 0, "%.4g"},
                    [this] { return selected_point() ? doc_.scene.weights[std::size_t(editor_.selected())] : 1.0; },
                    [this](double v) {
                        if (selected_point()) doc_.scene.weights[std::size_t(editor_.selected())] = v;
                    })
            .enabled = [this] { return selected_point(); };
        add_command('*', N_("raise the selected point's weight (×1.25)"), [this] { scale_weight(1.25); });
        add_command('/', N_("lower the selected point's weight (÷1.25)"), [this] { scale_weight(1.0 / 1.25); });
        (void)load(nurbs_presets().front().fields);
    }

    void panel(Canvas& canvas, const Overlays& ov) override {
        const std::size_t n = doc_.scene.points.size();
        const std::string count = i18n::format(
            i18n::trn("{count} control point, degree p = {degree}", "{count} control points, degree p = {degree}", n),
            {{"count", n}, {"degree", doc_.scene.degree}});
        ImGui::TextWrapped("%s", count.c_str());
        ImGui::PushTextWrapPos(0.0f);
        fitting_text(selected_point()
                                      ? i18n::tr("Shift+drag a point up or down, or press * and /, to change its weight.")
                                      : i18n::tr("Click a point (or [ ]) to set its weight; Shift+drag changes it too."), true);
        ImGui::PopTextWrapPos();
        if (!curve()) return;
        knot_panel(canvas, i18n::tr("Rational basis Rᵢ,ₚ(u) = Nᵢ,ₚ wᵢ / Σ Nₖ,ₚ wₖ"), &doc_.scene.weights,
                   hovered_point());
        // Taken after the knot editor, which may have changed the scene (and so the cache).
        const Result<Curve>& c = curve();
        if (!c) return;
        if (doc_.reference && ov[reference]) {
            const std::string error = format_cell(conic_error(*c, *doc_.reference), "%.2e");
            const std::string text =
                is_circle(*doc_.reference)
                    ? i18n::format(i18n::tr("Max radial error vs. the true circle: {error}"), {{"error", error}})
                    : i18n::format(i18n::tr("Max radial error vs. the true ellipse: {error}"), {{"error", error}});
            fitting_text(text);
        }
    }

    std::vector<ResultTable> tables() const override { return knot_tables(&doc_.scene.weights); }

    void draw(Canvas& canvas, const Overlays& ov) override {
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        edit(canvas);
        const Result<Curve>& c = curve();
        if (!c) {
            canvas.dashed_polyline(doc_.scene.points, th.polygon, 1.5f * s, 5.0f * s);
            draw_points(canvas, ov[weights]);
            canvas.notice(degenerate_message(c.failure()));
            return;
        }
        const auto homogeneous = BSpline<glm::dvec3>::create(c->homogeneous_control(), c->knots());
        if (!homogeneous) return;
        const HomogeneousPoly poly = HomogeneousPoly::from_bspline(homogeneous.value());
        const auto eval = [&poly](double x) {
            const glm::dvec3 h = poly.evaluate(x);
            return glm::dvec2(h.x, h.y) / h.z;  // the projection w = 1
        };
        if (ov[polygon]) canvas.dashed_polyline(doc_.scene.points, th.polygon, 1.5f * s, 5.0f * s);
        if (ov[unweighted]) {
            if (auto plain = BSpline<glm::dvec2>::create(doc_.scene.points, c->knots())) {
                const auto pp = PiecewisePolynomial<glm::dvec2>::from_bspline(plain.value());
                const auto spans = sample_spans(canvas.view(), c->knots(), doc_.scene.points,
                                                [&pp](double x) { return pp.evaluate(x); });
                draw_span_samples(canvas, spans, th.series_color(1), 1.5f * s);
            }
        }
        draw_span_samples(canvas, sample_spans(canvas.view(), c->knots(), doc_.scene.points, eval), th.curve, 2.5f * s);
        if (doc_.reference && ov[reference]) draw_reference(canvas, *c, *doc_.reference);
        if (ov[point_at_u]) draw_point_at_u(canvas, eval(current_u()), current_u());
        draw_points(canvas, ov[weights]);
        notice_.draw(canvas);
    }

    std::optional<PiecewiseCurve<glm::dvec2>> inspected_curve() const override {
        const auto c = build(doc_.scene);
        if (!c) return std::nullopt;
        return piecewise_from(c.value());
    }

    std::vector<glm::dvec2> handles(const Overlays&) const override { return doc_.scene.points; }

private:
    Result<Doc> read(const state::Json& fields) const override {
        auto scene = read_knot_scene("nurbs", fields, {"reference"});
        if (!scene) return scene.failure();
        auto ref = read_reference(fields);  // checked by the reader already
        if (!ref) return ref.failure();
        return Doc{scene.value(), parameter_within(fields, "t", 0.1, {0.0, 1.0}), ref.value()};
    }

    std::string shown_otherwise(const state::Json& fields) const override {
        return joined_notices({plane_notice(fields), parameter_notice(fields, "t", doc_.t)});
    }
    state::Json write(const Doc& d) const override {
        Json j = write_curve_fields(d.scene);
        j["t"] = d.t;
        if (d.reference) j["reference"] = conic_json(*d.reference);
        return j;
    }

    void loaded() override { clear_selection(); }

    const Result<Curve>& curve() { return curve_.get(doc_.scene, build); }
    bool selected_point() const { return editor_.selected_of(doc_.scene.weights.size()).has_value(); }

    // The keys' weight edit, within the state format's bounds.
    void scale_weight(double factor) {
        if (!selected_point()) return notice_.show(i18n::tr("Select a point first ([ and ] choose one)."));
        double& w = doc_.scene.weights[std::size_t(editor_.selected())];
        const double next = std::clamp(w * factor, kMinWeight, kMaxWeight);
        if (next == w) return notice_.show(i18n::tr("This weight is at its limit."));
        w = next;
    }

    void edit(Canvas& canvas) {
        const ImGuiIO& io = ImGui::GetIO();
        EditorOptions opts;
        opts.min_points = 2;
        KnotScene& sc = doc_.scene;
        const std::vector<glm::dvec2> before = sc.points;
        const EditEvents ev = editor_.update(canvas, sc.points, opts);
        if (ev.added >= 0) sc.weights.insert(sc.weights.begin() + ev.added, 1.0);
        if (ev.deleted >= 0 && ev.deleted < static_cast<int>(sc.weights.size()))
            sc.weights.erase(sc.weights.begin() + ev.deleted);
        if (ev.added >= 0 || ev.deleted >= 0) point_count_changed();
        const int act = editor_.active();
        if (io.KeyShift && act >= 0 && ev.moved && before.size() == sc.points.size()) {
            // Shift+drag: up makes the point pull harder, the point stays put.
            sc.points[std::size_t(act)] = before[std::size_t(act)];
            double& w = sc.weights[std::size_t(act)];
            w = std::clamp(w * std::exp(-0.01 * double(io.MouseDelta.y)), kMinWeight, kMaxWeight);
        }
    }

    void draw_points(Canvas& canvas, bool with_weights) {
        const Theme& th = canvas.theme();
        const auto names = point_names(canvas.view(), doc_.scene.points);
        for (std::size_t i = 0; i < doc_.scene.points.size(); ++i) {
            const int idx = static_cast<int>(i);
            const bool hot = idx == editor_.hovered() || idx == editor_.active();
            const double w = i < doc_.scene.weights.size() ? doc_.scene.weights[i] : 1.0;
            // Area grows with the weight, within readable limits.
            const float size = static_cast<float>(std::clamp(std::sqrt(w), 0.55, 2.2));
            const float r = canvas.handle_radius() * size * (hot ? 1.25f : 1.0f);
            const ImU32 fill = idx == editor_.active()                 ? th.point_active
                               : hot || idx == editor_.selected() ? th.point_hover
                                                                  : th.point;
            canvas.point(doc_.scene.points[i], r, fill, th.point_outline);
            if (names[i].empty()) continue;
            char buf[48];
            if (with_weights) std::snprintf(buf, sizeof buf, "%s  w=%.3g", names[i].c_str(), w);
            else std::snprintf(buf, sizeof buf, "%s", names[i].c_str());
            point_label(canvas, doc_.scene.points[i], buf, th.text, r);
        }
    }

    Cached<KnotScene, Result<Curve>> curve_;
};

std::vector<Preset> nurbs_presets() {
    DemoDescriptor d;  // only its presets
    const double r = 2.0;
    const Conic circle{{0, 0}, {r, 0}, {0, r}};
    const Conic ellipse{{0, 0}, {3.0, 0}, {0, 1.6}};
    const Conic quarter{{-1, -1}, {3, 0}, {0, 3}};
    d.presets = {
        {N_("Circle (9 points)"), conic_preset(nurbs_circle_9_point(circle.center, r), circle)},
        {N_("Circle (7 points)"), conic_preset(nurbs_circle_7_point(circle.center, r), circle)},
        {N_("Ellipse (9 points)"),
         conic_preset(nurbs_circle_9_point(ellipse.center, ellipse.axis_u, ellipse.axis_v), ellipse)},
        {N_("Quarter-circle arc"),
         conic_preset(nurbs_ellipse_arc(quarter.center, quarter.axis_u, quarter.axis_v, 0.0,
                                        0.5 * 3.14159265358979323846),
                      quarter)},
    };
    const Json arc = state::write_points(std::vector<glm::dvec2>{{-3, -1}, {0, 2.5}, {3, -1}});
    d.presets.push_back({N_("Parabola (middle w = 1)"),
                   {{"points", arc}, {"weights", {1, 1, 1}}, {"degree", 2}, {"knots", "open-uniform"}, {"t", 0.5}}});
    d.presets.push_back({N_("Hyperbola (middle w = 3)"),
                   {{"points", arc}, {"weights", {1, 3, 1}}, {"degree", 2}, {"knots", "open-uniform"}, {"t", 0.5}}});
    d.presets.push_back({N_("Ellipse arc (middle w = 0.3)"),
                   {{"points", arc}, {"weights", {1, 0.3, 1}}, {"degree", 2}, {"knots", "open-uniform"}, {"t", 0.5}}});
    d.presets.push_back({N_("Weights pull and push"),
                   {{"points", state::write_points(std::vector<glm::dvec2>{
                                   {-3.5, -1}, {-2.5, 1.5}, {-0.8, 2}, {0.2, -0.5}, {1.5, -1.8}, {2.8, 0.2}, {3.5, 2}})},
                    {"weights", {1, 1, 4, 1, 0.3, 1, 1}},
                    {"degree", 3},
                    {"knots", "open-uniform"},
                    {"t", 0.3}}});
    return d.presets;
}

DemoDescriptor describe() {
    return {"nurbs",
            N_("NURBS"),
            N_("Weights, the rational basis and exact circles and ellipses"),
            70,
            N_("A NURBS curve gives every control point a weight wᵢ > 0 and divides by the weighted sum:\n"
            "C(u) = Σ Nᵢ,ₚ(u) wᵢ Pᵢ / Σ Nᵢ,ₚ(u) wᵢ = Σ Rᵢ,ₚ(u) Pᵢ.\n"
            "Raising a weight pulls the curve towards its point, lowering it pushes the curve away; with "
            "all weights equal it is the ordinary B-spline. The rational functions Rᵢ,ₚ still add up to 1 "
            "and keep local support, so convex hull and local control survive.\n\n"
            "The same curve is a B-spline of the points (wᵢPᵢ, wᵢ) one dimension up, projected back "
            "onto w = 1. Because of that projection, NURBS reproduce conics exactly: a quadratic arc whose "
            "middle weight is cos(θ/2) is a circular arc of angle θ. Four 90° arcs (weights 1 and √2/2) "
            "give the 9-point circle, three 120° arcs (weights 1 and 1/2) the 7-point one. The dashed "
            "conic is the true circle or ellipse; the error is rounding error only. A single quadratic "
            "arc is an ellipse for w < 1, a parabola for w = 1 and a hyperbola for w > 1."),
            {R"(C(u) = \frac{\sum_i N_{i,p}(u)\,w_i\,P_i}{\sum_i N_{i,p}(u)\,w_i} = \sum_i R_{i,p}(u)\,P_i)",
             // TRANSLATORS: LaTeX; translate only the words inside \text{...}.
             N_(R"((w_i P_i,\ w_i)\ \text{is an ordinary B-spline in homogeneous coordinates})"),
             // TRANSLATORS: LaTeX; translate only the words inside \text{...}.
             N_(R"(\text{quarter circle: } P = (1,0),\,(1,1),\,(0,1),\quad w = 1,\ \tfrac{\sqrt{2}}{2},\ 1)")},
            nurbs_presets(),
            {{"polygon", N_("Control polygon"), 'o', true},
             {"weights", N_("Weights next to the points"), 'w', true},
             {"unweighted", N_("The same points with all weights 1"), 'u', false},
             {"reference", N_("True circle / ellipse and the error"), 'r', true},
             {"point", N_("Point at u"), 'c', true}}};
}

}  // namespace

SPLINELAB_REGISTER_DEMO(NurbsDemo, describe);
SPLINELAB_USE_EXERCISE_SUPPORT(curve_scene_support);

}  // namespace splinelab::ui
