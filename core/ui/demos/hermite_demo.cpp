// Hermite curves: each cubic segment is fixed by its end points and end
// tangents, p(t) = H₀(t) P₀ + H₁(t) P₁ + H₂(t) m₀ + H₃(t) m₁; segments that
// share a point and its tangent join with C1 continuity.
#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "exercise/scene_support.hpp"
#include "i18n/translate.hpp"
#include "math/hermite.hpp"
#include "state/scene_equality.hpp"
#include "ui/curve_demo.hpp"
#include "ui/curve_marks.hpp"
#include "ui/demos/interpolating_spline.hpp"
#include "ui/function_plot.hpp"
#include "ui/handles.hpp"
#include "ui/scene_demo.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

using Scene = state::HermiteScene<glm::dvec2>;
using Spline = HermiteSpline<glm::dvec2>;

struct Doc {
    Scene scene;
    double t = 0.5;
};

enum Overlay : std::size_t { tangents, point_at_t, segments, bezier };

// Tangent handles are drawn at pᵢ + k mᵢ. With k = 1/3 and unit segments the
// handle is exactly the Bezier control point of the outgoing segment.
constexpr double kHandleScale = 1.0 / 3.0;

// A tangent for point i from its neighbours (Catmull-Rom: half the chord
// from the previous to the next point; one-sided at the ends), per unit of
// parameter.
glm::dvec2 neighbour_tangent(const std::vector<glm::dvec2>& p, const std::vector<double>& params, std::size_t i) {
    const std::size_t n = p.size();
    if (n < 2) return {1.0, 0.0};
    const std::size_t a = i > 0 ? i - 1 : i, b = i + 1 < n ? i + 1 : i;
    const double du = params.empty() ? double(b - a) : params[b] - params[a];
    return du > 0 ? (p[b] - p[a]) / du : glm::dvec2(0.0);
}

Result<Spline> build(const Scene& s) {
    if (s.points.size() < 2)
        return make_error(ErrorCode::too_few_points,
                          N_("A Hermite segment needs two end points: double-click to add a second point."), "points");
    return s.params.empty() ? Spline::from_tangents(s.points, s.tangents)
                            : Spline::from_tangents(s.points, s.tangents, s.params);
}

class HermiteDemo final : public SceneDemo<Doc> {
public:
    HermiteDemo() {
        doc_.scene.points = {{-3.0, -1.0}, {0.0, 1.0}, {3.0, -0.5}};
        doc_.scene.tangents = {{1.5, 4.5}, {3.0, 0.0}, {1.5, -3.0}};
        declare_parameter({"t", "t", ControlKind::slider, 0, 1, 0.01, {}, N_("The curve parameter of the marked point.")},
                          &Doc::t, [this] { return domain(); });
        declare_handles({{"P", N_("control point"), [this](const Overlays&) { return doc_.scene.points.size(); }},
                         {"m", N_("tangent handle"), {}}});
    }

    void panel(Canvas& canvas, const Overlays&) override {
        const int n = static_cast<int>(doc_.scene.points.size());
        const int segments = std::max(0, n - 1);
        // TRANSLATORS: {points} points joined by {count} cubic segments; C1 is the continuity class.
        const std::string summary = i18n::format(i18n::trn("{points} points, {count} segment, C1 at every joint",
                                                           "{points} points, {count} segments, C1 at every joint",
                                                           static_cast<unsigned long long>(segments)),
                                                 {{"points", n}, {"count", segments}});
        fitting_text(summary);
        ImGui::TextWrapped("%s", i18n::tr("Tangent handles are drawn at Pᵢ + mᵢ/3; drag one to change mᵢ, right-click "
                                          "it to take the tangent from the neighbours."));
        const Result<Spline>& spline = built().spline;
        if (!spline) return;
        const SegmentLocation loc = spline->locate(doc_.t);
        const std::string where = i18n::format(i18n::tr("Segment {index}, local t = {t}"),
                                               {{"index", loc.index}, {"t", format_cell(loc.t, "%.3f")}});
        fitting_text(where);
        PlotSpec spec;
        spec.title = i18n::tr("Hermite basis H₀ H₁ (points), H₂ H₃ (tangents)");
        spec.y_min = -0.25;
        spec.y_max = 1.1;
        spec.function_count = 4;
        spec.marker = loc.t;
        spec.highlight = highlighted_basis(loc);
        function_plot(
            spec, [](int i, double x) { return hermite_basis(x)[std::size_t(i)]; }, canvas.theme(),
            canvas.ui_scale(), 130.0f * canvas.ui_scale());
        ImGui::Spacing();
        fitting_text("p(t) = [t³ t² t 1] M_H [P₀ P₁ m₀ m₁]ᵀ");
    }

