// NURBS: a weight per control point, the rational basis
// R_i = N_i w_i / Σ N_j w_j, and exact circles and ellipses (compared with
// the true conic, to rounding error).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <imgui.h>

#include "bspline_common.hpp"
#include "bspline_knot_editor.hpp"
#include "math/bspline.hpp"
#include "math/bspline_sampling.hpp"
#include "math/nurbs.hpp"
#include "state/curve_scene.hpp"
#include "ui/legacy_demo.hpp"
#include "ui/point_editor.hpp"

namespace splinelab::ui {
namespace {

using Scene = state::BSplineScene<glm::dvec2>;
using Curve = NurbsCurve<glm::dvec2>;
using HomogeneousPoly = PiecewisePolynomial<glm::dvec3>;
using state::Json;
using state::KnotMode;

constexpr int kMaxDemoDegree = 5;
constexpr double kMinWeight = 0.01, kMaxWeight = 100.0;

// Until this demo moves to the declarative model (next commit): the u sweep
// the shared base now declares as controls.
struct ParameterSweep {
    double t = 0.0;
    bool playing = false;
    void advance(double dt) {
        if (!playing) return;
        t += dt * 0.08;
        if (t > 1.0) t -= 1.0;
    }
    double u(double a, double b) const { return a + std::clamp(t, 0.0, 1.0) * (b - a); }
    void controls(double a, double b) {
        float uf = static_cast<float>(u(a, b));
        if (ImGui::SliderFloat("u", &uf, static_cast<float>(a), static_cast<float>(b), "%.3f"))
            t = std::clamp((double(uf) - a) / (b - a), 0.0, 1.0);
        ImGui::SameLine();
        if (ImGui::Button(playing ? "Pause" : "Play")) playing = !playing;
    }
};

// The conic c + cos(a) U + sin(a) V a preset was built from.
struct Conic {
    glm::dvec2 center, axis_u, axis_v;
};

Json pair_json(glm::dvec2 p) { return Json::array({p.x, p.y}); }

Result<glm::dvec2> read_pair(const Json& obj, const char* field) {
    const std::string where = std::string("\"reference\".\"") + field + "\"";
    if (!obj.contains(field)) return make_error("missing field " + where);
    const Json& v = obj[field];
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
        return make_error(where + " must be a pair of numbers [x, y]");
    const glm::dvec2 p{v[0].get<double>(), v[1].get<double>()};
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return make_error(where + " is not finite");
    return p;
}

Result<std::optional<Conic>> read_reference(const Json& doc) {
    if (!doc.contains("reference")) return std::optional<Conic>{};
    const Json& r = doc["reference"];
    if (!r.is_object()) return make_error("\"reference\" must be an object {\"center\", \"axis_u\", \"axis_v\"}");
    if (auto known = state::check_known_fields(r, {"center", "axis_u", "axis_v"}); !known)
        return make_error("\"reference\": " + known.error());
    auto c = read_pair(r, "center");
    if (!c) return make_error(c.error());
    auto u = read_pair(r, "axis_u");
    if (!u) return make_error(u.error());
    auto v = read_pair(r, "axis_v");
    if (!v) return make_error(v.error());
    const double det = u->x * v->y - u->y * v->x;
    if (!(std::abs(det) > 1e-12)) return make_error("\"reference\" axes must not be parallel or zero");
    return std::optional<Conic>{Conic{*c, *u, *v}};
}

// A preset from a curve the math library builds, with its reference conic.
Json conic_preset(const Result<Curve>& curve, const std::optional<Conic>& ref) {
    if (!curve) return Json::object();
    Json j = {{"points", state::write_points(curve->control())},
              {"weights", curve->weights()},
              {"degree", curve->degree()},
              {"knots", curve->knots().values()},
              {"t", 0.1}};
    if (ref)
        j["reference"] = {{"center", pair_json(ref->center)},
                          {"axis_u", pair_json(ref->axis_u)},
                          {"axis_v", pair_json(ref->axis_v)}};
    return j;
}

class NurbsDemo final : public LegacyDemo {
public:
    NurbsDemo() {
        const auto preset = presets().front().fields;
        load_state(preset);
    }

    void advance(double dt) override {
        notice_.advance(dt);
        sweep_.advance(dt);
    }

