// Lagrange interpolation: the one polynomial of degree n through n+1 points,
// p(t) = Σ Lᵢ(t) Pᵢ, its cardinal functions, the choice of nodes tᵢ, and the
// Runge phenomenon that equispaced nodes show and Chebyshev nodes avoid.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <imgui.h>

#include "math/lagrange.hpp"
#include "math/natural_cubic.hpp"
#include "state/curve_scene.hpp"
#include "ui/legacy_demo.hpp"
#include "ui/function_plot.hpp"
#include "ui/point_editor.hpp"
#include "ui/tessellate.hpp"

namespace splinelab::ui {
namespace {

using Scene = state::LagrangeScene<glm::dvec2>;
using Curve = LagrangeCurve<glm::dvec2>;

const std::vector<std::pair<const char*, NodeSpacing>> kSpacings = {
    {"Equispaced", NodeSpacing::Equispaced}, {"Chebyshev", NodeSpacing::Chebyshev},
    {"Chord length", NodeSpacing::ChordLength}};

constexpr int kMaxPlottedCardinals = 24;
constexpr int kPlotSamples = 160;

// Runge's example: smooth and bounded, yet its equispaced interpolants
// diverge near ±1 as the degree grows.
double runge(double x) { return 1.0 / (1.0 + 25.0 * x * x); }

// The sample points (xᵢ, f(xᵢ)) at the nodes of `spacing` mapped from [0,1]
// to x in [-1,1]. Chord-length parameters come from the points themselves,
// so there the samples stay equispaced in x.
std::vector<glm::dvec2> runge_samples(std::size_t count, NodeSpacing spacing) {
    const auto t = spacing == NodeSpacing::Chebyshev ? chebyshev_nodes(count) : equispaced_nodes(count);
    std::vector<glm::dvec2> pts;
    for (double ti : t) pts.push_back({2.0 * ti - 1.0, runge(2.0 * ti - 1.0)});
    return pts;
}

class LagrangeDemo final : public LegacyDemo {
public:
    LagrangeDemo() {
        scene_.points = {{-3.0, -1.0}, {-1.5, 1.2}, {0.0, 0.2}, {1.5, 1.5}, {3.0, -0.5}};
    }

    void legacy_controls(Canvas& canvas) override {
        refresh();
        const int n = static_cast<int>(scene_.points.size());
        ImGui::Text("%d points → degree %d", n, std::max(0, n - 1));

        const char* current = "Custom (from the file)";
        for (const auto& s : kSpacings)
            if (scene_.params.empty() && scene_.nodes == s.second) current = s.first;
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
        if (ImGui::BeginCombo("nodes tᵢ", current)) {
            for (const auto& s : kSpacings)
                if (ImGui::Selectable(s.first, scene_.params.empty() && scene_.nodes == s.second)) set_spacing(s.second);
            ImGui::EndCombo();
        }
        if (!scene_.params.empty())
            ImGui::TextWrapped("Adding or deleting a point drops the custom parameters.");
        parameter_axis(canvas);

        ImGui::Spacing();
        if (runge_) {
            int count = n;
            ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
            if (ImGui::SliderInt("samples of f", &count, 2, 31)) {
                scene_.points = runge_samples(static_cast<std::size_t>(count), scene_.nodes);
                editor_.select(-1);
            }
            ImGui::TextWrapped("Runge samples of f(x) = 1/(1+25x²): switching the nodes samples f again at the "
                               "new nodes%s. Moving a point makes the points free.",
                               scene_.nodes == NodeSpacing::ChordLength ? " (chord length: equispaced in x)" : "");
        } else if (ImGui::Button("Sample Runge's function")) {
            start_runge(11);
        }

        float t = static_cast<float>(t_);
        const float t0 = static_cast<float>(domain_start()), t1 = static_cast<float>(domain_end());
        if (ImGui::SliderFloat("t", &t, t0, t1, "%.3f")) t_ = t;
        ImGui::TextDisabled("Double-click: add, right-click: delete");

        if (!curve_) return;
        const int count = curve_->degree() + 1;
        if (count > kMaxPlottedCardinals) {
            ImGui::TextWrapped("The cardinal functions are plotted for up to %d points.", kMaxPlottedCardinals);
            return;
        }
        PlotSpec spec;
        spec.title = "Cardinal functions Lᵢ(t)";
        spec.x_min = domain_start();
        spec.x_max = domain_end();
        spec.y_min = std::min(-0.25, plot_min_ - 0.05);
        spec.y_max = std::max(1.1, plot_max_ + 0.05);
        spec.samples = kPlotSamples;
        spec.function_count = count;
        spec.marker = t_;
        spec.show_marker_values = count <= 8;
        spec.highlight = editor_.hovered() >= 0 ? editor_.hovered() : editor_.selected();
        curve_->cardinal_functions(t_, marker_values_);
        const double span = spec.x_max - spec.x_min;
        function_plot(
            spec,
            [&](int i, double x) {
                if (x == t_) return marker_values_[std::size_t(i)];
                const long k = std::lround((x - spec.x_min) / span * kPlotSamples);
                const auto row = static_cast<std::size_t>(std::clamp(k, 0L, long(kPlotSamples)));
                return cardinal_table_[row * std::size_t(count) + std::size_t(i)];
            },
            canvas.theme(), canvas.ui_scale(), 150.0f * canvas.ui_scale());
        if (spec.y_max > 2.0 || spec.y_min < -1.0)
            ImGui::TextWrapped("Lᵢ range from %.1f to %.1f: large swings mean wiggles near the ends.", spec.y_min,
                               spec.y_max);
    }

