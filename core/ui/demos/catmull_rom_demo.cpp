// Cardinal splines and Catmull-Rom: a Hermite spline whose tangents come from
// the neighbours, m_i = 2s (p_(i+1) - p_(i-1)) / (t_(i+1) - t_(i-1)), with the
// tension s (1/2 is Catmull-Rom), the knot spacing alpha (uniform, centripetal,
// chordal), the end modes and the exact Bezier form of every segment.

#include <imgui.h>

#include "exercise/scene_support.hpp"
#include "i18n/translate.hpp"
#include "math/cardinal.hpp"
#include "state/scene_equality.hpp"
#include "ui/curve_demo.hpp"
#include "ui/demos/interpolating_spline.hpp"
#include "ui/handles.hpp"
#include "ui/scene_demo.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

using P = glm::dvec2;
using Scene = state::CardinalScene<P>;

enum Overlay : std::size_t { polygon, tangents, phantoms, bezier, loops };

constexpr double kAlphas[] = {alpha_uniform, alpha_centripetal, alpha_chordal};

struct Built {  // the spline, and where its segments cross themselves
    BuiltSpline curve;
    std::vector<P> loops;
};

Built build(const Scene& s) {
    Built b{built_spline(cardinal_spline(s.points, s.options)), {}};
    // A loop check per segment costs ~800 edge tests; skip it for huge inputs.
    for (std::size_t i = 0; b.curve.spline && b.curve.bezier.size() <= 400 && i < b.curve.bezier.size(); ++i)
        if (const auto at = segment_self_crossing(b.curve.spline->segment(i))) b.loops.push_back(*at);
    return b;
}

class CatmullRomDemo final : public SceneDemo<Scene> {
public:
    CatmullRomDemo() {
        // Steep end segments keep the reflected phantoms inside the fitted view.
        doc_.points = {{-4, -0.5}, {-3.6, 1.3}, {-1.2, 0.3}, {1, 1.8}, {3.7, -0.5}, {4, 1.2}};
        declare_handles({{"P", N_("data point"), {}}});
        CardinalOptions& o = doc_.options;
        bind({"tension", N_("tension s"), ControlKind::slider, -0.5, 1.5, 0.01, {},
              N_("Scales every tangent: ½ is Catmull-Rom, 0 gives corners."), 0, "%.2f"}, o.tension);
        add_button("catmull-rom", "s = ½", N_("Back to Catmull-Rom."), 0, {}, [&o] { o.tension = 0.5; });
        add_control({"spacing", N_("Knot spacing tᵢ₊₁ − tᵢ = |pᵢ₊₁ − pᵢ|^α"), ControlKind::choice, 0, 1, 0,
                     {N_("uniform"), N_("centripetal"), N_("chordal")}, N_("α = 0, ½ or 1."), 'k'},
                    [&o] { return double(choice_index(kAlphas, o.alpha)); },
                    [&o](double v) { o.alpha = kAlphas[static_cast<int>(v)]; });
        bind({"alpha", "α", ControlKind::slider, 0, 1, 0.01, {}, N_("The knot spacing's exponent."), 0, "%.2f"}, o.alpha);
        add_control({"tangent_rule", N_("tangent rule"), ControlKind::menu, 0, 1, 0,
                     {N_("chord difference"), N_("Barry-Goldman")},
                     N_("How a tangent uses non-uniform knots; with uniform knots both agree."), 'r'},
                    [&o] { return o.tangent_rule == TangentRule::BarryGoldman ? 1.0 : 0.0; },
                    [&o](double v) { o.tangent_rule = v != 0.0 ? TangentRule::BarryGoldman : TangentRule::ChordDifference; });
        bind({"closed", N_("closed curve"), ControlKind::checkbox, 0, 1, 0, {}, N_("Joins the last point to the first."),
              'o'},
             o.closed);
        bind({"end", N_("ends"), ControlKind::menu, 0, 1, 0,
              {N_("tangent guides"), N_("duplicate ends"), N_("reflect ends")},
              N_("What stands in for the missing neighbour of an end point."), 'n'}, o.end_mode)
            .enabled = [&o] { return !o.closed; };
    }