    std::vector<ResultTable> tables() const override {
        ResultTable m{"hermite-matrix", i18n::tr("The Hermite basis matrix M_H"), {"", "P₀", "P₁", "m₀", "m₁"}, {}};
        const char* powers[4] = {"t³", "t²", "t", "1"};
        for (std::size_t r = 0; r < 4; ++r) {
            m.rows.push_back({powers[r]});
            for (std::size_t c = 0; c < 4; ++c) m.rows.back().push_back(format_cell(hermite_matrix()[r][c], "%.0f"));
        }
        return {m};
    }

    void draw(Canvas& canvas, const Overlays& ov) override {
        edit(canvas, ov);
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        const BuiltSpline& b = built();
        const Result<Spline>& spline = b.spline;
        if (!spline) canvas.notice(build_failure_notice(spline.failure(), N_("No Hermite curve: {reason}.")));
        for (const auto& q : ov[bezier] ? b.bezier : decltype(b.bezier){}) {
            canvas.dashed_polyline({q.begin(), q.end()}, th.polygon, 1.2f * s, 4.0f * s);
            for (std::size_t k : {1u, 2u}) canvas.point(q[k], 3.5f * s, th.hull_edge, th.point_outline);
        }
        draw_spline_segments(canvas, b, [&](std::size_t i) {
            return SegmentStyle{ov[segments] ? series_colour_avoiding(th, i, {th.tangent, th.marker}) : th.curve, 2.5f};
        });
        if (spline && ov[point_at_t]) {
            const glm::dvec2 p = spline->evaluate(doc_.t);
            canvas.arrow(p, p + spline->derivative(doc_.t) * kHandleScale, th.marker, 2.0f * s);
            draw_curve_point(canvas, p, format_cell(doc_.t, "p(%.2f), p'/3"));
        }
        const std::size_t n = doc_.scene.points.size();
        for (std::size_t i = 0; ov[tangents] && i < n; ++i) {
            const HandleState state = handle_state(editor_, static_cast<int>(n + i));
            const bool hot = state != HandleState::idle;
            const glm::dvec2 h = tangent_handle(i);
            // A ring around the arrow's tip: the grab spot, with the head visible in it.
            canvas.point(h, canvas.handle_radius() * (hot ? 1.35f : 1.1f), hot ? th.point_hover : th.background,
                         th.tangent);
            canvas.arrow(doc_.scene.points[i], h, th.tangent, (hot ? 3.0f : 2.0f) * s);
            canvas.label(h, "m" + std::to_string(i), th.tangent);
        }
        draw_handles(canvas, doc_.scene.points, editor_, {"P", 0, 40, {8, 22}});
    }

    std::optional<PiecewiseCurve<glm::dvec2>> inspected_curve() const override { return inspect_curve(doc_.scene); }

    std::vector<glm::dvec2> handles(const Overlays& ov) const override { return handle_positions(ov[tangents]); }

private:
    Result<Doc> read(const state::Json& fields) const override {
        SPLINELAB_TRY(scene, read_curve_fields<Scene>("hermite", fields));
        // One point is a degenerate scene the editor can reach (and undo to);
        // a scene with no curve loads, and the canvas says why.
        std::optional<ControlRange> domain;
        if (scene.points.size() >= 2)
            if (const auto spline = build(scene)) domain = ControlRange{spline->domain_start(), spline->domain_end()};
        return Doc{scene, parameter_within(fields, "t", domain)};
    }