    void legacy_draw(Canvas& canvas) override {
        EditorOptions opts;
        opts.min_points = 1;
        const EditEvents ev = editor_.update(canvas, scene_.points, opts);
        if (ev.changed()) runge_ = false;
        if ((ev.added >= 0 || ev.deleted >= 0) && !scene_.params.empty()) scene_.params.clear();
        refresh();

        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        if (runge_ && show_reference_) {
            const auto f = sample_curve([](double x) { return glm::dvec2(x, runge(x)); }, -1.0, 1.0, 200);
            canvas.dashed_polyline(f, with_alpha(th.muted_text, 0.8f), 1.5f * s, 4.0f * s);
        }
        if (curve_) {
            if (show_cubic_ && cubic_)
                canvas.polyline(sample_curve([&](double u) { return cubic_->evaluate(u); }, cubic_->domain_start(),
                                             cubic_->domain_end(), samples_for_polygon(canvas.view(), scene_.points)),
                                th.series_color(2), 2.0f * s);
            canvas.polyline(curve_samples(canvas), th.curve, 2.5f * s);
            if (first_draw_) fit_curve(canvas);
        } else {
            canvas.notice(scene_.points.size() < 2
                              ? "One point is a polynomial of degree 0: double-click to add a second point."
                              : "No interpolating polynomial: " + curve_error_ + ".");
        }
        first_draw_ = false;

        for (std::size_t i = 0; i < scene_.points.size(); ++i) {
            const int idx = static_cast<int>(i);
            const bool hot = idx == editor_.hovered() || idx == editor_.active();
            const ImU32 fill = idx == editor_.active() ? th.point_active : hot ? th.point_hover : th.point;
            canvas.point(scene_.points[i], canvas.handle_radius() * (hot ? 1.35f : 1.0f), fill, th.point_outline);
            std::string text = "P" + std::to_string(i);
            if (show_node_labels_ && curve_) {
                char buf[32];
                std::snprintf(buf, sizeof buf, "  t=%.2f", curve_->params()[i]);
                text += buf;
            }
            canvas.label(scene_.points[i], text, th.text);
        }
        if (show_point_ && curve_) {
            const glm::dvec2 p = curve_->evaluate(t_);
            canvas.point(p, 5.0f * s, th.marker, th.point_outline);
            char buf[32];
            std::snprintf(buf, sizeof buf, "p(%.2f)", t_);
            canvas.label(p, buf, th.marker, {8, 22});
        }
    }

    state::Json save_state() const override {
        state::Json j = state::curve_scene_fields<glm::dvec2>(state::CurveScene<glm::dvec2>{scene_});
        j["t"] = t_;
        if (runge_) j["runge"] = true;
        return j;
    }