    void legacy_controls(Canvas& canvas) override {
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        ImGui::TextWrapped("%d control points, degree p = %d", static_cast<int>(scene_.points.size()), scene_.degree);
        int p = scene_.degree;
        if (ImGui::SliderInt("degree p", &p, 1, kMaxDemoDegree)) set_degree(p);
        KnotMode mode = scene_.knot_mode;
        const bool mode_changed = knot_mode_radios(mode);
        if (mode_changed) set_knot_mode(mode);

        const int sel = editor_.selected();
        if (sel >= 0 && sel < static_cast<int>(scene_.weights.size())) {
            float w = static_cast<float>(scene_.weights[std::size_t(sel)]);
            const std::string label = "weight w" + std::to_string(sel);
            if (ImGui::SliderFloat(label.c_str(), &w, 0.05f, 20.0f, "%.3f", ImGuiSliderFlags_Logarithmic))
                scene_.weights[std::size_t(sel)] = std::clamp(double(w), kMinWeight, kMaxWeight);
        } else {
            ImGui::TextDisabled("Click a point to set its weight.");
        }
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled("Shift+drag a point up or down to change its weight.");
        ImGui::PopTextWrapPos();

        const auto curve = build();
        if (!curve) return;
        sweep_.controls(curve->domain_begin(), curve->domain_end());

        const KnotWindow window = knot_window(curve->knots(), current_u(*curve));
        BasisPlotSpec spec;
        spec.title = "Rational basis Rᵢ,ₚ(u) = Nᵢ,ₚ wᵢ / Σ Nₖ,ₚ wₖ";
        spec.knots = &curve->knots();
        spec.window = window;
        spec.u = current_u(*curve);
        spec.hovered = editor_.hovered() >= 0 ? editor_.hovered() : editor_.active();
        spec.weights = &scene_.weights;
        basis_plot(spec, th, s, 130.0f * s);

        ImGui::TextDisabled("Knots: drag a marker; stacked = multiple");
        std::vector<double> knots = curve->knots().values();
        if (knot_editor_.update(knots, scene_.degree, scene_.points.size(), current_u(*curve), window, true, th, s)) {
            scene_.knot_mode = KnotMode::Custom;
            scene_.knots = knots;
        }
        const int ks = knot_editor_.selected();
        if (ks >= 0 && ks < static_cast<int>(knots.size())) {
            ImGui::Text("t%d = %.3f, multiplicity %d", ks, knots[std::size_t(ks)],
                        static_cast<int>(std::count(knots.begin(), knots.end(), knots[std::size_t(ks)])));
            std::optional<std::string> err;
            if (ImGui::Button("Raise multiplicity"))
                err = knot_editor_.raise_multiplicity(knots, scene_.degree, scene_.points.size());
            ImGui::SameLine();
            if (ImGui::Button("Lower")) err = knot_editor_.lower_multiplicity(knots, scene_.degree, scene_.points.size());
            if (err && err->empty()) {
                scene_.knot_mode = KnotMode::Custom;
                scene_.knots = knots;
            } else if (err) {
                notice_.show("Cannot change the multiplicity: " + *err + ".");
            }
        }
        if (reference_ && show_reference_) {
            const double e = conic_error(*curve);
            ImGui::Text("Max radial error vs. the true %s: %.2e", is_circle() ? "circle" : "ellipse", e);
        }
    }

