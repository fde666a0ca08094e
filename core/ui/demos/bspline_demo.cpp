// B-splines: the Cox-de Boor basis on a knot vector, de Boor's construction,
// local control, knot multiplicity and continuity, Boehm knot insertion and
// the conversion into Bezier segments, open and closed (periodic) curves.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <imgui.h>

#include "bspline_common.hpp"
#include "bspline_knot_editor.hpp"
#include "math/bspline.hpp"
#include "math/bspline_refine.hpp"
#include "math/bspline_sampling.hpp"
#include "state/curve_scene.hpp"
#include "ui/legacy_demo.hpp"
#include "ui/point_editor.hpp"

namespace splinelab::ui {
namespace {

using Scene = state::BSplineScene<glm::dvec2>;
using Curve = BSpline<glm::dvec2>;
using Poly = PiecewisePolynomial<glm::dvec2>;
using state::KnotMode;

constexpr int kMaxDemoDegree = 5;
constexpr std::size_t kMaxBezierSteps = 300;    // control points for the step-by-step conversion
constexpr std::size_t kMaxInspected = 400;      // control points for the continuity inspector

state::Json points_json(const std::vector<glm::dvec2>& pts) { return state::write_points(pts); }

// A long wavy curve, to show that drawing stays fast.
std::vector<glm::dvec2> long_curve(std::size_t n) {
    std::vector<glm::dvec2> pts;
    for (std::size_t i = 0; i < n; ++i) {
        const double s = double(i) / double(n - 1);
        pts.push_back({-4.0 + 8.0 * s, 1.5 * std::sin(40.0 * s) + 0.6 * std::sin(173.0 * s)});
    }
    return pts;
}

class BSplineDemo final : public LegacyDemo {
public:
    BSplineDemo() {
        scene_.points = {{-3.5, -1.0}, {-2.5, 1.5}, {-0.8, 2.0}, {0.2, -0.5}, {1.5, -1.8}, {2.8, 0.2}, {3.5, 2.0}};
        scene_.degree = 3;
    }

    void advance(double dt) override {
        notice_.advance(dt);
        sweep_.advance(dt);
    }