    std::string shown_otherwise(const state::Json& fields) const override {
        return joined_notices({plane_notice(fields), parameter_notice(fields, "t", doc_.t)});
    }
    state::Json write(const Doc& d) const override { return write_curve_fields(d.scene, {{"t", d.t}}); }


    const BuiltSpline& built() { return spline_.get(doc_.scene, [](const Scene& s) { return built_spline(build(s)); }); }
    ControlRange domain() { return domain_of(built().spline); }
    glm::dvec2 tangent_handle(std::size_t i) const {
        return doc_.scene.points[i] + doc_.scene.tangents[i] * kHandleScale;
    }

    // Points first, then (when shown) the tangent handles: one vector for the
    // editor, so hover, drag and stacked-point cycling work across both.
    std::vector<glm::dvec2> handle_positions(bool with_tangents) const {
        std::vector<glm::dvec2> h = doc_.scene.points;
        for (std::size_t i = 0; with_tangents && i < doc_.scene.points.size(); ++i) h.push_back(tangent_handle(i));
        return h;
    }

    // The basis function whose coefficient is under the mouse: a point
    // lights up H₀/H₁, a tangent handle H₂/H₃, in the segment at t.
    int highlighted_basis(SegmentLocation loc) const {
        const int n = static_cast<int>(doc_.scene.points.size());
        const int h = editor_.hovered() >= 0 ? editor_.hovered() : editor_.active();
        if (h < 0) return -1;
        const int knot = h % n, first = static_cast<int>(loc.index);
        if (knot != first && knot != first + 1) return -1;
        return (h >= n ? 2 : 0) + (knot - first);
    }

    void edit(Canvas& canvas, const Overlays& ov) {
        Scene& sc = doc_.scene;
        std::vector<glm::dvec2> h = handle_positions(ov[tangents]);
        const std::size_t n = sc.points.size();
        const EditEvents ev = editor_.update(canvas, h);
        if (ev.moved && editor_.active() >= 0) {
            const auto i = static_cast<std::size_t>(editor_.active());
            if (i < n) sc.points[i] = h[i];
            else sc.tangents[i - n] = (h[i] - sc.points[i - n]) / kHandleScale;
        }
        if (ev.added >= 0) add_point(canvas, h[std::size_t(ev.added)]);
        if (ev.deleted >= 0) {
            const auto i = static_cast<std::size_t>(ev.deleted);
            if (i >= n) {
                sc.tangents[i - n] = neighbour_tangent(sc.points, sc.params, i - n);
            } else if (n > 1) {
                const auto at = static_cast<std::ptrdiff_t>(i);
                sc.points.erase(sc.points.begin() + at);
                sc.tangents.erase(sc.tangents.begin() + at);
                if (!sc.params.empty()) sc.params.erase(sc.params.begin() + at);
            }
            editor_.select(-1);
        }
        clamp_parameter();
    }

    // Inserts on the nearest edge of the point polygon (else at the end),
    // with a tangent taken from the new neighbours.
    void add_point(const Canvas& canvas, glm::dvec2 world) {
        Scene& sc = doc_.scene;
        const std::size_t at = PointEditor::insertion_index(canvas, sc.points, world, false);
        const auto pos = static_cast<std::ptrdiff_t>(at);
        if (!sc.params.empty()) {
            auto& u = sc.params;
            const double value = at == 0           ? u.front() - 1.0
                                 : at == u.size() ? u.back() + (u.size() > 1 ? u.back() - u[u.size() - 2] : 1.0)
                                                  : 0.5 * (u[at - 1] + u[at]);
            u.insert(u.begin() + pos, value);
        }
        sc.points.insert(sc.points.begin() + pos, world);
        sc.tangents.insert(sc.tangents.begin() + pos, neighbour_tangent(sc.points, sc.params, at));
        editor_.select(static_cast<int>(at));
    }

    Cached<Scene, BuiltSpline> spline_;
};

