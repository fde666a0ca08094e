// Forward differencing: a cubic Bezier segment drawn with three additions per
// point, stepped one point at a time beside direct evaluation, with the
// rounding error that the additions accumulate (in double or in float).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <tuple>

#include <imgui.h>

#include "exercise/scene_support.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "math/bezier.hpp"
#include "math/forward_difference.hpp"
#include "state/scenes/forward_differencing.hpp"
#include "ui/scene_description.hpp"
#include "ui/function_plot.hpp"
#include "ui/handles.hpp"
#include "ui/scene_demo.hpp"
#include "ui/tessellate.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

using Cubic = CubicPowerBasis<glm::dvec2>;
using ControlPolygon = std::array<glm::dvec2, 4>;

using Doc = state::ForwardDifferencingScene;
constexpr int kMaxSteps = state::limits::kMaxForwardSteps;

enum Overlay : std::size_t { polygon, exact, differences, error_vector };

using Sample = ForwardDifferenceSample;
// The walk the document determines, or (no samples) why there is none.
struct Walk : ForwardDifferenceWalk {
    Error error;
};
using WalkInput = std::tuple<ControlPolygon, int, Precision>;

Walk compute_walk(const WalkInput& input) {
    const auto& [control, steps, precision] = input;
    auto w = record_forward_difference_walk(Cubic::from_bezier(control), std::size_t(steps), precision);
    return w ? Walk{std::move(w).value(), {}} : Walk{{}, w.failure()};
}

// A power of ten that brings `length` to about `target` (for magnified error vectors).
double magnification(double length, double target) {
    if (!(length > 0.0) || !std::isfinite(length)) return 1.0;
    return std::pow(10.0, std::max(0.0, std::round(std::log10(target / length))));
}

class ForwardDifferencingDemo final : public SceneDemo<Doc> {
public:
    ForwardDifferencingDemo() {
        doc_.points = {glm::dvec2{-3.0, -1.5}, glm::dvec2{-2.0, 1.5}, glm::dvec2{1.0, 2.0}, glm::dvec2{3.0, -1.0}};
        add_control({"steps", N_("Steps N"), ControlKind::integer, 1, kMaxSteps, 1, {}, N_("The number of steps, h = 1/N.")},
                    [this] { return double(doc_.steps); }, [this](double v) { set_steps(int(std::lround(v))); });
        bind({"precision", N_("Additions in"), ControlKind::choice, 0, 1, 0, {N_("double"), N_("float (single)")},
              N_("The floating-point type the walk adds in.")},
             doc_.precision);
        const auto running = [this] { return doc_.step < doc_.steps; };
        add_button("step", N_("Step"), N_("One more point: three additions."), 'n', running,
                   [this] { doc_.step = std::min(doc_.step + 1, doc_.steps); });
        bind({"play", N_("Play"), ControlKind::checkbox, 0, 1, 0, {}, N_("Walks to the end in about four seconds."), 'a'},
             playing_)
            .enabled = running;
        add_button("run_to_end", N_("Run to end"), N_("Every step at once."), 0, running,
                   [this] { doc_.step = doc_.steps; });
        add_button("restart", N_("Restart"), N_("Back to p₀, paused."), 'r', {}, [this] {
            doc_.step = 0;
            playing_ = false;
        });
    }

    void advance(double dt) override {
        if (!playing_) return;
        // The whole walk takes about four seconds whatever N is.
        play_carry_ += dt * std::max(1.0, double(doc_.steps) / 4.0);
        const int whole = static_cast<int>(play_carry_);
        play_carry_ -= whole;
        doc_.step = std::min(doc_.steps, doc_.step + whole);
        if (doc_.step >= doc_.steps) playing_ = false;
    }

    // [SECTION] panel