    void legacy_draw(Canvas& canvas) override {
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        const ImGuiIO& io = ImGui::GetIO();
        EditorOptions opts;
        opts.min_points = 2;
        const std::vector<glm::dvec2> before = scene_.points;
        const EditEvents ev = editor_.update(canvas, scene_.points, opts);
        if (ev.added >= 0)
            scene_.weights.insert(scene_.weights.begin() + ev.added, 1.0);
        if (ev.deleted >= 0 && ev.deleted < static_cast<int>(scene_.weights.size()))
            scene_.weights.erase(scene_.weights.begin() + ev.deleted);
        if (ev.added >= 0 || ev.deleted >= 0) {
            knot_editor_.select(-1);
            notice_.show(refit_custom_knots(scene_, scene_.degree));
        }
        const int act = editor_.active();
        if (io.KeyShift && act >= 0 && ev.moved && before.size() == scene_.points.size()) {
            // Shift+drag: up makes the point pull harder, the point stays put.
            scene_.points[std::size_t(act)] = before[std::size_t(act)];
            double& w = scene_.weights[std::size_t(act)];
            w = std::clamp(w * std::exp(-0.01 * double(io.MouseDelta.y)), kMinWeight, kMaxWeight);
        }

        const auto curve = build();
        if (!curve) {
            canvas.dashed_polyline(scene_.points, th.polygon, 1.5f * s, 5.0f * s);
            draw_points(canvas);
            canvas.notice(degenerate_message(curve.error()));
            return;
        }
        const auto homogeneous = BSpline<glm::dvec3>::create(curve->homogeneous_control(), curve->knots());
        if (!homogeneous) return;
        const HomogeneousPoly poly = HomogeneousPoly::from_bspline(homogeneous.value());
        const auto eval = [&poly](double x) {
            const glm::dvec3 h = poly.evaluate(x);
            return glm::dvec2(h.x, h.y) / h.z;  // the projection w = 1
        };

        if (show_polygon_) canvas.dashed_polyline(scene_.points, th.polygon, 1.5f * s, 5.0f * s);
        if (show_unweighted_) {
            if (auto plain = BSpline<glm::dvec2>::create(scene_.points, curve->knots())) {
                const auto pp = PiecewisePolynomial<glm::dvec2>::from_bspline(plain.value());
                const auto spans = sample_spans(canvas.view(), curve->knots(), scene_.points,
                                                [&pp](double x) { return pp.evaluate(x); });
                draw_span_samples(canvas, spans, th.series_color(1), 1.5f * s);
            }
        }
        const auto spans = sample_spans(canvas.view(), curve->knots(), scene_.points, eval);
        draw_span_samples(canvas, spans, th.curve, 2.5f * s);
        if (reference_ && show_reference_) {
            std::vector<glm::dvec2> conic;
            for (int k = 0; k <= 256; ++k) {
                const double a = 2.0 * 3.14159265358979323846 * k / 256.0;
                conic.push_back(reference_->center + std::cos(a) * reference_->axis_u + std::sin(a) * reference_->axis_v);
            }
            canvas.dashed_polyline(conic, th.tangent, 1.5f * s, 6.0f * s);
            char buf[80];
            std::snprintf(buf, sizeof buf, "max radial error %.1e", conic_error(*curve));
            // In the canvas's lower right corner, clear of the points and their labels.
            const glm::dvec2 corner = canvas.view().viewport_origin() + canvas.view().viewport_size();
            const double w = double(ImGui::CalcTextSize(buf).x);
            canvas.label(canvas.view().to_world(corner - glm::dvec2(w + 16.0 * s, 12.0 * s)), buf, th.tangent, {0, 0});
        }
        if (show_point_) {
            draw_point_at_u(canvas, eval(current_u(*curve)), current_u(*curve));
        }
        draw_points(canvas);
        notice_.draw(canvas);
    }

    state::Json save_state() const override {
        Json j = state::curve_scene_fields<glm::dvec2>(state::CurveScene<glm::dvec2>{scene_});
        j["t"] = sweep_.t;
        if (reference_)
            j["reference"] = {{"center", pair_json(reference_->center)},
                              {"axis_u", pair_json(reference_->axis_u)},
                              {"axis_v", pair_json(reference_->axis_v)}};
        return j;
    }

    std::string load_state(const state::Json& doc) override {
        auto parsed = state::parse_curve_scene<glm::dvec2>({"nurbs", doc});
        if (!parsed) return parsed.error();
        Scene scene = std::get<Scene>(parsed.value());
        if (scene.degree > kMaxDemoDegree) return "\"degree\" must be between 1 and 5 in this demo";
        if (scene.closed) return "\"closed\" NURBS curves are not available; use clamped knots (see the circle presets)";
        if (scene.points.size() < 2) return "\"points\" must hold at least 2 points";
        for (std::size_t i = 0; i < scene.weights.size(); ++i)
            if (scene.weights[i] < kMinWeight || scene.weights[i] > kMaxWeight)
                return "\"weights\"[" + std::to_string(i) + "] must be between 0.01 and 100";
        if (scene.knot_mode == KnotMode::Custom)
            if (auto kv = KnotVector::from_values(scene.knots, scene.degree, scene.points.size()); !kv)
                return "\"knots\": " + kv.error();
        auto ref = read_reference(doc);
        if (!ref) return ref.error();
        auto t = state::read_number(doc, "t", 0.1, 0.0, 1.0);
        if (!t) return t.error();
        scene_ = std::move(scene);
        reference_ = ref.value();
        sweep_.t = t.value();
        return "";
    }

