// Bezier curves: de Casteljau's construction, the Bernstein basis, the convex
// hull property and the tangent p'(t) = n * sum B_i^(n-1)(t) (P_(i+1) - P_i).
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "math/bezier.hpp"
#include "ui/demo.hpp"
#include "state/curve_scene.hpp"
#include "ui/function_plot.hpp"
#include "ui/point_editor.hpp"
#include "ui/tessellate.hpp"

namespace splinelab::ui {
namespace {

using Curve = BezierCurve<glm::dvec2>;

class BezierDemo final : public Demo {
public:
    BezierDemo() { reset(); }

    void reset() {
        points_ = {{-3.0, -1.5}, {-2.0, 1.5}, {1.0, 2.0}, {3.0, -1.0}};
        t_ = 0.4;
    }

    void advance(double dt) override {
        if (!playing_) return;
        t_ += dt * 0.25;
        if (t_ > 1.0) t_ -= 1.0;
    }

    void controls(Canvas& canvas) override {
        ImGui::Text("Degree n = %d  (%d control points)", degree(), static_cast<int>(points_.size()));
        if (ImGui::Button("Add point")) {
            const glm::dvec2 last = points_.back();
            const glm::dvec2 prev = points_.size() > 1 ? points_[points_.size() - 2] : last - glm::dvec2(1, 0);
            points_.push_back(last + (last - prev) * 0.5 + glm::dvec2(0.0, 0.5));
            editor_.select(static_cast<int>(points_.size()) - 1);
        }
        ImGui::SameLine();
        const bool can_delete = points_.size() > 1;
        if (!can_delete) ImGui::BeginDisabled();
        if (ImGui::Button("Delete point")) {
            const int sel = editor_.selected();
            points_.erase(points_.begin() + (sel >= 0 ? sel : static_cast<int>(points_.size()) - 1));
            editor_.select(-1);
        }
        if (!can_delete) ImGui::EndDisabled();
        ImGui::TextDisabled("Double-click: add, right-click: delete");

        float t = static_cast<float>(t_);
        if (ImGui::SliderFloat("t", &t, 0.0f, 1.0f, "%.3f")) t_ = t;
        ImGui::SameLine();
        if (ImGui::Button(playing_ ? "Pause" : "Play")) playing_ = !playing_;


        const auto curve = Curve::from_points(points_);
        if (!curve) return;
        PlotSpec spec;
        spec.title = "Bernstein basis Bᵢⁿ(t), n = " + std::to_string(degree());
        spec.function_count = degree() + 1;
        spec.marker = t_;
        spec.highlight = editor_.hovered();
        const int n = degree();
        function_plot(spec, [n](int i, double x) { return bernstein(n, i, x); }, canvas.theme(), canvas.ui_scale(),
                      150.0f * canvas.ui_scale());
    }

    void draw(Canvas& canvas) override {
        EditorOptions opts;
        opts.min_points = 1;
        editor_.update(canvas, points_, opts);

        const Theme& th = canvas.theme();
        const auto curve = Curve::from_points(points_);
        if (!curve) {
            canvas.notice(curve.error());
            return;
        }
        if (show_hull_) {
            const auto hull = convex_hull(points_);
            canvas.filled_convex(hull, th.hull_fill);
            canvas.polyline(hull, th.hull_edge, 1.0f * canvas.ui_scale(), true);
        }
        if (show_polygon_) canvas.dashed_polyline(points_, th.polygon, 1.5f * canvas.ui_scale(), 5.0f * canvas.ui_scale());

        const int samples = samples_for_polygon(canvas.view(), points_);
        canvas.polyline(sample_curve([&](double t) { return curve->evaluate(t); }, 0.0, 1.0, samples), th.curve,
                        2.5f * canvas.ui_scale());

        if (show_construction_) {
            // Level k of the triangle holds the points after k rounds of
            // linear interpolation; each level gets its own colour.
            const auto levels = curve->de_casteljau_levels(t_);
            for (std::size_t k = 1; k < levels.size(); ++k) {
                const ImU32 c = th.series_color(static_cast<int>(k) - 1);
                canvas.polyline(levels[k], c, 1.5f * canvas.ui_scale());
                for (const auto& p : levels[k]) canvas.point(p, 3.5f * canvas.ui_scale(), c, th.point_outline);
            }
        }
        if (show_tangent_) {
            const glm::dvec2 p = curve->evaluate(t_);
            // p'(t) spans the parameter interval: drawn at 1/n of its length it
            // matches the last de Casteljau segment.
            const glm::dvec2 d = curve->tangent(t_) / std::max(1.0, double(degree()));
            canvas.arrow(p, p + d, th.tangent, 2.5f * canvas.ui_scale());
            canvas.point(p, 5.0f * canvas.ui_scale(), th.marker, th.point_outline);
            char buf[32];
            std::snprintf(buf, sizeof buf, "p(%.2f)", t_);
            canvas.label(p, buf, th.marker);
        }
        for (std::size_t i = 0; i < points_.size(); ++i) {
            const int idx = static_cast<int>(i);
            const bool hot = idx == editor_.hovered() || idx == editor_.active();
            const float r = canvas.handle_radius() * (hot ? 1.35f : 1.0f);
            const ImU32 fill = idx == editor_.active() ? th.point_active : hot ? th.point_hover : th.point;
            canvas.point(points_[i], r, fill, th.point_outline);
            canvas.label(points_[i], "P" + std::to_string(i), th.text);
        }
    }

