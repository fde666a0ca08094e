// Lagrange interpolation: the one polynomial of degree n through n+1 points,
// p(t) = Σ Lᵢ(t) Pᵢ, its cardinal functions, the choice of nodes tᵢ, and the
// Runge phenomenon that equispaced nodes show and Chebyshev nodes avoid.
#include <algorithm>
#include <cmath>
#include <optional>

#include <imgui.h>

#include "exercise/scene_support.hpp"
#include "i18n/translate.hpp"
#include "math/lagrange.hpp"
#include "math/natural_cubic.hpp"
#include "state/scene_equality.hpp"
#include "ui/curve_demo.hpp"
#include "ui/curve_marks.hpp"
#include "ui/demos/interpolating_spline.hpp"
#include "ui/function_plot.hpp"
#include "ui/handles.hpp"
#include "ui/parameter_axis.hpp"
#include "ui/scene_demo.hpp"
#include "ui/tessellate.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

using Scene = state::LagrangeScene<glm::dvec2>;
using Curve = LagrangeCurve<glm::dvec2>;

struct Doc {
    Scene scene;
    double t = 0.5;
    bool runge = false;  // the points are samples of f at the nodes
};

enum Overlay : std::size_t { point_at_t, node_labels, runge_function, natural_cubic };

constexpr NodeSpacing kSpacings[] = {NodeSpacing::Equispaced, NodeSpacing::Chebyshev, NodeSpacing::ChordLength};
constexpr int kMaxPlottedCardinals = 24;
constexpr int kPlotSamples = 160;

// What the scene builds: the polynomial, the natural cubic through the same
// points for comparison, and the cardinal functions sampled for the plot.
struct Built {
    Result<Curve> curve;
    std::optional<HermiteSpline<glm::dvec2>> cubic;
    double plot_min = 0.0, plot_max = 1.0;
};

Result<Curve> build_curve(const Scene& s) {
    if (s.points.size() < 2)
        return make_error(ErrorCode::too_few_points,
                          N_("One point is a polynomial of degree 0: double-click to add a second point."), "points");
    return s.params.empty() ? Curve::from_points(s.points, s.nodes) : Curve::from_points(s.points, s.params);
}

Built build(const Scene& s) {
    Built b{build_curve(s), std::nullopt, 0.0, 1.0};
    if (!b.curve) return b;
    const Curve& c = b.curve.value();
    // The natural cubic at the same parameters when they increase, else at uniform ones.
    const auto& tp = c.params();
    auto spline = std::is_sorted(tp.begin(), tp.end()) ? natural_cubic_spline(s.points, tp)
                                                        : natural_cubic_spline(s.points, Parameterization::Uniform);
    if (spline) b.cubic = std::move(spline).value();
    if (c.degree() + 1 > kMaxPlottedCardinals) return b;
    std::vector<double> row;
    for (int k = 0; k <= kPlotSamples; ++k) {
        c.cardinal_functions(c.domain_start() + (c.domain_end() - c.domain_start()) * k / kPlotSamples, row);
        for (double v : row) b.plot_min = std::min(b.plot_min, v), b.plot_max = std::max(b.plot_max, v);
    }
    return b;
}

class LagrangeDemo final : public SceneDemo<Doc> {
public:
    LagrangeDemo() {
        doc_.scene.points = {{-3.0, -1.0}, {-1.5, 1.2}, {0.0, 0.2}, {1.5, 1.5}, {3.0, -0.5}};
        declare_handles({{"P", N_("data point"), {}}});
        add_control({"nodes", N_("nodes tᵢ"), ControlKind::menu, 0, 0, 0,
                     {N_("Equispaced"), N_("Chebyshev"), N_("Chord length")},
                     N_("Where the parameters tᵢ of the points lie."), 'o'},
                    [this] { return doc_.scene.params.empty() ? double(choice_index(kSpacings, doc_.scene.nodes)) : -1.0; },
                    [this](double v) { set_spacing(kSpacings[std::size_t(v)]); });
        add_control({"samples", N_("samples of f"), ControlKind::integer, 2, double(state::limits::kMaxRungeSamples), 1,
                     {}, N_("How many samples of Runge's function the polynomial interpolates.")},
                    [this] { return double(doc_.scene.points.size()); },
                    [this](double v) {
                        doc_.scene.points = state::runge_samples(static_cast<std::size_t>(v), doc_.scene.nodes);
                        editor_.select(-1);
                    })
            .enabled = [this] { return doc_.runge; };
        add_button("sample_runge", N_("Sample Runge's function"),
                   N_("Replaces the points by 11 samples of f(x) = 1/(1+25x²)."),
                   0, [this] { return !doc_.runge; }, [this] { start_runge(11); });
        declare_parameter({"t", "t", ControlKind::slider, 0, 1, 0.01, {}, N_("The curve parameter of the marked point.")},
                          &Doc::t, [this] { return domain(); });
    }

