// Natural (C2) cubic spline interpolation, open and closed: one tridiagonal
// solve for all knot tangents, so the curve is C2 everywhere and every segment
// depends on every point. The demo makes both visible: a curvature plot that
// is continuous across the knots, and segments shaded by how much a drag
// changed them.
#include <algorithm>
#include <cstdio>
#include <iterator>
#include <utility>

#include <imgui.h>

#include "exercise/scene_support.hpp"
#include "i18n/translate.hpp"
#include "math/natural_cubic.hpp"
#include "state/scene_equality.hpp"
#include "ui/curve_demo.hpp"
#include "ui/demos/interpolating_spline.hpp"
#include "ui/demos/spline_change.hpp"
#include "ui/demos/spline_curvature.hpp"
#include "ui/handles.hpp"
#include "ui/scene_demo.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

using P = glm::dvec2;
using Scene = state::NaturalCubicScene<P>;

enum Overlay : std::size_t { polygon, locality, comb };

constexpr EndCondition kConditions[] = {EndCondition::Natural, EndCondition::Clamped, EndCondition::Closed,
                                        EndCondition::NotAKnot};
constexpr const char* kConditionNames[] = {N_("natural"), N_("clamped"), N_("closed"), N_("not-a-knot")};
constexpr Parameterization kParameterizations[] = {Parameterization::Uniform, Parameterization::ChordLength};

// The notice for fewer points than a boundary needs, in kConditions' order:
// one whole sentence per boundary, so a translation may inflect its name.
constexpr const char* kTooFewPoints[] = {
    N_("The natural boundary needs at least {count} points: double-click to add one."),
    N_("The clamped boundary needs at least {count} points: double-click to add one."),
    N_("The closed boundary needs at least {count} points: double-click to add one."),
    N_("The not-a-knot boundary needs at least {count} points: double-click to add one."),
};

std::string too_few_points_notice(EndCondition c) {
    return i18n::format(i18n::tr(kTooFewPoints[choice_index(kConditions, c)]), {{"count", minimum_points(c)}});
}

Result<HermiteSpline2> build(const Scene& s) {
    if (!s.params.empty()) return natural_cubic_spline(s.points, s.params, s.ends);
    return natural_cubic_spline(s.points, s.parameterization, s.ends);
}

template <bool StartsClosed>
class NaturalCubicDemo final : public SceneDemo<Scene> {
public:
    static constexpr const char* kId = StartsClosed ? "natural-cubic-closed" : "natural-cubic";

    NaturalCubicDemo() {
        doc_.points = StartsClosed ? std::vector<P>{{-3, 0}, {-1.5, 2}, {1, 2.2}, {3, 0.5}, {2, -2}, {-1, -1.8}}
                                   : std::vector<P>{{-4, -1}, {-2.5, 1.5}, {-0.5, 0.5}, {1, 2}, {2.5, -0.5}, {4, 1}};
        if (StartsClosed) doc_.ends.condition = EndCondition::Closed;
        declare_handles({{"P", N_("data point"), [this](const Overlays&) { return doc_.points.size(); }},
                         {"m", N_("end tangent handle"), {}}});
        add_control({"boundary", N_("Boundary condition"), ControlKind::choice, 0, 1, 0,
                     {std::begin(kConditionNames), std::end(kConditionNames)},
                     N_("The two conditions a spline through the points still needs."), 'n'},
                    [this] { return double(choice_index(kConditions, doc_.ends.condition)); },
                    [this](double v) { set_condition(kConditions[static_cast<int>(v)]); });
        add_control({"parameterization", N_("Parameterisation"), ControlKind::choice, 0, 1, 0,
                     {N_("uniform"), N_("chord length")}, N_("Knot intervals of 1, or as long as the chords."), 'u'},
                    [this] {  // -1: explicit parameters from the state
                        return doc_.params.empty() ? double(choice_index(kParameterizations, doc_.parameterization)) : -1.0;
                    },
                    [this](double v) {
                        doc_.parameterization = kParameterizations[static_cast<int>(v)];
                        doc_.params.clear();
                    });
        add_button("computed_params", N_("Use uniform/chord length instead"),
                   N_("Drops the explicit parameters of the state."), 0,
                   [this] { return !doc_.params.empty(); }, [this] { doc_.params.clear(); });
    }