    void panel(Canvas& canvas, const Overlays&) override {
        const CardinalOptions& o = doc_.options;
        const bool catmull_rom = o.tension == 0.5;
        const std::string kind =
            i18n::format(catmull_rom ? i18n::tr("s = {tension}: Catmull-Rom spline") : i18n::tr("s = {tension}: cardinal spline"),
                         {{"tension", format_cell(o.tension, "%.2f")}});
        fitting_text(kind);
        if (!catmull_rom) {
            const char* how = o.tension == 0.0 ? i18n::tr("(zero tangents: corners)")
                              : o.tension < 0.5 ? i18n::tr("(tighter)")
                                                : i18n::tr("(looser)");
            same_line_if_fits(ImGui::CalcTextSize(how).x);
            fitting_text(how, true);
        }
        if (o.alpha == 0.0) fitting_text(i18n::tr("With uniform knots both tangent rules agree."), true);
        point_editing_hint();
        const Built& b = built();
        spline_summary(doc_.points.size(), b.curve);
        if (!b.curve.spline) return;
        if (b.loops.empty()) {
            fitting_text(i18n::tr("No segment crosses itself."));
        } else {
            const std::size_t count = b.loops.size();
            const std::string text = i18n::format(
                i18n::trn("{count} segment loops back over itself.", "{count} segments loop back over themselves.", count),
                {{"count", count}});
            fitting_text_colored(canvas.theme().marker, text);
        }
    }

    void draw(Canvas& canvas, const Overlays& ov) override {
        editor_.update(canvas, doc_.points, {true, true, 2, doc_.options.closed, 0.0});
        const Theme& th = canvas.theme();
        const float sc = canvas.ui_scale();
        if (ov[polygon]) canvas.control_polygon(doc_.points, doc_.options.closed);
        const Built& b = built();
        if (!b.curve.spline) {
            canvas.notice(notice(b.curve.spline.failure()));
            draw_points(canvas);
            return;
        }
        if (ov[phantoms]) draw_phantoms(canvas);
        draw_spline_segments(canvas, b.curve);
        if (ov[bezier]) {
            // b1 = pᵢ + hᵢ mᵢ / 3 and b2 = pᵢ₊₁ − hᵢ mᵢ₊₁ / 3: the exact Bezier form.
            const ImU32 c = th.series_color(2);
            for (const auto& q : b.curve.bezier)
                for (std::size_t k : {1u, 2u}) {
                    canvas.polyline({q[k == 1 ? 0 : 3], q[k]}, c, 1.2f * sc);
                    canvas.point(q[k], 3.5f * sc, c, th.point_outline);
                }
        }
        if (ov[tangents]) draw_tangents(canvas, *b.curve.spline);
        for (std::size_t i = 0; ov[loops] && i < b.loops.size(); ++i) {
            canvas.point(b.loops[i], 3.0f * sc, th.marker, th.marker);
            canvas.label(b.loops[i], i18n::trc("a segment that crosses itself", "loop"), th.marker, {16, 12});
        }
        draw_points(canvas);
    }

    std::vector<P> handles(const Overlays&) const override { return doc_.points; }

    std::optional<PiecewiseCurve<P>> inspected_curve() const override { return inspect_curve(doc_, 2); }

private:
    Result<Scene> read(const state::Json& fields) const override {
        return read_curve_fields<Scene>("catmull-rom", fields);
    }
    std::string shown_otherwise(const state::Json& fields) const override { return plane_notice(fields); }
    state::Json write(const Scene& s) const override { return write_curve_fields(s); }

    const Built& built() { return cache_.get(doc_, build); }

    std::string notice(const Error& e) const {
        const auto& o = doc_.options;
        if (o.closed && doc_.points.size() < 3) return i18n::tr("A closed curve needs at least three points: add one.");
        if (!o.closed && o.end_mode == EndMode::TangentGuides && doc_.points.size() < 4)
            return i18n::tr("With tangent guides the first and last points only steer the ends: add points until "
                            "there are four.");
        return no_curve_notice(e,
                               i18n::tr("Two neighbouring points sit on top of each other, so their knot interval "
                                        "|Δp|^α is zero. Move one of them, or use uniform spacing (α = 0)."),
                               "curve");
    }