    void panel(Canvas& canvas, const Overlays&) override {
        const int n = static_cast<int>(doc_.scene.points.size());
        // TRANSLATORS: {count} data points give a polynomial of degree {degree} (one less).
        const char* text = i18n::trn("{count} point → degree {degree}", "{count} points → degree {degree}",
                                     static_cast<unsigned long long>(n));
        const std::string summary = i18n::format(text, {{"count", n}, {"degree", std::max(0, n - 1)}});
        fitting_text(summary);
        if (!doc_.scene.params.empty())
            ImGui::TextWrapped("%s", i18n::tr("Custom parameters (from the file): adding or deleting a point drops them."));
        if (doc_.runge)
            ImGui::TextWrapped("%s", doc_.scene.nodes == NodeSpacing::ChordLength
                                         ? i18n::tr("Runge samples of f(x) = 1/(1+25x²): switching the nodes samples f "
                                                    "again at the new nodes (chord length: equispaced in x). Moving a "
                                                    "point makes the points free.")
                                         : i18n::tr("Runge samples of f(x) = 1/(1+25x²): switching the nodes samples f "
                                                    "again at the new nodes. Moving a point makes the points free."));
        point_editing_hint();
        const Built& b = built();
        if (!b.curve) return;
        parameter_axis(b.curve->params(), doc_.t, {b.curve->domain_start(), b.curve->domain_end()}, canvas.theme(),
                       canvas.ui_scale());
        cardinal_plot(canvas, b);
    }

    void draw(Canvas& canvas, const Overlays& ov) override {
        const EditEvents ev = editor_.update(canvas, doc_.scene.points);
        if (ev.changed()) doc_.runge = false;
        if (ev.added >= 0 || ev.deleted >= 0) doc_.scene.params.clear();
        clamp_parameter();

        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        if (doc_.runge && ov[runge_function]) {
            const auto f = sample_curve([](double x) { return glm::dvec2(x, state::runge_function(x)); }, -1, 1, 200);
            canvas.dashed_polyline(f, with_alpha(th.muted_text, 0.8f), 1.5f * s, 4.0f * s);
        }
        const Built& b = built();
        if (b.curve) {
            if (ov[natural_cubic] && b.cubic)
                canvas.polyline(sample_curve([&](double u) { return b.cubic->evaluate(u); }, b.cubic->domain_start(),
                                             b.cubic->domain_end(), samples_for_polygon(canvas.view(), doc_.scene.points)),
                                th.series_color(2), 2.0f * s);
            const Curve& c = b.curve.value();
            const auto samples = sample_wild_curve(canvas.view(), [&](double u) { return c.evaluate(u); },
                                                   c.domain_start(), c.domain_end(), doc_.scene.points);
            canvas.polyline(samples, th.curve, 2.5f * s);
            // A new scene's swings may leave the frame the shell fitted to the
            // points; frame the curve too (once, so undo never moves the view).
            if (fit_pending_) canvas.view().fit(framing_box(doc_.scene.points, samples), 48.0 * canvas.ui_scale());
        } else {
            canvas.notice(build_failure_notice(b.curve.failure(), N_("No interpolating polynomial: {reason}.")));
        }
        fit_pending_ = false;

        for (std::size_t i = 0; i < doc_.scene.points.size(); ++i) {
            std::string name = "P" + std::to_string(i);
            if (ov[node_labels] && b.curve) name += format_cell(b.curve->params()[i], "  t=%.2f");
            draw_handle(canvas, doc_.scene.points[i], handle_state(editor_, static_cast<int>(i)), name);
        }
        if (ov[point_at_t] && b.curve) {
            draw_curve_point(canvas, b.curve->evaluate(doc_.t), format_cell(doc_.t, "p(%.2f)"));
        }
    }