    void panel(Canvas& canvas, const Overlays&) override {
        ImGui::Text("h = 1/N = %.6g", 1.0 / double(doc_.steps));
        const std::string step = i18n::format(i18n::tr("Step k = {step} of {count},  t = k·h = {t}"),
                                              {{"step", doc_.step}, {"count", doc_.steps}, {"t", format_cell(t(), "%.4f")}});
        fitting_text(step);
        hint_text(i18n::tr("Dot: pₖ by additions; ring: p(tₖ) evaluated directly."));
        const Walk& w = walk();
        if (w.samples.empty()) return;
        const Sample& s = w.samples[std::size_t(doc_.step)];
        const auto line = [](const char* text, double value) {
            return i18n::format(text, {{"error", format_cell(value, "%.3e")}});
        };
        fitting_text(line(i18n::tr("Error |pₖ − p(tₖ)| = {error}"), s.error));
        double so_far = 0.0;
        for (int k = 0; k <= doc_.step; ++k) so_far = std::max(so_far, w.samples[std::size_t(k)].error);
        // TRANSLATORS: the spaces line the two values up under each other in the panel.
        fitting_text(line(i18n::tr("Largest so far   {error}"), so_far));
        fitting_text(line(i18n::tr("Whole walk        {error}"), w.max_error));
        const bool in_float = doc_.precision == Precision::Float;
        if (in_float)
            fitting_text(line(i18n::tr("Horner in float: at most {error}"), w.max_horner_error), true);

        PlotSpec spec;
        spec.title = i18n::tr("Error vs step (whole walk; line = step k)");
        spec.function_count = in_float ? 2 : 1;
        spec.marker = t();
        spec.show_marker_values = false;
        spec.y_max = std::max({w.max_error, w.max_horner_error, 1e-300}) * 1.1;
        spec.samples = std::min(doc_.steps, 240);
        const int steps = doc_.steps;
        function_plot(
            spec,
            [&w, steps](int f, double x) {
                const auto k = static_cast<std::size_t>(std::clamp(std::lround(x * steps), 0L, long(steps)));
                return f == 0 ? w.samples[k].error : w.samples[k].horner_error;
            },
            canvas.theme(), canvas.ui_scale(), 110.0f * canvas.ui_scale());
        fitting_text_colored(canvas.theme().series_color(0), i18n::tr("forward differences"));
        if (in_float) {
            const char* horner = i18n::tr("Horner (float)");
            same_line_if_fits(ImGui::CalcTextSize(horner).x);
            fitting_text_colored(canvas.theme().series_color(1), horner);
        }
    }

    std::vector<ResultTable> tables() const override {
        const Walk& w = walk();
        if (w.samples.empty()) return {};
        const Sample& s = w.samples[std::size_t(doc_.step)];
        const glm::dvec2 casteljau =
            BezierCurve<glm::dvec2>::from_points({doc_.points.begin(), doc_.points.end()})->evaluate(t());
        ResultTable table{"differences", i18n::tr("The walk at step k"), {"", "x", "y"}, {}};
        const std::pair<const char*, glm::dvec2> rows[] = {
            {i18n::tr("pₖ walked"), s.point}, {"Δpₖ", s.d1},   {"Δ²pₖ", s.d2}, {"Δ³p", s.d3},
            {i18n::tr("Horner"), s.direct},   {i18n::tr("Casteljau"), casteljau}};
        for (const auto& [name, v] : rows) table.rows.push_back({name, format_cell(v.x, "%.6g"), format_cell(v.y, "%.6g")});
        return {table};
    }

    // [SECTION] canvas