    std::string load_state(const state::Json& doc) override {
        auto parsed = state::parse_curve_scene<glm::dvec2>({"lagrange", doc});
        if (!parsed) return parsed.error();
        Scene scene = std::get<Scene>(parsed.value());
        auto runge_flag = state::read_bool(doc, "runge", false);
        if (!runge_flag) return runge_flag.error();
        if (runge_flag.value()) {
            // The points are samples of f at the nodes: only their count is read.
            if (!scene.params.empty()) return "\"runge\": true samples f at the \"nodes\", so \"params\" must be absent";
            if (scene.points.size() < 2 || scene.points.size() > 31)
                return "\"runge\": true needs 2 to 31 \"points\" (the number of samples), got " +
                       std::to_string(scene.points.size());
            scene.points = runge_samples(scene.points.size(), scene.nodes);
        }
        // Degenerate scenes (one point, coincident points with chord length)
        // load, so undo can return to them; the canvas then explains.
        if (scene.points.empty()) return "\"points\" needs at least 1 point";
        if (!scene.params.empty() && scene.params.size() != scene.points.size())
            return "\"params\" must have one entry per point (" + std::to_string(scene.points.size()) + "), got " +
                   std::to_string(scene.params.size());
        double lo = -1e9, hi = 1e9;
        if (auto curve = state::build_curve<glm::dvec2>(state::CurveScene<glm::dvec2>{scene})) {
            lo = curve->begin();
            hi = curve->end();
        }
        auto t = state::read_number(doc, "t", lo > -1e9 ? 0.5 * (lo + hi) : 0.5, lo, hi);
        if (!t) return t.error();
        scene_ = scene;
        runge_ = runge_flag.value();
        t_ = t.value();
        editor_.select(-1);
        return "";
    }

    OverlayList overlays() override {
        return {{"point", "Point p(t) on the curve", 't', &show_point_},
                {"node_labels", "Node parameters tᵢ at the points", 'l', &show_node_labels_},
                {"runge_function", "True function f(x) = 1/(1+25x²)", 'r', &show_reference_},
                {"natural_cubic", "Natural cubic spline, for comparison", 'n', &show_cubic_}};
    }

    std::vector<std::string> formulas() const override {
        return {R"(p(t) = \sum_{i=0}^{n} L_i(t)\,P_i,\qquad L_i(t) = \prod_{j \ne i} \frac{t - t_j}{t_i - t_j})",
                R"(p(t) = \frac{\sum_i \frac{w_i}{t - t_i}\,P_i}{\sum_i \frac{w_i}{t - t_i}},\qquad w_i = \frac{1}{\prod_{j \ne i} (t_i - t_j)})",
                R"(t_i = \tfrac{1}{2}\left(1 - \cos\frac{i\pi}{n}\right)\quad\text{(Chebyshev nodes on [0, 1])})"};
    }

    std::string explanation() const override {
        return "Through n+1 points at distinct parameters t₀ … tₙ passes exactly one polynomial curve of degree n. "
               "Lagrange writes it as a blend p(t) = Σ Lᵢ(t) Pᵢ whose cardinal functions "
               "Lᵢ(t) = Πₖ≠ᵢ (t − tₖ)/(tᵢ − tₖ) equal 1 at their own node and 0 at all the others, so no "
               "linear system has to be solved. For three points at t = 0, ½, 1 this is the quadratic "
               "p(t) = 2(½ − t)(1 − t) P₀ + 4t(1 − t) P₁ + 2t(t − ½) P₂.\n\n"
               "Every Lᵢ spans the whole interval, so moving one point changes the entire curve, and high degrees "
               "swing wildly between the nodes near the ends. Sample Runge's function 1/(1+25x²) at equispaced "
               "nodes to see it; Chebyshev nodes, packed towards the ends, tame the swings. Splines avoid the "
               "problem altogether by joining low-degree pieces (compare the natural cubic).";
    }