    void panel(Canvas& canvas, const Overlays&) override {
        if (!doc_.params.empty()) fitting_text(i18n::tr("Explicit parameters from the state."), true);
        point_editing_hint();
        const BuiltSpline& b = built();
        if (!b.spline) return;
        spline_summary(doc_.points.size(), b);
        change_summary(change_, editor_.active() >= 0);
        ImGui::Spacing();
        const int hot = editor_.active() >= 0 ? editor_.active() : editor_.hovered();
        curvature_plot(*b.spline, closed(), hot, canvas.theme(), canvas.ui_scale());
    }

    void draw(Canvas& canvas, const Overlays& ov) override {
        const bool clamped = doc_.ends.condition == EndCondition::Clamped && doc_.points.size() >= 2;
        edit(canvas, clamped);
        const BuiltSpline& b = built();
        if (ov[polygon]) canvas.control_polygon(doc_.points, closed());
        if (!b.spline) {
            canvas.notice(notice(b.spline.failure()));
            draw_points(canvas, false);
            return;
        }
        if (ov[locality]) draw_spline_change(canvas, b, change_, editor_.active() >= 0);
        else draw_spline_segments(canvas, b);
        if (ov[comb]) draw_curvature_comb(canvas, *b.spline, doc_.points);
        draw_points(canvas, clamped);
    }

    // The points, then (clamped) the tips of the two end-tangent handles,
    // drawn where the end segments' inner Bezier points lie: p ± h m / 3.
    std::vector<P> handles(const Overlays&) const override {
        std::vector<P> h = doc_.points;
        const std::size_t n = h.size();
        if (doc_.ends.condition == EndCondition::Clamped && n >= 2) {
            h.push_back(doc_.points[0] + doc_.ends.start_tangent * end_interval(false) / 3.0);
            h.push_back(doc_.points[n - 1] + doc_.ends.end_tangent * end_interval(true) / 3.0);
        }
        return h;
    }

    std::optional<PiecewiseCurve<P>> inspected_curve() const override { return inspect_curve(doc_, 2); }

private:
    Result<Scene> read(const state::Json& fields) const override {
        // Fewer points than the boundary needs loads, and the canvas says so.
        return read_curve_fields<Scene>(kId, fields);
    }
    std::string shown_otherwise(const state::Json& fields) const override { return plane_notice(fields); }
    state::Json write(const Scene& s) const override { return write_curve_fields(s); }
    void loaded() override { SceneDemo::loaded(); change_.clear(); }

    bool closed() const { return doc_.ends.condition == EndCondition::Closed; }

    // A change that is not a drag of the same configuration (same count,
    // same boundary) ends the locality view. The cache is filled from const
    // handles() too: filling it does not change the demo.
    const BuiltSpline& built() const {
        return cache_.get(doc_, [this](const Scene& s) {
            const std::pair<std::size_t, EndCondition> shape{s.points.size(), s.ends.condition};
            if (!(shape == shape_ && editor_.active() >= 0)) change_.clear();
            shape_ = shape;
            return built_spline(build(s));
        });
    }

    // One editor for the points and (clamped) the two tangent handles.
    void edit(Canvas& canvas, bool clamped) {
        const std::size_t n = doc_.points.size();
        std::vector<P> h = handles({});
        const BuiltSpline& before = built();  // not rebuilt until the next built(): the curve before this edit
        const bool was_dragging = editor_.active() >= 0;
        const EditEvents ev = editor_.update(canvas, h, {true, true, 2 + (clamped ? 2u : 0u), closed(), 0.0});
        if (ev.added >= 0) {
            const P world = h[std::size_t(ev.added)];
            const std::size_t at = PointEditor::insertion_index(canvas, doc_.points, world, closed());
            doc_.points.insert(doc_.points.begin() + std::ptrdiff_t(at), world);
            doc_.params.clear();  // explicit parameters no longer match
            editor_.select(static_cast<int>(at));
        } else if (ev.deleted >= 0 && std::size_t(ev.deleted) < n) {
            doc_.points.erase(doc_.points.begin() + ev.deleted);
            doc_.params.clear();
        } else if (ev.moved && editor_.active() >= 0) {
            const std::size_t a = std::size_t(editor_.active());
            if (a < n) doc_.points[a] = h[a];
            else if (a == n) doc_.ends.start_tangent = (h[a] - doc_.points[0]) * 3.0 / end_interval(false);
            else doc_.ends.end_tangent = (h[a] - doc_.points[n - 1]) * 3.0 / end_interval(true);
        }
        if (editor_.active() < 0) return;
        if (!was_dragging && before.spline) change_.take_baseline(*before.spline);
        const BuiltSpline& now = built();
        if (now.spline) change_.measure(*now.spline, doc_.points, 1.0 / canvas.view().pixels_per_unit());
        else change_.clear();
    }