    // mᵢ times a third of the average neighbouring knot interval: in the
    // uniform case the arrow is s (pᵢ₊₁ − pᵢ₋₁) / 3 and ends on the next
    // segment's Bezier point b₁.
    void draw_tangents(Canvas& canvas, const HermiteSpline2& spline) const {
        const auto& pts = spline.points();
        const auto& tan = spline.tangents();
        const auto& u = spline.params();
        const bool closed = doc_.options.closed;
        const std::size_t count = closed ? pts.size() - 1 : pts.size();  // closed: the last point is the first
        const std::size_t m = pts.size() - 1;
        for (std::size_t i = 0; i < count; ++i) {
            const double before = i > 0 ? u[i] - u[i - 1] : closed ? u[m] - u[m - 1] : -1.0;
            const double after = i < m ? u[i + 1] - u[i] : -1.0;
            const double span = before < 0 ? after : after < 0 ? before : 0.5 * (before + after);
            canvas.arrow(pts[i], pts[i] + tan[i] * (span / 3.0), canvas.theme().tangent, 2.0f * canvas.ui_scale());
        }
    }

    // The phantoms the math library stands in for the missing neighbours.
    void draw_phantoms(Canvas& canvas) const {
        const auto& o = doc_.options;
        const auto& p = doc_.points;
        if (o.closed || o.end_mode == EndMode::TangentGuides || p.size() < 2) return;
        const Theme& th = canvas.theme();
        const float sc = canvas.ui_scale();
        const std::size_t n = p.size();
        const bool reflect = o.end_mode == EndMode::Reflect;
        const P ends[2][2] = {{p[0], p[1]}, {p[n - 1], p[n - 2]}};  // the end point and its neighbour
        const std::string names[2] = {"P₋₁", "P" + std::to_string(n)};
        for (std::size_t e = 0; e < 2; ++e) {
            const P end = ends[e][0], phantom = reflect ? 2.0 * end - ends[e][1] : end;
            if (reflect) {
                canvas.dashed_polyline({phantom, end}, th.muted_text, 1.0f * sc, 4.0f * sc);
                canvas.point(phantom, 4.0f * sc, th.background, th.muted_text);
                canvas.label(phantom, names[e], th.muted_text,
                             e == 0 ? glm::dvec2(8, -8) : glm::dvec2(-14.0 - 9.0 * double(names[e].size()), -6));
            } else {
                canvas.point(phantom, canvas.handle_radius() * 1.8f, th.background, th.muted_text);
                canvas.label(phantom, names[e] + " = P" + std::to_string(e == 0 ? 0 : n - 1), th.muted_text, {10, 14});
            }
        }
    }

    // With tangent guides the end points are hollow: they steer, the curve
    // does not reach them. A point crowding its predecessor gets its name
    // below, so both stay readable.
    void draw_points(Canvas& canvas) const {
        const Theme& th = canvas.theme();
        const bool guides = !doc_.options.closed && doc_.options.end_mode == EndMode::TangentGuides;
        const auto& pts = doc_.points;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const HandleState state = handle_state(editor_, static_cast<int>(i));
            const double gap = i > 0 ? glm::length(canvas.view().to_screen(pts[i]) - canvas.view().to_screen(pts[i - 1]))
                                     : 1e300;
            const bool crowded = gap < 36.0 * double(canvas.ui_scale());
            const glm::dvec2 offset = crowded ? glm::dvec2(8, 30) : glm::dvec2(8, -8);
            const std::string name = "P" + std::to_string(i);
            if (!(guides && (i == 0 || i + 1 == pts.size()))) {
                draw_handle(canvas, pts[i], state, name, offset);
                continue;
            }
            const ImU32 fill = state == HandleState::idle ? th.background : handle_fill(th, state);
            canvas.point(pts[i], handle_radius(canvas, state), fill, th.point);
            canvas.label(pts[i], name, th.muted_text, offset);
        }
    }

    Cached<Scene, Built> cache_;
};