    OverlayList overlays() override {
        return {{"polygon", "Control polygon", 'p', &show_polygon_},
                {"weights", "Weights next to the points", 'w', &show_weights_},
                {"unweighted", "The same points with all weights 1", 'u', &show_unweighted_},
                {"reference", "True circle / ellipse and the error", 'r', &show_reference_},
                {"point", "Point at u", 'c', &show_point_}};
    }

    std::vector<std::string> formulas() const override {
        return {R"(C(u) = \frac{\sum_i N_{i,p}(u)\,w_i\,P_i}{\sum_i N_{i,p}(u)\,w_i} = \sum_i R_{i,p}(u)\,P_i)",
                R"((w_i P_i,\ w_i)\ \text{is an ordinary B-spline in homogeneous coordinates})",
                R"(\text{quarter circle: } P = (1,0),\,(1,1),\,(0,1),\quad w = 1,\ \tfrac{\sqrt{2}}{2},\ 1)"};
    }

    std::string explanation() const override {
        return "A NURBS curve gives every control point a weight wᵢ > 0 and divides by the weighted sum:\n"
               "C(u) = Σ Nᵢ,ₚ(u) wᵢ Pᵢ / Σ Nᵢ,ₚ(u) wᵢ = Σ Rᵢ,ₚ(u) Pᵢ.\n"
               "Raising a weight pulls the curve towards its point, lowering it pushes the curve away; with "
               "all weights equal it is the ordinary B-spline. The rational functions Rᵢ,ₚ still add up to 1 "
               "and keep local support, so convex hull and local control survive.\n\n"
               "The same curve is a B-spline of the points (wᵢPᵢ, wᵢ) one dimension up, projected back "
               "onto w = 1. Because of that projection, NURBS reproduce conics exactly: a quadratic arc whose "
               "middle weight is cos(θ/2) is a circular arc of angle θ. Four 90° arcs (weights 1 and √2/2) "
               "give the 9-point circle, three 120° arcs (weights 1 and 1/2) the 7-point one. The dashed "
               "conic is the true circle or ellipse; the error is rounding error only. A single quadratic "
               "arc is an ellipse for w < 1, a parabola for w = 1 and a hyperbola for w > 1.";
    }

    std::vector<Preset> presets() const override {
        const double r = 2.0;
        const Conic circle{{0, 0}, {r, 0}, {0, r}};
        const Conic ellipse{{0, 0}, {3.0, 0}, {0, 1.6}};
        const Conic quarter{{-1, -1}, {3, 0}, {0, 3}};
        std::vector<Preset> out = {
            {"Circle (9 points)", conic_preset(nurbs_circle_9_point(circle.center, r), circle)},
            {"Circle (7 points)", conic_preset(nurbs_circle_7_point(circle.center, r), circle)},
            {"Ellipse (9 points)",
             conic_preset(nurbs_circle_9_point(ellipse.center, ellipse.axis_u, ellipse.axis_v), ellipse)},
            {"Quarter-circle arc",
             conic_preset(nurbs_ellipse_arc(quarter.center, quarter.axis_u, quarter.axis_v, 0.0,
                                            0.5 * 3.14159265358979323846),
                          quarter)},
        };
        const Json arc = state::write_points(std::vector<glm::dvec2>{{-3, -1}, {0, 2.5}, {3, -1}});
        out.push_back({"Parabola (middle w = 1)",
                       {{"points", arc}, {"weights", {1, 1, 1}}, {"degree", 2}, {"knots", "open-uniform"}, {"t", 0.5}}});
        out.push_back({"Hyperbola (middle w = 3)",
                       {{"points", arc}, {"weights", {1, 3, 1}}, {"degree", 2}, {"knots", "open-uniform"}, {"t", 0.5}}});
        out.push_back({"Ellipse arc (middle w = 0.3)",
                       {{"points", arc}, {"weights", {1, 0.3, 1}}, {"degree", 2}, {"knots", "open-uniform"}, {"t", 0.5}}});
        out.push_back({"Weights pull and push",
                       {{"points", state::write_points(std::vector<glm::dvec2>{
                                       {-3.5, -1}, {-2.5, 1.5}, {-0.8, 2}, {0.2, -0.5}, {1.5, -1.8}, {2.8, 0.2}, {3.5, 2}})},
                        {"weights", {1, 1, 4, 1, 0.3, 1, 1}},
                        {"degree", 3},
                        {"knots", "open-uniform"},
                        {"t", 0.3}}});
        return out;
    }