    // h of the first (or last) segment, for the clamped handles; 1 without a curve.
    double end_interval(bool last) const {
        const BuiltSpline& b = built();
        if (!b.spline || b.spline->params().size() < 2) return 1.0;
        const auto& u = b.spline->params();
        return last ? u[u.size() - 1] - u[u.size() - 2] : u[1] - u[0];
    }

    void set_condition(EndCondition c) {
        if (c == doc_.ends.condition) return;
        const BuiltSpline& b = built();
        if (c == EndCondition::Clamped) {
            // Start from the tangents the curve has now, so nothing jumps.
            if (b.spline && !closed()) {
                doc_.ends.start_tangent = b.spline->tangents().front();
                doc_.ends.end_tangent = b.spline->tangents().back();
            } else if (doc_.points.size() >= 2) {
                const std::size_t n = doc_.points.size();
                doc_.ends.start_tangent = doc_.points[1] - doc_.points[0];
                doc_.ends.end_tangent = doc_.points[n - 1] - doc_.points[n - 2];
            }
        }
        // Explicit parameters have one more entry when closed.
        if ((c == EndCondition::Closed) != closed()) doc_.params.clear();
        doc_.ends.condition = c;
    }

    std::string notice(const Error& e) const {
        const EndCondition c = doc_.ends.condition;
        if (doc_.points.size() < minimum_points(c)) return too_few_points_notice(c);
        return no_curve_notice(e,
                               i18n::tr("Two neighbouring points coincide, so their chord-length interval is zero. "
                                        "Move one of them, or switch to uniform parameters."),
                               "spline");
    }

    // The points as handles; the clamped end tangents' tips smaller, in the tangent colour.
    void draw_points(Canvas& canvas, bool clamped) const {
        const Theme& th = canvas.theme();
        const std::vector<P> h = handles({});
        const std::size_t n = doc_.points.size();
        draw_handles(canvas, doc_.points, editor_, {"P", 0, h.size(), {8, -8}});
        for (std::size_t i = n; i < h.size(); ++i) {
            const HandleState state = handle_state(editor_, static_cast<int>(i));
            canvas.point(h[i], handle_radius(canvas, state) * 0.8f,
                         state == HandleState::idle ? th.tangent : handle_fill(th, state), th.point_outline);
        }
        if (clamped && h.size() == n + 2) {
            canvas.arrow(doc_.points[0], h[n], th.tangent, 2.0f * canvas.ui_scale());
            canvas.arrow(doc_.points[n - 1], h[n + 1], th.tangent, 2.0f * canvas.ui_scale());
            canvas.label(h[n], "T₀", th.tangent);
            canvas.label(h[n + 1], "T" + subscript(n - 1), th.tangent);
        }
    }

    mutable Cached<Scene, BuiltSpline> cache_;
    mutable std::pair<std::size_t, EndCondition> shape_{0, EndCondition::Natural};  // of the last build
    mutable SplineChange change_;
};