    void legacy_controls(Canvas& canvas) override {
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        ImGui::TextWrapped("%d control points, degree p = %d (order %d)", static_cast<int>(scene_.points.size()),
                           scene_.degree, scene_.degree + 1);
        int p = scene_.degree;
        if (ImGui::SliderInt("degree p", &p, 1, kMaxDemoDegree)) set_degree(p);

        ImGui::BeginDisabled(scene_.closed);
        KnotMode mode = scene_.knot_mode;
        const bool mode_changed = knot_mode_radios(mode);
        ImGui::EndDisabled();
        if (mode_changed) set_knot_mode(mode);
        if (ImGui::Checkbox("closed (periodic)", &scene_.closed)) {
            insert_preview_ = false;
            knot_editor_.select(-1);
        }

        const auto curve = build();
        if (!curve) return;
        sweep_.controls(curve->domain_begin(), curve->domain_end());

        // The basis plot and the knot line share one parameter axis.
        const KnotWindow window = knot_window(curve->knots(), current_u(*curve));
        BasisPlotSpec spec;
        spec.title = "Basis Nᵢ,ₚ(u), bold: the p+1 non-zero at u";
        spec.knots = &curve->knots();
        spec.window = window;
        spec.u = current_u(*curve);
        spec.hovered = editor_.hovered() >= 0 ? editor_.hovered() : editor_.active();
        spec.wrap = scene_.closed ? scene_.points.size() : 0;
        basis_plot(spec, th, s, 130.0f * s);

        ImGui::TextDisabled(scene_.closed ? "Knots (uniform while closed)" : "Knots: drag a marker; stacked = multiple");
        std::vector<double> knots = curve->knots().values();
        if (knot_editor_.update(knots, scene_.degree, curve->knots().control_count(), current_u(*curve), window,
                                !scene_.closed, th, s)) {
            set_custom_knots(std::move(knots), *curve);
            knots = scene_.knots;
        }
        const int sel = knot_editor_.selected();
        if (!scene_.closed && sel >= 0 && sel < static_cast<int>(knots.size())) {
            const double v = knots[std::size_t(sel)];
            const int mult = static_cast<int>(std::count(knots.begin(), knots.end(), v));
            ImGui::Text("t%d = %.3f, multiplicity %d: C%s there", sel, v, mult,
                        mult > scene_.degree ? "⁻¹ (a break)"
                                             : (std::to_string(scene_.degree - mult)).c_str());
            std::vector<double> edited = curve->knots().values();
            if (const auto err = multiplicity_buttons(knot_editor_, edited, scene_.degree, scene_.points.size())) {
                if (!err->empty()) notice_.show("Cannot change the multiplicity: " + *err + ".");
                else set_custom_knots(std::move(edited), *curve);
            }
        }

        ImGui::Spacing();
        ImGui::TextDisabled("Knot insertion (Boehm)");
        if (ImGui::Button("Insert knot at u")) insert_preview_ = true;
        if (insert_preview_) {
            ImGui::SameLine();
            const auto refined = insert_knot(*curve, current_u(*curve));
            ImGui::BeginDisabled(!refined || scene_.closed);
            if (ImGui::Button("Apply")) apply_insertion(*curve);
            ImGui::EndDisabled();
            ImGui::SameLine();
            if (ImGui::Button("Cancel")) insert_preview_ = false;
            if (!refined) ImGui::TextWrapped("Cannot insert here: %s.", refined.error().c_str());
            else if (scene_.closed) ImGui::TextWrapped("Preview only: open the curve to apply the insertion.");
            else ImGui::TextWrapped("Dashed: the new polygon, %d points. Same curve.",
                                    static_cast<int>(refined->control().size()));
        }

        ImGui::Spacing();
        ImGui::TextDisabled("Conversion to Bezier segments");
        if (scene_.points.size() > kMaxBezierSteps) {
            ImGui::TextWrapped("Shown for up to %d control points.", static_cast<int>(kMaxBezierSteps));
        } else {
            const int total = static_cast<int>(bezier_plan(*curve).size());
            bezier_step_ = std::clamp(bezier_step_, 0, total);
            if (ImGui::SliderInt("insertions", &bezier_step_, 0, total)) show_bezier_ = true;
            if (ImGui::Button("Back")) { bezier_step_ = std::max(0, bezier_step_ - 1); show_bezier_ = true; }
            ImGui::SameLine();
            if (ImGui::Button("Next")) { bezier_step_ = std::min(total, bezier_step_ + 1); show_bezier_ = true; }
            ImGui::SameLine();
            if (ImGui::Button("All")) { bezier_step_ = total; show_bezier_ = true; }
            ImGui::SameLine();
            if (ImGui::Button("Restart")) bezier_step_ = 0;
            if (bezier_step_ == total)
                ImGui::TextWrapped("Every knot has multiplicity %d: %d Bezier segments.", scene_.degree,
                                   static_cast<int>(Poly::from_bspline(*curve).piece_count()));
            else if (bezier_step_ > 0)
                ImGui::TextWrapped("Step %d of %d: inserted u = %.3f.", bezier_step_, total,
                                   bezier_plan(*curve)[std::size_t(bezier_step_ - 1)]);
        }
        if (locality_total_ > 0)
            ImGui::TextWrapped("Last drag changed %d of %d segments (at most p+1 = %d).", locality_changed_,
                               locality_total_, scene_.degree + 1);
    }

