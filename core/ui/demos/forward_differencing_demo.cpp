// Forward differencing: a cubic Bezier segment drawn with three additions per
// point, stepped one point at a time beside direct evaluation, with the
// rounding error that the additions accumulate (in double or in float).
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "math/bezier.hpp"
#include "math/forward_difference.hpp"
#include "state/curve_scene.hpp"
#include "ui/legacy_demo.hpp"
#include "ui/function_plot.hpp"
#include "ui/point_editor.hpp"
#include "ui/tessellate.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

using Cubic = CubicPowerBasis<glm::dvec2>;
using Curve = BezierCurve<glm::dvec2>;

constexpr int kMaxSteps = 10000;
const std::vector<std::pair<const char*, Precision>> kPrecisions = {{"double", Precision::Double},
                                                                     {"float", Precision::Float}};

// One recorded step of the walk.
struct Sample {
    glm::dvec2 point;          // p_k by forward differences
    glm::dvec2 d1, d2, d3;     // the differences the next step adds
    glm::dvec2 direct;         // p(t_k) by Horner in double: the reference
    double error;              // |p_k - p(t_k)|
    double horner_error;       // |Horner in the walk's precision - p(t_k)|
};

// The whole walk for one input, recomputed only when the input changes.
struct Walk {
    std::array<glm::dvec2, 4> control{};
    int steps = 0;
    Precision precision = Precision::Double;
    std::vector<Sample> samples;
    std::string error;  // why there is no walk
    double max_error = 0.0, max_horner_error = 0.0;

    bool computed_for(const std::array<glm::dvec2, 4>& c, int n, Precision p) const {
        return steps > 0 && control == c && steps == n && precision == p;
    }
};

Walk compute_walk(const std::array<glm::dvec2, 4>& control, int steps, Precision precision) {
    Walk w;
    w.control = control;
    w.steps = steps;
    w.precision = precision;
    const Cubic cubic = Cubic::from_bezier(control);
    auto created = PrecisionForwardDifferencer::create(cubic, std::size_t(steps), precision);
    if (!created) {
        w.error = created.error();
        return w;
    }
    PrecisionForwardDifferencer fd = std::move(created).value();
    w.samples.reserve(std::size_t(steps) + 1);
    for (;;) {
        Sample s;
        s.point = fd.point();
        s.d1 = fd.first_difference();
        s.d2 = fd.second_difference();
        s.d3 = fd.third_difference();
        s.direct = cubic.evaluate(fd.t());
        s.error = glm::length(s.point - s.direct);
        s.horner_error = glm::length(evaluate_horner(cubic, fd.t(), precision) - s.direct);
        w.max_error = std::max(w.max_error, s.error);
        w.max_horner_error = std::max(w.max_horner_error, s.horner_error);
        w.samples.push_back(s);
        if (fd.done()) break;
        fd.step();
    }
    return w;
}

// A power of ten that brings `length` to about `target` (for magnified error vectors).
double magnification(double length, double target) {
    if (!(length > 0.0) || !std::isfinite(length)) return 1.0;
    return std::pow(10.0, std::max(0.0, std::round(std::log10(target / length))));
}

class ForwardDifferencingDemo final : public LegacyDemo {
public:
    ForwardDifferencingDemo() {
        points_ = {glm::dvec2{-3.0, -1.5}, glm::dvec2{-2.0, 1.5}, glm::dvec2{1.0, 2.0}, glm::dvec2{3.0, -1.0}};
    }

    void advance(double dt) override {
        if (!playing_) return;
        // The whole walk takes about four seconds whatever N is.
        play_carry_ += dt * std::max(1.0, double(steps_) / 4.0);
        const int whole = static_cast<int>(play_carry_);
        play_carry_ -= whole;
        step_ = std::min(steps_, step_ + whole);
        if (step_ >= steps_) playing_ = false;
    }

    // [SECTION] panel