    void draw(Canvas& canvas, const Overlays& ov) override {
        std::vector<glm::dvec2> pts(doc_.points.begin(), doc_.points.end());
        editor_.update(canvas, pts, EditorOptions::drag_only());
        std::copy(pts.begin(), pts.end(), doc_.points.begin());

        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        const Walk& w = walk();
        if (ov[polygon]) canvas.control_polygon(pts, false, 1.5f);
        if (w.samples.empty()) {
            canvas.notice(i18n::error_text(w.error));
            draw_handles(canvas, pts, editor_);
            return;
        }
        const Cubic cubic = Cubic::from_bezier(doc_.points);
        if (ov[exact])
            canvas.polyline(sample_curve([&](double u) { return cubic.evaluate(u); }, 0.0, 1.0,
                                         samples_for_polygon(canvas.view(), pts)),
                            th.hull_edge, 5.0f * s);

        // The points computed so far, joined as a rasteriser would join them.
        const std::size_t k = std::size_t(doc_.step);
        std::vector<glm::dvec2> walked;
        walked.reserve(k + 1);
        for (std::size_t i = 0; i <= k; ++i) walked.push_back(w.samples[i].point);
        canvas.polyline(walked, th.curve, 2.0f * s);
        if (doc_.steps <= 200)
            for (const auto& p : walked) canvas.point(p, 3.0f * s, th.series_color(0), th.point_outline);

        const Sample& cur = w.samples[k];
        if (ov[differences] && doc_.step < doc_.steps) {
            // The next chord is Δp; the one after it is Δp + Δ²p; their
            // difference grows by Δ³p every step.
            const glm::dvec2 a = cur.point, b = a + cur.d1, c = b + cur.d1 + cur.d2;
            canvas.dashed_polyline({b, b + cur.d1}, th.polygon, 1.5f * s, 4.0f * s);
            canvas.arrow(b, c, th.series_color(2), 2.0f * s);
            canvas.arrow(a, b, th.series_color(1), 2.5f * s);
            canvas.arrow(b + cur.d1, c, th.series_color(3), 2.5f * s);
            canvas.label(0.5 * (a + b), "Δp", th.series_color(1), {8, 8});
            canvas.label(c, "Δ²p", th.series_color(3), {8, -8});
            canvas.label(0.5 * (b + c), "Δpₖ₊₁", th.series_color(2), {8, 8});
        }
        if (ov[error_vector] && cur.error > 0.0) {
            const double m = magnification(cur.error * canvas.view().pixels_per_unit(), 40.0 * double(s));
            const glm::dvec2 tip = cur.direct + m * (cur.point - cur.direct);
            canvas.arrow(cur.direct, tip, th.marker, 2.0f * s);
            char factor[32];
            std::snprintf(factor, sizeof factor, "%.0e", m);
            // TRANSLATORS: the label of the error vector drawn {factor} times (×1e+06) longer than it is.
            const std::string text = i18n::format(i18n::tr("error ×{factor}"), {{"factor", factor}});
            // Keep the label inside the canvas when the tip is near its right edge.
            const double right = canvas.view().viewport_origin().x + canvas.view().viewport_size().x;
            const bool flip = double(canvas.screen(tip).x) > right - 120.0 * double(s);
            canvas.label(tip, text, th.marker, {flip ? -110.0 : 8.0, -8.0});
        }
        canvas.point(cur.direct, 7.0f * s, th.tangent, th.point_outline);
        canvas.point(cur.point, 4.5f * s, th.marker, th.point_outline);
        canvas.label(cur.point, "p" + subscript(std::size_t(doc_.step)), th.marker, {-30, -26});
        draw_handles(canvas, pts, editor_);

        if (std::all_of(pts.begin(), pts.end(), [&](const glm::dvec2& p) { return p == pts[0]; }))
            canvas.notice(i18n::tr("All four control points are in the same place, so the curve is a single point "
                                   "and every difference is zero. Drag one away."));
    }

    std::vector<glm::dvec2> handles(const Overlays&) const override { return {doc_.points.begin(), doc_.points.end()}; }

private:
    // [SECTION] state

    Result<Doc> read(const state::Json& fields) const override { return state::read_forward_differencing(fields); }
    state::Json write(const Doc& d) const override { return state::write_forward_differencing(d); }

    void loaded() override { playing_ = false; }

    double t() const { return double(doc_.step) / double(doc_.steps); }
    const Walk& walk() const { return walk_.get({doc_.points, doc_.steps, doc_.precision}, compute_walk); }