    void legacy_draw(Canvas& canvas) override {
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        EditorOptions opts;
        opts.min_points = 2;
        opts.closed = scene_.closed;
        const int was_active = editor_.active();
        const EditEvents ev = editor_.update(canvas, scene_.points, opts);
        if (ev.added >= 0 || ev.deleted >= 0) point_count_changed(ev.added >= 0 ? +1 : -1);
        const auto curve = build();
        if (editor_.active() >= 0 && was_active < 0 && curve) drag_base_ = Poly::from_bspline(*curve);
        if (editor_.active() < 0) drag_base_.reset();

        std::vector<glm::dvec2> polygon = scene_.points;
        if (scene_.closed && polygon.size() > 2) polygon.push_back(polygon.front());
        if (!curve) {
            canvas.dashed_polyline(polygon, th.polygon, 1.5f * s, 5.0f * s);
            draw_points(canvas);
            canvas.notice(degenerate_message(curve.error()));
            return;
        }
        const Poly poly = Poly::from_bspline(*curve);
        const double u = current_u(*curve);
        const std::size_t span = curve->knots().find_span(u);
        const auto pu = static_cast<std::size_t>(scene_.degree);

        if (show_hull_) {
            // On span i the curve stays in the hull of P_(i-p)..P_i.
            const std::vector<glm::dvec2> active(curve->control().begin() + static_cast<std::ptrdiff_t>(span - pu),
                                                 curve->control().begin() + static_cast<std::ptrdiff_t>(span + 1));
            const auto hull = convex_hull(active);
            canvas.filled_convex(hull, th.hull_fill);
            canvas.polyline(hull, th.hull_edge, 1.0f * s, true);
        }
        if (show_bezier_ && scene_.points.size() <= kMaxBezierSteps) draw_bezier_conversion(canvas, *curve);
        if (show_polygon_) canvas.dashed_polyline(polygon, th.polygon, 1.5f * s, 5.0f * s);

        const auto spans = sample_spans(canvas.view(), curve->knots(), curve->control(),
                                        [&poly](double x) { return poly.evaluate(x); });
        if (show_locality_ && drag_base_) draw_locality(canvas, *curve, poly, spans);
        if (show_segments_) {
            for (const auto& sp : spans)
                canvas.polyline(sp.points, th.series_color(static_cast<int>(sp.piece)), 3.0f * s);
        } else {
            draw_span_samples(canvas, spans, th.curve, 2.5f * s);
        }
        if (show_knots_ && point_radius(canvas) > 3.0f * s) {  // not where they would pave the curve
            const auto& t = curve->knots().values();
            for (std::size_t i = pu; i + pu < t.size(); ++i)
                if (i == pu || t[i] != t[i - 1]) canvas.point(poly.evaluate(t[i]), 3.0f * s, th.curve, th.background);
        }
        if (insert_preview_) {
            if (const auto refined = insert_knot(*curve, u)) {
                canvas.dashed_polyline(refined->control(), th.tangent, 2.0f * s, 4.0f * s);
                for (const auto& q : refined->control()) canvas.point(q, 3.5f * s, th.tangent, th.point_outline);
            }
        }
        if (show_construction_) {
            const auto tri = curve->de_boor_triangle(u);
            for (std::size_t k = 1; k < tri.levels.size(); ++k) {
                const ImU32 c = th.series_color(static_cast<int>(k) - 1);
                canvas.polyline(tri.levels[k], c, 1.5f * s);
                for (const auto& q : tri.levels[k]) canvas.point(q, 3.5f * s, c, th.point_outline);
            }
            draw_point_at_u(canvas, poly.evaluate(u), u);
        }
        draw_points(canvas);
        notice_.draw(canvas);
    }

    state::Json save_state() const override {
        state::Json j = state::curve_scene_fields<glm::dvec2>(state::CurveScene<glm::dvec2>{scene_});
        j["t"] = sweep_.t;
        if (bezier_step_ > 0) j["bezier_step"] = bezier_step_;
        return j;
    }

    std::string load_state(const state::Json& doc) override {
        auto parsed = state::parse_curve_scene<glm::dvec2>({"bspline", doc});
        if (!parsed) return parsed.error();
        const Scene scene = std::get<Scene>(parsed.value());
        if (auto err = check_demo_degree(scene, kMaxDemoDegree); !err.empty()) return err;
        if (scene.points.size() < 2) return "\"points\" must hold at least 2 points";
        if (auto err = check_custom_knots(scene); !err.empty()) return err;
        auto t = state::read_number(doc, "t", 0.3, 0.0, 1.0);
        if (!t) return t.error();
        auto step = state::read_int(doc, "bezier_step", 0, 0, 1 << 20);
        if (!step) return step.error();
        scene_ = scene;
        sweep_.t = t.value();
        bezier_step_ = step.value();
        insert_preview_ = false;
        return "";
    }

    OverlayList overlays() override {
        return {{"polygon", "Control polygon", 'p', &show_polygon_},
                {"knots", "Knot points C(tᵢ) on the curve", 'k', &show_knots_},
                {"segments", "Colour the segments", 's', &show_segments_},
                {"hull", "Convex hull of the active points", 'h', &show_hull_},
                {"construction", "de Boor construction at u", 'c', &show_construction_},
                {"locality", "Local control while dragging", 'l', &show_locality_},
                {"bezier", "Bezier segments (knot insertion)", 'e', &show_bezier_}};
    }