    std::vector<glm::dvec2> handles(const Overlays&) const override { return doc_.scene.points; }
    std::string describe_scene(const Overlays&) const override {
        const std::size_t n = doc_.scene.points.size();
        if (n < 2) return "";
        return i18n::format(i18n::trn("One polynomial of degree {degree} passes through {count} point.",
                                      "One polynomial of degree {degree} passes through all {count} points.", n),
                            {{"degree", n - 1}, {"count", n}});
    }

private:
    Result<Doc> read(const state::Json& fields) const override {
        SPLINELAB_TRY(scene, read_curve_fields<Scene>("lagrange", fields));
        SPLINELAB_TRY(runge, state::read_runge(fields, scene));
        // Degenerate scenes (one point, coincident points with chord length)
        // load, so undo can return to them; the canvas then explains.
        std::optional<ControlRange> domain;
        if (const Result<Curve> c = build_curve(scene)) domain = domain_of(c);
        return Doc{scene, parameter_within(fields, "t", domain), runge};
    }

    std::string shown_otherwise(const state::Json& fields) const override {
        return joined_notices({plane_notice(fields), parameter_notice(fields, "t", doc_.t)});
    }
    state::Json write(const Doc& d) const override {
        state::Json j = write_curve_fields(d.scene, {{"t", d.t}});
        if (d.runge) j["runge"] = true;
        return j;
    }


    const Built& built() { return built_.get(doc_.scene, build); }
    ControlRange domain() { return domain_of(built().curve); }
    void set_spacing(NodeSpacing spacing) {
        doc_.scene.nodes = spacing;
        doc_.scene.params.clear();
        if (doc_.runge) doc_.scene.points = state::runge_samples(doc_.scene.points.size(), spacing);
        clamp_parameter();
    }

    void start_runge(std::size_t count) {
        doc_.runge = true;
        if (doc_.scene.nodes == NodeSpacing::ChordLength) doc_.scene.nodes = NodeSpacing::Equispaced;
        doc_.scene.params.clear();
        doc_.scene.points = state::runge_samples(count, doc_.scene.nodes);
        doc_.t = 0.95;
        editor_.select(-1);
        fit_pending_ = true;
    }

    void cardinal_plot(const Canvas& canvas, const Built& b) {
        const Curve& c = b.curve.value();
        const int count = c.degree() + 1;
        if (count > kMaxPlottedCardinals) {
            ImGui::TextWrapped("%s", i18n::format(i18n::tr("The cardinal functions are plotted for up to {count} points."),
                                                  {{"count", kMaxPlottedCardinals}})
                                         .c_str());
            return;
        }
        PlotSpec spec;
        spec.title = i18n::tr("Cardinal functions Lᵢ(t)");
        spec.x_min = c.domain_start();
        spec.x_max = c.domain_end();
        spec.y_min = std::min(-0.25, b.plot_min - 0.05);
        spec.y_max = std::max(1.1, b.plot_max + 0.05);
        spec.samples = kPlotSamples;
        spec.function_count = count;
        spec.marker = doc_.t;
        spec.show_marker_values = count <= 8;
        spec.highlight = editor_.hovered() >= 0 ? editor_.hovered() : editor_.selected();
        std::vector<double> row;
        function_plot(
            spec,
            [&](int i, double x) {
                c.cardinal_functions(x, row);
                return row[std::size_t(i)];
            },
            canvas.theme(), canvas.ui_scale(), 150.0f * canvas.ui_scale());
        if (spec.y_max > 2.0 || spec.y_min < -1.0)
            ImGui::TextWrapped("%s", i18n::format(i18n::tr("Lᵢ range from {min} to {max}: large swings mean wiggles "
                                                           "near the ends."),
                                                  {{"min", format_cell(spec.y_min, "%.1f")},
                                                   {"max", format_cell(spec.y_max, "%.1f")}})
                                         .c_str());
    }