DemoDescriptor describe(const char* id, const char* title, const char* summary, int order) {
    DemoDescriptor d{id, title, summary, order, {}, {}, {}, {}};
    d.overlays = {{"polygon", N_("Data polygon"), 'p', true},
                  {"locality", N_("Shade segments a drag changes"), 'l', true},
                  {"comb", N_("Curvature comb"), 'c', false}};
    d.formulas = {N_(R"(p_{i-1}''(u_i) = p_i''(u_i)\quad\text{at every interior knot})"),
                  R"(h_i\,m_{i-1} + 2(h_{i-1} + h_i)\,m_i + h_{i-1}\,m_{i+1} = 3\,(h_i\,d_{i-1} + h_{i-1}\,d_i),\qquad d_i = \frac{P_{i+1} - P_i}{h_i})",
                  N_(R"(\text{natural: } p''(u_0) = p''(u_n) = 0\qquad \text{clamped: } p'(u_0) = T_0,\ p'(u_n) = T_n)")};
    d.explanation =
        N_("A natural cubic spline asks for more than Catmull-Rom: through every point, and C² at every knot "
        "(equal position, tangent and second derivative). Writing segment i in Hermite form with unknown "
        "knot tangents mᵢ, C¹ holds by construction and C² at each interior knot gives one equation,\n"
        "    hᵢ mᵢ₋₁ + 2(hᵢ₋₁ + hᵢ) mᵢ + hᵢ₋₁ mᵢ₊₁ = 3(hᵢ dᵢ₋₁ + hᵢ₋₁ dᵢ),\n"
        "with hᵢ = uᵢ₊₁ − uᵢ and dᵢ = (pᵢ₊₁ − pᵢ)/hᵢ. That is 4n − 2 conditions for 4n coefficients; the "
        "boundary supplies the last two: natural p'' = 0 at both ends (the draughtsman's wooden spline "
        "runs straight past the last duck), clamped end tangents, closed (the seam is a knot like the "
        "others) or not-a-knot (p''' continuous at the second and second-to-last knots).\n\n"
        "The system is tridiagonal and solved in O(n), but its solution couples everything: drag one "
        "point and every segment moves, most near the point and a little far away (the shading is "
        "logarithmic, so small changes still show). Interpolation and C² cost locality. The curvature "
        "plot shows the C² part: κ bends at the knots but never jumps.");
    const state::Json wave = {{-4, -1}, {-2.5, 1.5}, {-0.5, 0.5}, {1, 2}, {2.5, -0.5}, {4, 1}};
    const state::Json loop = {{-3, 0}, {-1.5, 2}, {1, 2.2}, {3, 0.5}, {2, -2}, {-1, -1.8}};
    const state::Json uneven = {{-4, 0}, {-3.6, 0.6}, {-3.2, 0}, {1, 1.5}, {4, -0.5}};
    d.presets = {{N_("Natural wave"), {{"points", wave}, {"boundary", "natural"}, {"parameterization", "uniform"}}},
                 {N_("Clamped ends"),
                  {{"points", wave}, {"boundary", "clamped"}, {"end_tangents", {{3, 0}, {3, 0}}},
                   {"parameterization", "uniform"}}},
                 {N_("Not-a-knot"), {{"points", wave}, {"boundary", "not-a-knot"}, {"parameterization", "uniform"}}},
                 {N_("Closed loop"), {{"points", loop}, {"boundary", "closed"}, {"parameterization", "uniform"}}},
                 {N_("Closed loop, chord length"),
                  {{"points", loop}, {"boundary", "closed"}, {"parameterization", "chord-length"}}},
                 {N_("Uneven spacing, uniform"), {{"points", uneven}, {"boundary", "natural"}, {"parameterization", "uniform"}}},
                 {N_("Uneven spacing, chord length"),
                  {{"points", uneven}, {"boundary", "natural"}, {"parameterization", "chord-length"}}}};
    return d;
}

DemoDescriptor describe_open() {
    return describe("natural-cubic", N_("Natural cubic splines"),
                    N_("C² interpolation from one tridiagonal solve: smooth curvature, no local control"), 50);
}
DemoDescriptor describe_closed() {
    return describe("natural-cubic-closed", N_("Closed natural cubic splines"),
                    N_("A periodic C² spline through a loop of points: the seam is a knot like any other"), 55);
}

}  // namespace

SPLINELAB_REGISTER_DEMO(NaturalCubicDemo<false>, describe_open);
SPLINELAB_REGISTER_DEMO(NaturalCubicDemo<true>, describe_closed);
SPLINELAB_USE_EXERCISE_SUPPORT(curve_scene_support);

}  // namespace splinelab::ui