    std::vector<std::string> formulas() const override {
        return {R"(C(u) = \sum_{i=0}^{n-1} N_{i,p}(u)\,P_i)",
                R"(N_{i,p}(u) = \frac{u - t_i}{t_{i+p} - t_i}\,N_{i,p-1}(u) + \frac{t_{i+p+1} - u}{t_{i+p+1} - t_{i+1}}\,N_{i+1,p-1}(u))",
                R"(P_i^{[r]} = (1 - \alpha_{i,r})\,P_{i-1}^{[r-1]} + \alpha_{i,r}\,P_i^{[r-1]},\qquad \alpha_{i,r} = \frac{u - t_i}{t_{i+p+1-r} - t_i})",
                R"(p(t) = \frac{1}{6} \begin{bmatrix} t^3 & t^2 & t & 1 \end{bmatrix} \begin{bmatrix} -1 & 3 & -3 & 1 \\ 3 & -6 & 3 & 0 \\ -3 & 0 & 3 & 0 \\ 1 & 4 & 1 & 0 \end{bmatrix} \begin{bmatrix} P_0 \\ P_1 \\ P_2 \\ P_3 \end{bmatrix})"};
    }

    std::string explanation() const override {
        return "A B-spline of degree p mixes its control points with basis functions that live on a knot "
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
               "every knot until it has multiplicity p splits the curve into Bezier segments.";
    }

    std::vector<Preset> presets() const override {
        const state::Json seven = points_json(
            {{-3.5, -1.0}, {-2.5, 1.5}, {-0.8, 2.0}, {0.2, -0.5}, {1.5, -1.8}, {2.8, 0.2}, {3.5, 2.0}});
        const state::Json eight = points_json(
            {{-3.5, -1.0}, {-2.6, 1.6}, {-1.2, 2.0}, {-0.2, 0.2}, {0.4, -1.2}, {1.6, -1.8}, {2.8, 0.2}, {3.5, 2.0}});
        const state::Json hexagon = points_json({{2, 0}, {1, 1.8}, {-1, 1.8}, {-2, 0}, {-1, -1.8}, {1, -1.8}});
        return {
            {"Cubic, open uniform", {{"points", seven}, {"degree", 3}, {"knots", "open-uniform"}, {"t", 0.3}}},
            {"Cubic, uniform knots", {{"points", seven}, {"degree", 3}, {"knots", "uniform"}, {"t", 0.3}}},
            {"Quadratic", {{"points", seven}, {"degree", 2}, {"knots", "open-uniform"}, {"t", 0.3}}},
            {"Linear (the polygon)", {{"points", seven}, {"degree", 1}, {"knots", "open-uniform"}, {"t", 0.3}}},
            {"Double knot: C¹ at u = 0.5",
             {{"points", eight}, {"degree", 3}, {"knots", {0, 0, 0, 0, 0.25, 0.5, 0.5, 0.75, 1, 1, 1, 1}}, {"t", 0.5}}},
            {"Triple knot: a corner (C⁰)",
             {{"points", seven}, {"degree", 3}, {"knots", {0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1}}, {"t", 0.5}}},
            {"Non-uniform knots",
             {{"points", eight}, {"degree", 3}, {"knots", {0, 0, 0, 0, 0.1, 0.2, 0.3, 0.8, 1, 1, 1, 1}}, {"t", 0.3}}},
            {"Closed cubic", {{"points", hexagon}, {"degree", 3}, {"closed", true}, {"t", 0.2}}},
            {"Closed quintic", {{"points", hexagon}, {"degree", 5}, {"closed", true}, {"t", 0.2}}},
            {"Long curve (2000 points)",
             {{"points", points_json(long_curve(2000))}, {"degree", 3}, {"knots", "uniform"}, {"t", 0.5}}},
        };
    }

    std::optional<PiecewiseCurve<glm::dvec2>> inspected_curve() const override {
        if (scene_.points.size() > kMaxInspected) return std::nullopt;
        const auto curve = build();
        if (!curve) return std::nullopt;
        return piecewise_from(curve.value(), scene_.closed);
    }