    std::vector<Preset> presets() const override {
        const auto runge_preset = [](std::size_t count, NodeSpacing spacing) {
            Scene sc;
            sc.points = runge_samples(count, spacing);
            sc.nodes = spacing;
            state::Json j = state::curve_scene_fields<glm::dvec2>(state::CurveScene<glm::dvec2>{sc});
            j["runge"] = true;
            j["t"] = 0.95;
            return j;
        };
        return {{"Wave (5 points)",
                 {{"points", {{-3, -1}, {-1.5, 1.2}, {0, 0.2}, {1.5, 1.5}, {3, -0.5}}}, {"nodes", "equispaced"}}},
                {"Quadratic through 3 points", {{"points", {{-2, -1}, {0, 1.5}, {2, 0}}}, {"nodes", "equispaced"}}},
                {"Runge, 11 equispaced nodes", runge_preset(11, NodeSpacing::Equispaced)},
                {"Runge, 11 Chebyshev nodes", runge_preset(11, NodeSpacing::Chebyshev)},
                {"Uneven spacing (chord length)",
                 {{"points", {{-3, 0}, {-2.6, 0.8}, {-2.2, 0}, {1, 1}, {3, -1}}}, {"nodes", "chord-length"}}}};
    }

    std::vector<glm::dvec2> legacy_handles() const override { return scene_.points; }

private:
    double domain_start() const { return curve_ ? curve_->domain_start() : 0.0; }
    double domain_end() const { return curve_ ? curve_->domain_end() : 1.0; }

    void set_spacing(NodeSpacing spacing) {
        scene_.nodes = spacing;
        scene_.params.clear();
        if (runge_) scene_.points = runge_samples(scene_.points.size(), spacing);
    }

    void start_runge(std::size_t count) {
        runge_ = true;
        if (scene_.nodes == NodeSpacing::ChordLength) scene_.nodes = NodeSpacing::Equispaced;
        scene_.params.clear();
        scene_.points = runge_samples(count, scene_.nodes);
        t_ = 0.95;
        editor_.select(-1);
        first_draw_ = true;
    }

    // Rebuilds the curve, the comparison spline and the cardinal table when
    // the points or nodes changed since the last build (O(n) to check).
    void refresh() {
        if (built_ && built_points_ == scene_.points && built_params_ == scene_.params && built_nodes_ == scene_.nodes)
            return;
        built_ = true;
        built_points_ = scene_.points;
        built_params_ = scene_.params;
        built_nodes_ = scene_.nodes;
        ++revision_;
        curve_.reset();
        cubic_.reset();
        auto c = scene_.params.empty() ? Curve::from_points(scene_.points, scene_.nodes)
                                       : Curve::from_points(scene_.points, scene_.params);
        if (!c) {
            curve_error_ = c.error();
            return;
        }
        curve_ = std::move(c).value();
        t_ = std::clamp(t_, curve_->domain_start(), curve_->domain_end());
        // The natural cubic through the same points at the same parameters
        // when they increase, else at uniform ones.
        const auto& tp = curve_->params();
        const bool increasing = std::is_sorted(tp.begin(), tp.end());
        auto spline = increasing ? natural_cubic_spline(scene_.points, tp)
                                 : natural_cubic_spline(scene_.points, Parameterization::Uniform);
        if (spline) cubic_ = std::move(spline).value();
        build_cardinal_table();
    }

    void build_cardinal_table() {
        cardinal_table_.clear();
        plot_min_ = 0.0;
        plot_max_ = 1.0;
        const int count = curve_->degree() + 1;
        if (count > kMaxPlottedCardinals) return;
        std::vector<double> row;
        for (int k = 0; k <= kPlotSamples; ++k) {
            const double x = domain_start() + (domain_end() - domain_start()) * k / kPlotSamples;
            curve_->cardinal_functions(x, row);
            for (double v : row) {
                plot_min_ = std::min(plot_min_, v);
                plot_max_ = std::max(plot_max_, v);
            }
            cardinal_table_.insert(cardinal_table_.end(), row.begin(), row.end());
        }
    }

    // Screen-adaptive samples of p, cached for the curve and the zoom. The
    // polygon sizes a first pass; a polynomial can be far longer than its
    // polygon, so a second pass follows the measured length.
    const std::vector<glm::dvec2>& curve_samples(const Canvas& canvas) {
        const double ppu = canvas.view().pixels_per_unit();
        if (samples_revision_ == revision_ && samples_ppu_ == ppu) return samples_;
        const auto at = [&](double u) { return curve_->evaluate(u); };
        int count = std::max(64, samples_for_polygon(canvas.view(), scene_.points));
        samples_ = sample_curve(at, domain_start(), domain_end(), count);
        count = std::max(count, samples_for_polygon(canvas.view(), samples_));
        if (count > static_cast<int>(samples_.size()) * 2) samples_ = sample_curve(at, domain_start(), domain_end(), count);
        // Degree-50 swings reach 1e15: keep what ImGui draws within a sane box.
        const auto b = bounds_of(scene_.points);
        const glm::dvec2 pad = glm::dvec2(1e3) + 1e3 * (b.max - b.min);
        for (auto& p : samples_) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) p = b.min;
            p = glm::clamp(p, b.min - pad, b.max + pad);
        }
        samples_revision_ = revision_;
        samples_ppu_ = ppu;
        return samples_;
    }