    void set_steps(int n) {
        // Keep the same t, as near as the new step size allows.
        const double at = t();
        doc_.steps = std::clamp(n, 1, kMaxSteps);
        doc_.step = static_cast<int>(std::lround(at * doc_.steps));
    }

    double play_carry_ = 0.0;
    mutable Cached<WalkInput, Walk> walk_;  // a cache of what the document determines
};

DemoDescriptor describe() {
    const state::Json arch = {{-3, -1.5}, {-2, 1.5}, {1, 2}, {3, -1}};
    return {"forward-differencing",
            N_("Forward differencing"),
            N_("Drawing a cubic with three additions per point, and the rounding error that builds up"),
            110,
            N_("Evaluating a cubic p(t) = a t³ + b t² + c t + d at t = 0, h, 2h, … by Horner's rule costs three "
            "multiplications and three additions per coordinate and point. Forward differencing needs only "
            "the additions. The difference Δp(t) = p(t+h) − p(t) of a cubic is a quadratic, its difference "
            "Δ²p is linear, and Δ³p = 6 a h³ is constant. So after the start values\n"
            "  Δp₀ = a h³ + b h² + c h,  Δ²p₀ = 6 a h³ + 2 b h²,  Δ³p = 6 a h³\n"
            "every step is three vector additions:\n"
            "  pₖ₊₁ = pₖ + Δpₖ,  Δpₖ₊₁ = Δpₖ + Δ²pₖ,  Δ²pₖ₊₁ = Δ²pₖ + Δ³p.\n\n"
            "The price is accuracy: each addition rounds, and the rounding errors are never corrected. An "
            "error in Δ²p reaches p through every later step, so the drift grows with the number of steps "
            "(up to about k³/6 times the error in Δ³p). In double precision it stays invisible; switch to "
            "float and raise N to watch the walked points leave the exact curve, while direct evaluation "
            "in float stays at the level of one rounding."),
            {R"(\Delta p_0 = a h^3 + b h^2 + c h,\quad \Delta^2 p_0 = 6 a h^3 + 2 b h^2,\quad \Delta^3 p = 6 a h^3)",
             R"(p_{k+1} = p_k + \Delta p_k,\quad \Delta p_{k+1} = \Delta p_k + \Delta^2 p_k,\quad )"
             R"(\Delta^2 p_{k+1} = \Delta^2 p_k + \Delta^3 p)"},
            {{N_("Four steps"), {{"points", arch}, {"steps", 4}, {"precision", "double"}, {"t", 0.0}}},
             {N_("Twenty steps, half way"), {{"points", arch}, {"steps", 20}, {"precision", "double"}, {"t", 0.5}}},
             {N_("Float drift, 10000 steps"), {{"points", arch}, {"steps", 10000}, {"precision", "float"}, {"t", 1.0}}},
             {N_("Double, 10000 steps"), {{"points", arch}, {"steps", 10000}, {"precision", "double"}, {"t", 1.0}}},
             {N_("Loop"), {{"points", {{-2, 0}, {3, 2.5}, {-3, 2.5}, {2, 0}}}, {"steps", 12}, {"t", 0.0}}}},
            {{"polygon", N_("Control polygon"), 'p', true},
             {"exact", N_("Exact curve (direct evaluation)"), 'e', true},
             {"differences", N_("Next differences Δp, Δ²p"), 'v', true},
             {"error", N_("Error vector, magnified"), 'x', true}}};
}

}  // namespace

SPLINELAB_REGISTER_DEMO(ForwardDifferencingDemo, describe);
SPLINELAB_USE_EXERCISE_SUPPORT(forward_differencing_scene_support);

// Its scene in words (core/ui/demos/forward_differencing_description.cpp), linked with this demo only.
const DescriberRegistration kDescriber{"forward-differencing", describe_forward_differencing};

}  // namespace splinelab::ui