    std::vector<glm::dvec2> legacy_handles() const override { return scene_.points; }

private:
    Result<Curve> build() const {
        if (scene_.closed) return Curve::closed(scene_.points, scene_.degree);
        auto kv = scene_knots(scene_);
        if (!kv) return make_error(kv.error());
        return Curve::create(scene_.points, std::move(kv).value());
    }

    double current_u(const Curve& c) const { return sweep_.u(c.domain_begin(), c.domain_end()); }

    std::string degenerate_message(const std::string& err) const {
        const std::size_t n = scene_.points.size();
        if (scene_.closed && n < 3)
            return "A closed curve needs at least 3 control points. Double-click to add one.";
        if (!scene_.closed && n < static_cast<std::size_t>(scene_.degree) + 1)
            return too_few_points_message(scene_.degree, n);
        return "These knots cannot make a curve: " + err + ".";
    }

    void point_count_changed(int) {
        insert_preview_ = false;
        knot_editor_.select(-1);
        notice_.show(refit_custom_knots(scene_, scene_.degree));
    }

    void set_degree(int p) {
        knot_editor_.select(-1);
        notice_.show(set_scene_degree(scene_, p, kMaxDemoDegree));
    }

    void set_knot_mode(KnotMode mode) {
        if (const std::string err = set_scene_knot_mode(scene_, mode); !err.empty()) {
            notice_.show(err);
            return;
        }
        knot_editor_.select(-1);
    }

    void set_custom_knots(std::vector<double> knots, const Curve&) {
        scene_.knot_mode = KnotMode::Custom;
        scene_.knots = std::move(knots);
    }

    void apply_insertion(const Curve& curve) {
        const auto refined = insert_knot(curve, current_u(curve));
        if (!refined) return;
        scene_.points = refined->control();
        scene_.knot_mode = KnotMode::Custom;
        scene_.knots = refined->knots().values();
        insert_preview_ = false;
        editor_.select(-1);
        notice_.show("One more control point, the same curve.");
    }

    // The knots to insert, in order, until every breakpoint of the domain
    // (its ends included) has multiplicity p.
    std::vector<double> bezier_plan(const Curve& curve) const {
        std::vector<double> breaks = curve.knots().interior_breakpoints();
        breaks.insert(breaks.begin(), curve.domain_begin());
        breaks.push_back(curve.domain_end());
        std::vector<double> plan;
        for (double b : breaks)
            for (int r = curve.knots().multiplicity(b); r < curve.degree(); ++r) plan.push_back(b);
        return plan;
    }

    void draw_bezier_conversion(Canvas& canvas, const Curve& curve) {
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        const auto plan = bezier_plan(curve);
        const auto step = static_cast<std::size_t>(std::clamp(bezier_step_, 0, static_cast<int>(plan.size())));
        if (step == plan.size()) {
            // The end: each span's p+1 points are its Bezier polygon.
            const auto pieces = to_bezier_segments(curve);
            for (std::size_t k = 0; k < pieces.size(); ++k) {
                const ImU32 c = th.series_color(static_cast<int>(k));
                canvas.polyline(pieces[k].curve.control(), c, 2.0f * s);
                for (const auto& q : pieces[k].curve.control()) canvas.point(q, 3.5f * s, c, th.point_outline);
            }
            return;
        }
        Curve refined = curve;
        for (std::size_t k = 0; k < step; ++k)
            if (auto next = insert_knot(refined, plan[k])) refined = std::move(next).value();
        canvas.polyline(refined.control(), th.series_color(1), 2.0f * s);
        for (const auto& q : refined.control()) canvas.point(q, 3.5f * s, th.series_color(1), th.point_outline);
    }