    void legacy_controls(Canvas& canvas) override {
        int n = steps_;
        if (ImGui::SliderInt("Steps N", &n, 1, kMaxSteps, "%d", ImGuiSliderFlags_Logarithmic)) set_steps(n);
        ImGui::Text("h = 1/N = %.6g", 1.0 / double(steps_));
        int p = precision_ == Precision::Float ? 1 : 0;
        ImGui::TextUnformatted("Additions in");
        ImGui::SameLine();
        if (ImGui::RadioButton("double", &p, 0)) precision_ = Precision::Double;
        same_line_if_fits("float (single)", ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x);
        if (ImGui::RadioButton("float (single)", &p, 1)) precision_ = Precision::Float;

        ImGui::BeginDisabled(step_ >= steps_);
        if (ImGui::Button("Step [n]")) step_once();
        same_line_if_fits("Pause [a]");
        if (ImGui::Button(playing_ ? "Pause [a]" : "Play [a]")) playing_ = !playing_;
        same_line_if_fits("Run to end");
        if (ImGui::Button("Run to end")) step_ = steps_;
        ImGui::EndDisabled();
        same_line_if_fits("Restart [r]");
        if (ImGui::Button("Restart [r]")) restart();
        ImGui::Text("Step k = %d of %d,  t = k·h = %.4f", step_, steps_, double(step_) / double(steps_));
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
        ImGui::TextWrapped("Dot: pₖ by additions; ring: p(tₖ) evaluated directly.");
        ImGui::PopStyleColor();
        // After the widgets, so the walk matches any N or precision just chosen.
        const Walk& w = walk();
        if (w.samples.empty()) return;

        const Sample& s = w.samples[std::size_t(step_)];
        const glm::dvec2 casteljau = Curve::from_points({points_.begin(), points_.end()})->evaluate(
            double(step_) / double(steps_));
        if (ImGui::BeginTable("##differences", 3, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchProp)) {
            ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthStretch, 0.9f);
            ImGui::TableSetupColumn("x", ImGuiTableColumnFlags_WidthStretch, 1.0f);
            ImGui::TableSetupColumn("y", ImGuiTableColumnFlags_WidthStretch, 1.0f);
            ImGui::TableHeadersRow();
            const auto row = [](const char* name, glm::dvec2 v) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(name);
                ImGui::TableNextColumn();
                ImGui::Text("%.6g", v.x);
                ImGui::TableNextColumn();
                ImGui::Text("%.6g", v.y);
            };
            row("pₖ walked", s.point);
            row("Δpₖ", s.d1);
            row("Δ²pₖ", s.d2);
            row("Δ³p", s.d3);
            row("Horner", s.direct);
            row("Casteljau", casteljau);
            ImGui::EndTable();
        }
        ImGui::Text("Error |pₖ − p(tₖ)| = %.3e", s.error);
        double so_far = 0.0;
        for (int k = 0; k <= step_; ++k) so_far = std::max(so_far, w.samples[std::size_t(k)].error);
        ImGui::Text("Largest so far   %.3e", so_far);
        ImGui::Text("Whole walk        %.3e", w.max_error);
        if (precision_ == Precision::Float)
            ImGui::TextDisabled("Horner in float: at most %.3e", w.max_horner_error);

        PlotSpec spec;
        spec.title = "Error vs step (whole walk; line = step k)";
        spec.function_count = precision_ == Precision::Float ? 2 : 1;
        spec.marker = double(step_) / double(steps_);
        spec.show_marker_values = false;
        spec.y_max = std::max({w.max_error, w.max_horner_error, 1e-300}) * 1.1;
        spec.samples = std::min(steps_, 240);
        const int steps = steps_;
        function_plot(
            spec,
            [&w, steps](int f, double x) {
                const auto k = static_cast<std::size_t>(std::clamp(std::lround(x * steps), 0L, long(steps)));
                return f == 0 ? w.samples[k].error : w.samples[k].horner_error;
            },
            canvas.theme(), canvas.ui_scale(), 110.0f * canvas.ui_scale());
        ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(canvas.theme().series_color(0)), "forward differences");
        if (precision_ == Precision::Float) {
            ImGui::SameLine();
            ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(canvas.theme().series_color(1)), "Horner (float)");
        }
    }

    // [SECTION] canvas

    void legacy_draw(Canvas& canvas) override {
        handle_step_shortcut();
        EditorOptions opts;
        opts.allow_add = false;
        opts.allow_delete = false;
        std::vector<glm::dvec2> pts(points_.begin(), points_.end());
        editor_.update(canvas, pts, opts);
        std::copy(pts.begin(), pts.end(), points_.begin());

        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        const Walk& w = walk();
        if (show_polygon_) canvas.dashed_polyline(pts, th.polygon, 1.5f * s, 5.0f * s);
        if (w.samples.empty()) {
            canvas.notice(w.error);
            draw_control_points(canvas);
            return;
        }
        const Cubic cubic = Cubic::from_bezier(points_);
        if (show_exact_)
            canvas.polyline(sample_curve([&](double t) { return cubic.evaluate(t); }, 0.0, 1.0,
                                         samples_for_polygon(canvas.view(), pts)),
                            th.hull_edge, 5.0f * s);

        // The points computed so far, joined as a rasteriser would join them.
        const std::size_t k = std::size_t(step_);
        std::vector<glm::dvec2> walked;
        walked.reserve(k + 1);
        for (std::size_t i = 0; i <= k; ++i) walked.push_back(w.samples[i].point);
        canvas.polyline(walked, th.curve, 2.0f * s);
        if (steps_ <= 200)
            for (const auto& p : walked) canvas.point(p, 3.0f * s, th.series_color(0), th.point_outline);

        const Sample& cur = w.samples[k];
        if (show_differences_ && step_ < steps_) {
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
        if (show_error_ && cur.error > 0.0) {
            const double px = canvas.view().pixels_per_unit();
            const double m = magnification(cur.error * px, 40.0 * double(s));
            const glm::dvec2 tip = cur.direct + m * (cur.point - cur.direct);
            canvas.arrow(cur.direct, tip, th.marker, 2.0f * s);
            char buf[48];
            std::snprintf(buf, sizeof buf, "error ×%.0e", m);
            // Keep the label inside the canvas when the tip is near its right edge.
            const double right = canvas.view().viewport_origin().x + canvas.view().viewport_size().x;
            const bool flip = double(canvas.screen(tip).x) > right - 120.0 * double(s);
            canvas.label(tip, buf, th.marker, {flip ? -110.0 : 8.0, -8.0});
        }
        canvas.point(cur.direct, 7.0f * s, th.tangent, th.point_outline);
        canvas.point(cur.point, 4.5f * s, th.marker, th.point_outline);
        canvas.label(cur.point, "p" + subscript(step_), th.marker, {-30, -26});
        draw_control_points(canvas);

        if (all_coincide())
            canvas.notice("All four control points are in the same place, so the curve is a single point "
                          "and every difference is zero. Drag one away.");
    }

    void draw_control_points(Canvas& canvas) {
        const Theme& th = canvas.theme();
        for (std::size_t i = 0; i < points_.size(); ++i) {
            const int idx = static_cast<int>(i);
            const bool hot = idx == editor_.hovered() || idx == editor_.active();
            const ImU32 fill = idx == editor_.active() ? th.point_active : hot ? th.point_hover : th.point;
            canvas.point(points_[i], canvas.handle_radius() * (hot ? 1.35f : 1.0f), fill, th.point_outline);
            canvas.label(points_[i], "P" + std::to_string(i), th.text);
        }
    }

    // [SECTION] state

    state::Json save_state() const override {
        return {{"points", state::write_points(std::vector<glm::dvec2>(points_.begin(), points_.end()))},
                {"steps", steps_},
                {"precision", state::choice_name(precision_, kPrecisions)},
                {"t", double(step_) / double(steps_)}};
    }

    std::string load_state(const state::Json& doc) override {
        std::vector<std::string> fields = {"points", "steps", "precision"};
        fields.insert(fields.end(), state::kCommonFields.begin(), state::kCommonFields.end());
        if (auto known = state::check_known_fields(doc, fields); !known) return known.error();
        auto points = state::read_points<glm::dvec2>(doc, "points");
        if (!points) return points.error();
        if (points->size() != 4)
            return "\"points\" must hold exactly 4 control points (one cubic segment), got " +
                   std::to_string(points->size());
        auto steps = state::read_int(doc, "steps", 10, 1, kMaxSteps);
        if (!steps) return steps.error();
        auto precision = state::read_choice(doc, "precision", Precision::Double, kPrecisions);
        if (!precision) return precision.error();
        auto t = state::read_number(doc, "t", 0.0, 0.0, 1.0);
        if (!t) return t.error();
        std::array<glm::dvec2, 4> control{};
        std::copy(points->begin(), points->end(), control.begin());
        if (auto fd = PrecisionForwardDifferencer::create(Cubic::from_bezier(control), std::size_t(steps.value()),
                                                          precision.value());
            !fd)
            return fd.error();
        points_ = control;
        steps_ = steps.value();
        precision_ = precision.value();
        step_ = static_cast<int>(std::lround(t.value() * steps_));
        playing_ = false;
        return "";
    }

    OverlayList overlays() override {
        return {{"polygon", "Control polygon", 'p', &show_polygon_},
                {"exact", "Exact curve (direct evaluation)", 'e', &show_exact_},
                {"differences", "Next differences Δp, Δ²p", 'v', &show_differences_},
                {"error", "Error vector, magnified", 'x', &show_error_}};
    }

    std::string explanation() const override {
        return "Evaluating a cubic p(t) = a t³ + b t² + c t + d at t = 0, h, 2h, … by Horner's rule costs three "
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
               "in float stays at the level of one rounding.";
    }

    std::vector<std::string> formulas() const override {
        return {R"(\Delta p_0 = a h^3 + b h^2 + c h,\quad \Delta^2 p_0 = 6 a h^3 + 2 b h^2,\quad \Delta^3 p = 6 a h^3)",
                R"(p_{k+1} = p_k + \Delta p_k,\quad \Delta p_{k+1} = \Delta p_k + \Delta^2 p_k,\quad )"
                R"(\Delta^2 p_{k+1} = \Delta^2 p_k + \Delta^3 p)"};
    }

    std::vector<Preset> presets() const override {
        const state::Json arch = {{-3, -1.5}, {-2, 1.5}, {1, 2}, {3, -1}};
        return {{"Four steps", {{"points", arch}, {"steps", 4}, {"precision", "double"}, {"t", 0.0}}},
                {"Twenty steps, half way", {{"points", arch}, {"steps", 20}, {"precision", "double"}, {"t", 0.5}}},
                {"Float drift, 10000 steps",
                 {{"points", arch}, {"steps", 10000}, {"precision", "float"}, {"t", 1.0}}},
                {"Double, 10000 steps", {{"points", arch}, {"steps", 10000}, {"precision", "double"}, {"t", 1.0}}},
                {"Loop", {{"points", {{-2, 0}, {3, 2.5}, {-3, 2.5}, {2, 0}}}, {"steps", 12}, {"t", 0.0}}}};
    }

    std::vector<glm::dvec2> legacy_handles() const override { return {points_.begin(), points_.end()}; }

private:
    const Walk& walk() {
        if (!walk_.computed_for(points_, steps_, precision_)) walk_ = compute_walk(points_, steps_, precision_);
        step_ = std::clamp(step_, 0, steps_);
        return walk_;
    }

    void set_steps(int n) {
        // Keep the same t, as near as the new step size allows.
        const double t = double(step_) / double(steps_);
        steps_ = std::clamp(n, 1, kMaxSteps);
        step_ = static_cast<int>(std::lround(t * steps_));
    }

    void step_once() {
        if (step_ < steps_) ++step_;
    }

    void restart() {
        step_ = 0;
        playing_ = false;
    }

    // n: next step, a: play/pause, r: restart.
    void handle_step_shortcut() {
        const ImGuiIO& io = ImGui::GetIO();
        if (io.WantTextInput || io.KeyCtrl || io.KeyAlt || io.KeySuper) return;
        for (int i = 0; i < io.InputQueueCharacters.Size; ++i) {
            const auto c = static_cast<char>(std::tolower(static_cast<int>(io.InputQueueCharacters[i])));
            if (c == 'n') step_once();
            if (c == 'a') playing_ = step_ < steps_ && !playing_;
            if (c == 'r') restart();
        }
    }

    bool all_coincide() const {
        return std::all_of(points_.begin(), points_.end(), [&](const glm::dvec2& p) { return p == points_[0]; });
    }

    static std::string subscript(int k) {
        static const char* digits[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
        std::string out;
        for (char c : std::to_string(k)) out += digits[c - '0'];
        return out;
    }

    std::array<glm::dvec2, 4> points_{};
    int steps_ = 10;
    int step_ = 0;
    Precision precision_ = Precision::Double;
    bool playing_ = false;
    double play_carry_ = 0.0;
    bool show_polygon_ = true;
    bool show_exact_ = true;
    bool show_differences_ = true;
    bool show_error_ = true;
    Walk walk_;
    PointEditor editor_;
};

}  // namespace

SPLINELAB_REGISTER_LEGACY_DEMO(110, "forward-differencing", "Forward differencing",
                        "Drawing a cubic with three additions per point, and the rounding error that builds up",
                        ForwardDifferencingDemo);

}  // namespace splinelab::ui