DemoDescriptor describe() {
    return {
        "hermite",
        N_("Hermite curves"),
        N_("Cubic segments from end points and tangents: the Hermite basis and C1 joints"),
        20,
        N_("A cubic Hermite segment is pinned down by four facts: where it starts and ends (P₀, P₁) and the "
        "velocity it has there (m₀, m₁). Writing p(t) = at³ + bt² + ct + d and imposing p(0), p(1), p'(0), "
        "p'(1) gives four linear equations; their inverse is the basis matrix M_H, and its columns are the "
        "blending functions\n"
        "H₀ = 2t³ − 3t² + 1,  H₁ = −2t³ + 3t²,  H₂ = t³ − 2t² + t,  H₃ = t³ − t²,\n"
        "so p(t) = H₀P₀ + H₁P₁ + H₂m₀ + H₃m₁.\n\n"
        "A longer curve strings segments together, each joint sharing one point and one tangent, so the "
        "pieces meet with equal first derivatives (C1) and each point moves only its two segments. The same "
        "cubic is the Bezier curve P₀, P₀ + m₀/3, P₁ − m₁/3, P₁. A zero tangent is still C1, yet the curve "
        "can turn a sharp corner there: parametric continuity is not the same as a smooth-looking curve."),
        {R"(p(t) = H_0(t)\,P_0 + H_1(t)\,P_1 + H_2(t)\,m_0 + H_3(t)\,m_1)",
         R"(H_0 = 2t^3 - 3t^2 + 1,\quad H_1 = -2t^3 + 3t^2,\quad H_2 = t^3 - 2t^2 + t,\quad H_3 = t^3 - t^2)",
         R"(p(t) = \begin{bmatrix} t^3 & t^2 & t & 1 \end{bmatrix} \begin{bmatrix} 2 & -2 & 1 & 1 \\ -3 & 3 & -2 & -1 \\ 0 & 0 & 1 & 0 \\ 1 & 0 & 0 & 0 \end{bmatrix} \begin{bmatrix} P_0 \\ P_1 \\ m_0 \\ m_1 \end{bmatrix})",
         R"(b_0 = P_0,\quad b_1 = P_0 + \tfrac{1}{3} m_0,\quad b_2 = P_1 - \tfrac{1}{3} m_1,\quad b_3 = P_1)"},
        {{N_("One segment"), {{"points", {{-2, 0}, {2, 0}}}, {"tangents", {{3, 6}, {3, -6}}}, {"t", 0.5}}},
         {N_("Arch (3 points)"),
          {{"points", {{-3, -1}, {0, 1}, {3, -0.5}}}, {"tangents", {{1.5, 4.5}, {3, 0}, {1.5, -3}}}, {"t", 0.5}}},
         {N_("Wave (5 points)"),
          {{"points", {{-4, 0}, {-2, 1.5}, {0, 0}, {2, -1.5}, {4, 0}}},
           {"tangents", {{2, 3}, {2, 0}, {2, -3}, {2, 0}, {2, 3}}},
           {"t", 1.5}}},
         {N_("Loop (long tangents)"), {{"points", {{-1, 0}, {1, 0}}}, {"tangents", {{8, 8}, {8, -8}}}, {"t", 0.5}}},
         {N_("Zero tangent: C1 with a corner"),
          {{"points", {{-3, 0}, {0, 2}, {3, 0}}}, {"tangents", {{2, 3}, {0, 0}, {2, -3}}}, {"t", 1.0}}}},
        {{"tangents", N_("Tangent handles mᵢ (drawn at 1/3)"), 'a', true},
         {"point", N_("Point p(t) and velocity p'(t)/3"), 't', true},
         {"segments", N_("Colour each segment"), 's', false},
         {"bezier", N_("Bezier control points per segment"), 'c', false}}};
}

}  // namespace

SPLINELAB_REGISTER_DEMO(HermiteDemo, describe);
SPLINELAB_USE_EXERCISE_SUPPORT(curve_scene_support);

}  // namespace splinelab::ui