    void draw_locality(Canvas& canvas, const Curve& curve, const Poly& poly, const std::vector<SpanSamples>& spans) {
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        if (drag_base_->piece_count() != poly.piece_count() || drag_base_->breaks() != poly.breaks()) return;
        // How far each segment moved since the drag began.
        std::vector<double> change(poly.piece_count(), 0.0);
        double largest = 0.0;
        const double tiny = 1e-9 * (1.0 + glm::length(curve.control_bounds().max - curve.control_bounds().min));
        int changed = 0;
        for (std::size_t k = 0; k < change.size(); ++k) {
            const double b0 = poly.breaks()[k], b1 = poly.breaks()[k + 1];
            for (int j = 0; j <= 6; ++j) {
                const double x = b0 + (b1 - b0) * j / 6.0;
                change[k] = std::max(change[k], glm::length(poly.evaluate(x) - drag_base_->evaluate(x)));
            }
            largest = std::max(largest, change[k]);
            if (change[k] > tiny) ++changed;
        }
        locality_changed_ = changed;
        locality_total_ = static_cast<int>(change.size());
        for (const auto& sp : spans) {
            std::vector<glm::dvec2> before;
            for (std::size_t j = 0; j < sp.points.size(); ++j) {
                const double b0 = poly.breaks()[sp.piece], b1 = poly.breaks()[sp.piece + 1];
                before.push_back(drag_base_->evaluate(b0 + (b1 - b0) * double(j) / double(sp.points.size() - 1)));
            }
            canvas.dashed_polyline(before, th.muted_text, 1.0f * s, 4.0f * s);
            if (change[sp.piece] <= tiny) continue;
            const int alpha = 70 + static_cast<int>(150.0 * change[sp.piece] / largest);
            const ImU32 c = (th.marker & ~IM_COL32_A_MASK) | (static_cast<ImU32>(alpha) << IM_COL32_A_SHIFT);
            canvas.polyline(sp.points, c, 9.0f * s);
        }
        if (editor_.active() >= 0) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%d of %d segments changed", changed, locality_total_);
            canvas.label(scene_.points[std::size_t(editor_.active())], buf, th.marker, {14, 28});
        }
    }

    // The handle size, smaller where the points crowd on screen (long curves).
    float point_radius(const Canvas& canvas) const {
        double len = 0;
        for (std::size_t i = 1; i < scene_.points.size(); ++i) len += glm::length(scene_.points[i] - scene_.points[i - 1]);
        const double spacing = len * canvas.view().pixels_per_unit() / double(std::max<std::size_t>(1, scene_.points.size() - 1));
        return std::clamp(static_cast<float>(0.3 * spacing), 1.0f * canvas.ui_scale(), canvas.handle_radius());
    }

    void draw_points(Canvas& canvas) {
        const Theme& th = canvas.theme();
        const glm::dvec2 v0 = canvas.view().viewport_origin(), v1 = v0 + canvas.view().viewport_size();
        const bool labels = scene_.points.size() <= 60;
        const auto names = labels ? point_names(canvas.view(), scene_.points) : std::vector<std::string>{};
        const float radius = point_radius(canvas);
        const bool crowded = radius < 2.5f * canvas.ui_scale();
        for (std::size_t i = 0; i < scene_.points.size(); ++i) {
            const glm::dvec2 sp = canvas.view().to_screen(scene_.points[i]);
            if (sp.x < v0.x - 20 || sp.x > v1.x + 20 || sp.y < v0.y - 20 || sp.y > v1.y + 20) continue;
            const int idx = static_cast<int>(i);
            const bool hot = idx == editor_.hovered() || idx == editor_.active();
            if (crowded && !hot) continue;  // zoom in to see them; they stay pickable
            const float r = (hot ? 1.35f : 1.0f) * radius;
            const ImU32 fill = idx == editor_.active() ? th.point_active : hot ? th.point_hover : th.point;
            canvas.point(scene_.points[i], r, fill, th.point_outline);
            if (labels && !names[i].empty()) point_label(canvas, scene_.points[i], names[i], th.text, r);
        }
    }

    Scene scene_;
    ParameterSweep sweep_{0.3};  // position in the domain, 0..1
    int bezier_step_ = 0;
    bool insert_preview_ = false;
    bool show_polygon_ = true;
    bool show_knots_ = true;
    bool show_segments_ = false;
    bool show_hull_ = false;
    bool show_construction_ = true;
    bool show_locality_ = true;
    bool show_bezier_ = false;
    std::optional<Poly> drag_base_;
    int locality_changed_ = 0;
    int locality_total_ = 0;
    TimedNotice notice_;
    PointEditor editor_;
    KnotEditor knot_editor_;
};

}  // namespace

SPLINELAB_REGISTER_LEGACY_DEMO(60, "bspline", "B-splines",
                        "Knots, the Cox-de Boor basis, de Boor's construction, local control and knot insertion",
                        BSplineDemo);

}  // namespace splinelab::ui