DemoDescriptor describe() {
    const state::Json wave = {{-4, -0.5}, {-3.6, 1.3}, {-1.2, 0.3}, {1, 1.8}, {3.7, -0.5}, {4, 1.2}};
    const state::Json tight = {{0, 0}, {1, 1}, {1.1, 1}, {2, 0}};
    const auto doc = [](const state::Json& pts, double s, double alpha, const char* end, const char* rule,
                        bool closed) {
        return state::Json{{"points", pts}, {"tension", s},         {"alpha", alpha},
                           {"end", end},    {"tangent_rule", rule}, {"closed", closed}};
    };
    return {"catmull-rom",
            N_("Catmull-Rom and cardinal splines"),
            N_("Tangents from the neighbours: tension, knot spacing, end modes and the Bezier form"),
            40,
            N_("A cardinal spline is a Hermite spline that works out its own tangents from the data: at every point "
            "the tangent is parallel to the chord between the two neighbours,\n"
            "    mᵢ = 2s (pᵢ₊₁ − pᵢ₋₁) / (tᵢ₊₁ − tᵢ₋₁).\n"
            "With unit knot spacing this is mᵢ = s (pᵢ₊₁ − pᵢ₋₁), and s = ½ is the Catmull-Rom spline "
            "(the lecture's difference of neighbours). Smaller s tightens the curve (s = 0 gives corners), "
            "larger s loosens it. Each segment depends on four points only, so editing is local; the "
            "curve passes through the points and is C¹, but its second derivative jumps at the joints.\n\n"
            "Knot spacing tᵢ₊₁ − tᵢ = |pᵢ₊₁ − pᵢ|^α: α = 0 uniform, ½ centripetal, 1 chordal. Load the preset "
            "\"Uniform loop\": two close points between far ones give a short segment with long uniform "
            "tangents, and it ties a loop. Centripetal spacing with the Barry-Goldman tangent (the "
            "non-uniform Catmull-Rom of Yuksel et al.) provably never loops or cusps inside a segment, so the "
            "loop presets use that rule. The lecture's chord-difference tangent keeps the chord direction and "
            "only rescales the handles: it also avoids this loop, but without the guarantee, as the preset "
            "\"Centripetal with the chord-difference tangent still loops\" shows (switch the tangent rule to "
            "Barry-Goldman and the loop opens).\n\n"
            "The end points lack a neighbour: either they only guide the end tangents, or a phantom point "
            "is made up by duplicating or reflecting the end. Each segment is exactly a cubic Bezier with "
            "b₁ = pᵢ + hᵢmᵢ/3, b₂ = pᵢ₊₁ − hᵢmᵢ₊₁/3 (hᵢ = tᵢ₊₁ − tᵢ); the tangent arrows are drawn at that third, "
            "so with uniform knots they end on the Bezier points."),
            {N_(R"(m_i = s\,(P_{i+1} - P_{i-1}),\qquad s = \tfrac{1}{2}\ \text{gives Catmull-Rom})"),
             R"(t_{i+1} = t_i + \lVert P_{i+1} - P_i \rVert^{\alpha},\qquad \alpha = 0,\ \tfrac{1}{2},\ 1)",
             R"(m_i = 2s\,\frac{P_{i+1} - P_{i-1}}{t_{i+1} - t_{i-1}})"},
            {{N_("Catmull-Rom wave"), doc(wave, 0.5, 0.0, "reflect", "chord-difference", false)},
             {N_("Uniform loop (α = 0)"), doc(tight, 0.5, 0.0, "reflect", "barry-goldman", false)},
             {N_("Same points, centripetal (α = ½)"), doc(tight, 0.5, 0.5, "reflect", "barry-goldman", false)},
             {N_("Same points, chordal (α = 1)"), doc(tight, 0.5, 1.0, "reflect", "barry-goldman", false)},
             {N_("Centripetal with the chord-difference tangent still loops"),
              doc({{0, 0}, {1.5, 0.9}, {1.2, 0.9}, {-2.7, 1.8}}, 0.5, 0.5, "reflect", "chord-difference", false)},
             {N_("Tight cardinal (s = 0.2)"), doc(wave, 0.2, 0.0, "reflect", "chord-difference", false)},
             {N_("Tangent guides at the ends"), doc(wave, 0.5, 0.0, "tangent-guides", "chord-difference", false)},
             {N_("Closed loop"), doc({{-3, 0}, {-1.5, 2}, {1, 2.2}, {3, 0.5}, {2, -2}, {-1, -1.8}}, 0.5, 0.5, "reflect",
                                 "barry-goldman", true)}},
            {{"polygon", N_("Control polygon"), 'p', true},
             {"tangents", N_("Derived tangents (mᵢ/3)"), 't', true},
             {"phantoms", N_("Phantom end points"), 'e', true},
             {"bezier", N_("Bezier control points per segment"), 'z', false},
             {"loops", N_("Mark looping segments"), 'l', true}}};
}

}  // namespace

SPLINELAB_REGISTER_DEMO(CatmullRomDemo, describe);
SPLINELAB_USE_EXERCISE_SUPPORT(curve_scene_support);

}  // namespace splinelab::ui