    std::optional<PiecewiseCurve<glm::dvec2>> inspected_curve() const override {
        if (scene_.points.size() > kMaxInspectedPoints) return std::nullopt;
        const auto curve = build();
        if (!curve) return std::nullopt;
        return piecewise_from(curve.value());
    }

    std::vector<glm::dvec2> legacy_handles() const override { return scene_.points; }

private:
    Result<Curve> build() const {
        auto kv = scene_knots(scene_);
        if (!kv) return make_error(kv.error());
        return Curve::create(scene_.points, scene_.weights, std::move(kv).value());
    }

    double current_u(const Curve& c) const { return sweep_.u(c.domain_begin(), c.domain_end()); }

    bool is_circle() const {
        return reference_ && std::abs(glm::dot(reference_->axis_u, reference_->axis_v)) < 1e-12 &&
               std::abs(glm::length(reference_->axis_u) - glm::length(reference_->axis_v)) < 1e-12;
    }

    // The largest | |(a, b)| - 1 | over the curve, where C = c + a U + b V:
    // the radial distance for a circle (times its radius), in units of the
    // semi-axes for an ellipse.
    double conic_error(const Curve& curve) const {
        const Conic& r = *reference_;
        const double det = r.axis_u.x * r.axis_v.y - r.axis_u.y * r.axis_v.x;
        const double scale = is_circle() ? glm::length(r.axis_u) : 1.0;
        double worst = 0.0;
        const int samples = 2048;
        for (int k = 0; k <= samples; ++k) {
            const double x = curve.domain_begin() + (curve.domain_end() - curve.domain_begin()) * k / samples;
            const glm::dvec2 d = curve.evaluate(x) - r.center;
            const double a = (d.x * r.axis_v.y - d.y * r.axis_v.x) / det;
            const double b = (r.axis_u.x * d.y - r.axis_u.y * d.x) / det;
            worst = std::max(worst, std::abs(std::hypot(a, b) - 1.0) * scale);
        }
        return worst;
    }

    std::string degenerate_message(const std::string& err) const {
        const std::size_t n = scene_.points.size();
        if (n < static_cast<std::size_t>(scene_.degree) + 1) return too_few_points_message(scene_.degree, n);
        return "This curve cannot be drawn: " + err + ".";
    }

    void set_degree(int p) {
        knot_editor_.select(-1);
        notice_.show(set_scene_degree(scene_, std::min(p, kMaxDemoDegree)));
    }

    void set_knot_mode(KnotMode mode) {
        if (const std::string err = set_scene_knot_mode(scene_, mode); !err.empty()) {
            notice_.show(err);
            return;
        }
        knot_editor_.select(-1);
    }

    void draw_points(Canvas& canvas) {
        const Theme& th = canvas.theme();
        const auto names = point_names(canvas.view(), scene_.points);
        for (std::size_t i = 0; i < scene_.points.size(); ++i) {
            const int idx = static_cast<int>(i);
            const bool hot = idx == editor_.hovered() || idx == editor_.active();
            const double w = i < scene_.weights.size() ? scene_.weights[i] : 1.0;
            // Area grows with the weight, within readable limits.
            const float size = static_cast<float>(std::clamp(std::sqrt(w), 0.55, 2.2));
            const float r = canvas.handle_radius() * size * (hot ? 1.25f : 1.0f);
            const ImU32 fill = idx == editor_.active() ? th.point_active
                               : hot || idx == editor_.selected() ? th.point_hover
                                                                  : th.point;
            canvas.point(scene_.points[i], r, fill, th.point_outline);
            if (names[i].empty()) continue;
            char buf[48];
            if (show_weights_) std::snprintf(buf, sizeof buf, "%s  w=%.3g", names[i].c_str(), w);
            else std::snprintf(buf, sizeof buf, "%s", names[i].c_str());
            point_label(canvas, scene_.points[i], buf, th.text, r);
        }
    }

    Scene scene_;
    std::optional<Conic> reference_;
    ParameterSweep sweep_{0.1};
    bool show_polygon_ = true;
    bool show_weights_ = true;
    bool show_unweighted_ = false;
    bool show_reference_ = true;
    bool show_point_ = true;
    TimedNotice notice_;
    PointEditor editor_;
    KnotEditor knot_editor_;
};

}  // namespace

SPLINELAB_REGISTER_LEGACY_DEMO(70, "nurbs", "NURBS",
                        "Weights, the rational basis and exact circles and ellipses", NurbsDemo);

}  // namespace splinelab::ui