    state::Json save_state() const override {
        state::BezierScene<glm::dvec2> scene;
        scene.points = points_;
        state::Json j = state::curve_scene_fields<glm::dvec2>(scene);
        j["t"] = t_;
        return j;
    }

    std::string load_state(const state::Json& doc) override {
        auto scene = state::parse_curve_scene<glm::dvec2>({"bezier", doc});
        if (!scene) return scene.error();
        const auto& bez = std::get<state::BezierScene<glm::dvec2>>(scene.value());
        if (bez.spline) return "Bezier spline mode is not available in this version";
        if (auto c = Curve::from_points(bez.points); !c) return c.error();
        auto t = state::read_number(doc, "t", 0.5, 0.0, 1.0);
        if (!t) return t.error();
        points_ = bez.points;
        t_ = t.value();
        return "";
    }

    OverlayList overlays() override {
        return {{"polygon", "Control polygon", 'p', &show_polygon_},
                {"hull", "Convex hull", 'h', &show_hull_},
                {"construction", "de Casteljau construction", 'c', &show_construction_},
                {"tangent", "Point and tangent at t", 't', &show_tangent_}};
    }

    std::string explanation() const override {
        return "A Bezier curve of degree n blends its n+1 control points with the Bernstein "
               "polynomials: p(t) = Σ Bᵢⁿ(t) Pᵢ, with Bᵢⁿ(t) = C(n,i) tⁱ (1−t)ⁿ⁻ⁱ. The weights are "
               "never negative and always sum to 1, so the curve stays inside the convex hull of its "
               "points. It starts at P₀ and ends at Pₙ, leaving along P₀P₁ and arriving along Pₙ₋₁Pₙ.\n\n"
               "de Casteljau's construction finds p(t) by repeated linear interpolation: split every "
               "edge of the polygon at ratio t, join the new points, and repeat until one point is "
               "left. The last segment it draws is tangent to the curve, and the derivative is itself a "
               "Bezier curve of degree n−1: p'(t) = n Σ Bᵢⁿ⁻¹(t) (Pᵢ₊₁ − Pᵢ).";
    }

    std::vector<std::string> formulas() const override {
        return {R"(p(t) = \sum_{i=0}^{n} B_i^n(t)\,P_i,\qquad B_i^n(t) = \binom{n}{i} t^i (1-t)^{n-i})",
                R"(P_i^{(k)} = (1-t)\,P_i^{(k-1)} + t\,P_{i+1}^{(k-1)},\qquad p(t) = P_0^{(n)})",
                R"(p'(t) = n \sum_{i=0}^{n-1} B_i^{n-1}(t)\,(P_{i+1} - P_i))"};
    }

    std::vector<Preset> presets() const override {
        return {{"Cubic arch", {{"points", {{-3, -1.5}, {-2, 1.5}, {1, 2}, {3, -1}}}, {"t", 0.4}}},
                {"S-curve", {{"points", {{-3, -1}, {-1, 3}, {1, -3}, {3, 1}}}, {"t", 0.5}}},
                {"Quadratic", {{"points", {{-2, -1}, {0, 2}, {2, -1}}}, {"t", 0.5}}},
                {"Loop", {{"points", {{-2, 0}, {3, 2.5}, {-3, 2.5}, {2, 0}}}, {"t", 0.5}}},
                {"Degree 6", {{"points", {{-3, 0}, {-2.5, 2}, {-1, -1}, {0, 2.5}, {1, -1}, {2.5, 2}, {3, 0}}},
                              {"t", 0.5}}}};
    }

    std::optional<PiecewiseCurve<glm::dvec2>> inspected_curve() const override {
        auto c = Curve::from_points(points_);
        if (!c) return std::nullopt;
        return piecewise_from(c.value());
    }

    std::vector<glm::dvec2> handles() const override { return points_; }

private:
    int degree() const { return static_cast<int>(points_.size()) - 1; }

    std::vector<glm::dvec2> points_;
    double t_ = 0.4;
    bool playing_ = false;
    bool show_polygon_ = true;
    bool show_hull_ = true;
    bool show_construction_ = true;
    bool show_tangent_ = true;
    PointEditor editor_;
};

}  // namespace

SPLINELAB_REGISTER_DEMO(30, "bezier", "Bezier curves",
                        "de Casteljau's construction, the Bernstein basis and the convex hull", BezierDemo);

}  // namespace splinelab::ui