    bool fit_pending_ = true;
    Cached<Scene, Built> built_;
};

state::Json runge_preset(std::size_t count, NodeSpacing spacing) {
    Scene sc;
    sc.points = state::runge_samples(count, spacing);
    sc.nodes = spacing;
    return write_curve_fields(sc, {{"runge", true}, {"t", 0.95}});
}

DemoDescriptor describe() {
    return {
        "lagrange",
        N_("Lagrange interpolation"),
        N_("One polynomial through all the points: cardinal functions, node choice and Runge's wiggles"),
        10,
        N_("Through n+1 points at distinct parameters t₀ … tₙ passes exactly one polynomial curve of degree n. "
        "Lagrange writes it as a blend p(t) = Σ Lᵢ(t) Pᵢ whose cardinal functions "
        "Lᵢ(t) = Πₖ≠ᵢ (t − tₖ)/(tᵢ − tₖ) equal 1 at their own node and 0 at all the others, so no "
        "linear system has to be solved. For three points at t = 0, ½, 1 this is the quadratic "
        "p(t) = 2(½ − t)(1 − t) P₀ + 4t(1 − t) P₁ + 2t(t − ½) P₂.\n\n"
        "Every Lᵢ spans the whole interval, so moving one point changes the entire curve, and high degrees "
        "swing wildly between the nodes near the ends. Sample Runge's function 1/(1+25x²) at equispaced "
        "nodes to see it; Chebyshev nodes, packed towards the ends, tame the swings. Splines avoid the "
        "problem altogether by joining low-degree pieces (compare the natural cubic)."),
        {R"(p(t) = \sum_{i=0}^{n} L_i(t)\,P_i,\qquad L_i(t) = \prod_{j \ne i} \frac{t - t_j}{t_i - t_j})",
         R"(p(t) = \frac{\sum_i \frac{w_i}{t - t_i}\,P_i}{\sum_i \frac{w_i}{t - t_i}},\qquad w_i = \frac{1}{\prod_{j \ne i} (t_i - t_j)})",
         N_(R"(t_i = \tfrac{1}{2}\left(1 - \cos\frac{i\pi}{n}\right)\quad\text{(Chebyshev nodes on [0, 1])})")},
        {{N_("Wave (5 points)"),
          {{"points", {{-3, -1}, {-1.5, 1.2}, {0, 0.2}, {1.5, 1.5}, {3, -0.5}}}, {"nodes", "equispaced"}}},
         {N_("Quadratic through 3 points"), {{"points", {{-2, -1}, {0, 1.5}, {2, 0}}}, {"nodes", "equispaced"}}},
         {N_("Runge, 11 equispaced nodes"), runge_preset(11, NodeSpacing::Equispaced)},
         {N_("Runge, 11 Chebyshev nodes"), runge_preset(11, NodeSpacing::Chebyshev)},
         {N_("Uneven spacing (chord length)"),
          {{"points", {{-3, 0}, {-2.6, 0.8}, {-2.2, 0}, {1, 1}, {3, -1}}}, {"nodes", "chord-length"}}}},
        {{"point", N_("Point p(t) on the curve"), 't', true},
         {"node_labels", N_("Node parameters tᵢ at the points"), 'l', false},
         {"runge_function", N_("True function f(x) = 1/(1+25x²)"), 'r', true},
         {"natural_cubic", N_("Natural cubic spline, for comparison"), 'n', false}}};
}

}  // namespace

SPLINELAB_REGISTER_DEMO(LagrangeDemo, describe);
SPLINELAB_USE_EXERCISE_SUPPORT(curve_scene_support);

}  // namespace splinelab::ui