    // A new scene's swings may leave the frame the shell fitted to the
    // points; frame the curve too (once, so undo never moves the view).
    void fit_curve(Canvas& canvas) {
        auto b = bounds_of(scene_.points);
        const glm::dvec2 size = glm::max(b.max - b.min, glm::dvec2(1.0));
        for (const auto& p : samples_) {
            b.min = glm::min(b.min, glm::max(p, b.min - size));
            b.max = glm::max(b.max, glm::min(p, b.max + size));
        }
        canvas.view().fit(b, 48.0 * canvas.ui_scale());
        samples_ppu_ = -1.0;  // the zoom changed: sample again next frame
    }

    // The node parameters on a small axis, coloured like their cardinal
    // functions, with the current t.
    void parameter_axis(const Canvas& canvas) {
        if (!curve_) return;
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        const float w = ImGui::GetContentRegionAvail().x, h = 30.0f * s;
        const ImVec2 o = ImGui::GetCursorScreenPos();
        ImGui::Dummy({w, h});
        ImDrawList* dl = ImGui::GetWindowDrawList();
        const float pad = 12.0f * s, y = o.y + 10.0f * s;
        const double a = domain_start(), span = std::max(domain_end() - a, 1e-12);
        const auto sx = [&](double t) { return o.x + pad + float((t - a) / span) * (w - 2 * pad); };
        dl->AddLine({sx(a), y}, {sx(a + span), y}, th.axis, 1.5f * s);
        const auto& tp = curve_->params();
        for (std::size_t i = 0; i < tp.size(); ++i)
            dl->AddCircleFilled({sx(tp[i]), y}, 3.5f * s, th.series_color(int(i)));
        dl->AddTriangleFilled({sx(t_), y + 3 * s}, {sx(t_) - 5 * s, y + 11 * s}, {sx(t_) + 5 * s, y + 11 * s},
                              th.marker);
        char lo[24], hi[24];
        std::snprintf(lo, sizeof lo, "%.3g", a);
        std::snprintf(hi, sizeof hi, "%.3g", a + span);
        dl->AddText({sx(a) - 4 * s, y + 5 * s}, th.muted_text, lo);
        dl->AddText({sx(a + span) - ImGui::CalcTextSize(hi).x + 4 * s, y + 5 * s}, th.muted_text, hi);
    }

    Scene scene_;
    double t_ = 0.5;
    bool runge_ = false;
    bool first_draw_ = true;
    bool show_point_ = true;
    bool show_node_labels_ = false;
    bool show_reference_ = true;
    bool show_cubic_ = false;
    PointEditor editor_;

    // Derived data, rebuilt by refresh().
    bool built_ = false;
    std::vector<glm::dvec2> built_points_;
    std::vector<double> built_params_;
    NodeSpacing built_nodes_ = NodeSpacing::Equispaced;
    unsigned revision_ = 0;
    std::optional<Curve> curve_;
    std::string curve_error_;
    std::optional<HermiteSpline<glm::dvec2>> cubic_;
    std::vector<double> cardinal_table_;  // (kPlotSamples+1) rows of L_0..L_n
    std::vector<double> marker_values_;
    double plot_min_ = 0.0, plot_max_ = 1.0;
    std::vector<glm::dvec2> samples_;
    unsigned samples_revision_ = 0;
    double samples_ppu_ = -1.0;
};

}  // namespace

SPLINELAB_REGISTER_LEGACY_DEMO(10, "lagrange", "Lagrange interpolation",
                        "One polynomial through all the points: cardinal functions, node choice and Runge's wiggles",
                        LagrangeDemo);

}  // namespace splinelab::ui
