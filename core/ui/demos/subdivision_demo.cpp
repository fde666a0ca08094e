// Subdivision curves: a control polygon and a refinement rule, applied level
// after level (Chaikin corner cutting, the cubic B-spline rule, the
// four-point scheme, Lane-Riesenfeld of degree d), and the limit they
// converge to. Each level is drawn, older ones fainter; the newest level's
// edge points (cut from an edge) and vertex points (old points moved) are
// coloured apart.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "exercise/scene_support.hpp"
#include "i18n/catalog.hpp"
#include "i18n/translate.hpp"
#include "state/scene_equality.hpp"
#include "ui/curve_demo.hpp"
#include "ui/handles.hpp"
#include "ui/legend.hpp"
#include "ui/scene_demo.hpp"
#include "ui/demos/subdivision_levels.hpp"
#include "ui/tessellate.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

using P = glm::dvec2;
using Scene = state::SubdivisionScene<P>;

enum Overlay : std::size_t { polygon, levels, points, limit, legend };

// [SECTION] limits of what is drawn

constexpr double kStepSeconds = 0.9;
// Edge and vertex points are marked up to this many; beyond, they would merge.
constexpr std::size_t kMaxMarkedPoints = 4096;

// Pink in both themes: apart from the control points, the polygons and the
// edge/vertex colours.
ImU32 limit_color(const Theme& th) { return th.series_color(th.dark ? 6 : 3); }

class SubdivisionDemo final : public SceneDemo<Scene> {
public:
    SubdivisionDemo() {
        doc_.points = {{-3.0, -1.5}, {-2.5, 1.5}, {0.0, 2.5}, {2.5, 1.5}, {3.0, -1.5}, {0.0, -0.5}};
        doc_.rule = SubdivisionRule::chaikin();
        doc_.levels = 3;
        doc_.closed = true;
        SubdivisionRule& r = doc_.rule;
        const auto scheme_is = [&r](SubdivisionScheme s) { return [&r, s] { return r.scheme == s; }; };
        add_control({"scheme", N_("Scheme"), ControlKind::menu, 0, 1, 0,
                     {N_("Chaikin"), N_("Cubic B-spline"), N_("Four-point"), N_("Lane-Riesenfeld")},
                     N_("The refinement rule.")},
                    [&r] { return double(static_cast<int>(r.scheme)); },
                    [&r](double v) {
                        r.scheme = static_cast<SubdivisionScheme>(static_cast<int>(v));
                        if (r.scheme == SubdivisionScheme::lane_riesenfeld) r.degree = 3;
                        state::normalize_rule(r);
                    });
        bind({"degree", N_("degree d"), ControlKind::integer, min_lane_riesenfeld_degree, max_lane_riesenfeld_degree, 1,
              {}, N_("Lane-Riesenfeld: how often neighbours are averaged.")},
             r.degree)
            .enabled = scheme_is(SubdivisionScheme::lane_riesenfeld);
        bind({"tension", N_("tension w"), ControlKind::slider, 0, max_four_point_tension - 1e-4, 0.001, {},
              N_("Four-point: 0 keeps the polygon, 1/16 is the classic choice."), 0, "%.4f"},
             r.tension)
            .enabled = scheme_is(SubdivisionScheme::four_point);
        add_button("tension_classic", "w = 1/16", N_("The classic four-point tension."), 0,
                   scheme_is(SubdivisionScheme::four_point), [&r] { r.tension = 1.0 / 16.0; });
        bind({"closed", N_("Closed polygon"), ControlKind::checkbox, 0, 1, 0, {}, N_("Joins the last point to the first.")},
             &Scene::closed);
        add_button("level_back", N_("One level back"), N_("Shows the previous level."), ',', [this] { return doc_.levels > 0; },
                   [this] { level_step(-1); });
        add_button("level_deeper", N_("One level deeper"), N_("Refines once more."), '.',
                   [this] { return doc_.levels < kMaxSubdivisionLevel; }, [this] { level_step(+1); });
        add_control({"step", N_("Step through the levels"), ControlKind::checkbox, 0, 1, 0, {},
                     N_("One level deeper every 0.9 s, starting over after the deepest."), 's'},
                    [this] { return playing_ ? 1.0 : 0.0; },
                    [this](double v) {
                        playing_ = v != 0.0;
                        step_timer_ = 0.0;
                    });
    }

    void advance(double dt) override {
        if (!playing_) return;
        step_timer_ += dt;
        if (step_timer_ < kStepSeconds) return;
        step_timer_ = 0.0;
        // Step one level deeper; after the deepest level that can be drawn, start over at 0.
        const SubdivisionLevels& d = built();
        const int top = d.error.empty() && !d.guard_note.empty() ? d.shown : kMaxSubdivisionLevel;
        doc_.levels = doc_.levels >= top ? 0 : doc_.levels + 1;
    }

    void panel(Canvas& canvas, const Overlays&) override {
        const std::string level =
            i18n::format(i18n::tr("Level {level} of {count}"), {{"level", doc_.levels}, {"count", kMaxSubdivisionLevel}});
        fitting_text(level);
        point_editing_hint();
        const SubdivisionLevels& d = built();
        if (!d.error.empty()) return;
        const auto& lv = d.levels[std::size_t(d.shown)];
        const auto edges = static_cast<std::size_t>(std::count(lv.is_edge_point.begin(), lv.is_edge_point.end(), true));
        const std::size_t count = lv.points.size(), vertices = count - edges;
        const std::string shown = i18n::format(
            i18n::trn("Level {level}: {count} point", "Level {level}: {count} points", count),
            {{"level", d.shown}, {"count", count}});
        fitting_text(shown);
        if (d.shown > 0) {
            const Theme& th = canvas.theme();
            const std::string edge_text = i18n::format(
                i18n::trn("  ● {count} edge point", "  ● {count} edge points", edges), {{"count", edges}});
            const std::string vertex_text = i18n::format(
                i18n::trn("  ● {count} vertex point", "  ● {count} vertex points", vertices), {{"count", vertices}});
            fitting_text_colored(th.series_color(0), edge_text);
            fitting_text_colored(th.series_color(2), vertex_text);
            if (count > kMaxMarkedPoints) {
                const std::string dense =
                    i18n::format(i18n::trn("  (too dense to mark: more than {count} point)",
                                           "  (too dense to mark: more than {count} points)", kMaxMarkedPoints),
                                 {{"count", kMaxMarkedPoints}});
                fitting_text(dense, true);
            }
        }
        ImGui::PushTextWrapPos(0.0f);
        fitting_text(limit_curve().note, true);
        ImGui::PopTextWrapPos();
    }

    void draw(Canvas& canvas, const Overlays& ov) override {
        editor_.update(canvas, doc_.points, {true, true, 1, doc_.closed, 0.0});
        // Screen-adaptive: a few pixels per sample along the polygon.
        const int spans = static_cast<int>(std::max<std::size_t>(1, doc_.points.size()));
        per_span_ = std::clamp(samples_for_polygon(canvas.view(), doc_.points, 3.0, 8, 1 << 20) / spans + 1, 4, 128);
        const SubdivisionLevels& d = built();
        if (ov[polygon] || !d.error.empty()) canvas.control_polygon(doc_.points, doc_.closed, 1.5f);
        if (!d.error.empty()) {
            canvas.notice(d.error);
        } else {
            draw_levels(canvas, ov, d);
            if (!d.guard_note.empty()) canvas.notice(d.guard_note);
        }
        // The legend under the handles: where it cannot keep clear of them
        // (a large ui scale on a small canvas), the points stay visible.
        if (d.error.empty() && ov[legend]) draw_legend(canvas, ov, d);
        draw_handles(canvas, doc_.points, editor_);
    }

    std::vector<P> handles(const Overlays&) const override { return doc_.points; }

private:
    Result<Scene> read(const state::Json& fields) const override {
        auto parsed = read_curve_fields<Scene>("subdivision", fields);
        if (!parsed) return parsed.failure();
        Scene scene = std::move(parsed).value();
        // Too few points for the rule loads, and the canvas says so.
        state::normalize_rule(scene.rule);
        return scene;
    }
    std::string shown_otherwise(const state::Json& fields) const override { return plane_notice(fields); }
    state::Json write(const Scene& s) const override { return write_curve_fields(s); }

    void level_step(int direction) { doc_.levels = std::clamp(doc_.levels + direction, 0, kMaxSubdivisionLevel); }

    const SubdivisionLevels& built() {
        // The levels' notices are text in the active locale: a new catalog rebuilds them.
        if (catalog_ != &i18n::active()) {
            catalog_ = &i18n::active();
            levels_.clear();
            limit_.clear();
        }
        return levels_.get(doc_, [this](const Scene& s) {
            limit_.clear();  // sampled from the old curve
            return build_levels(s);
        });
    }
    // Only called when built() has a curve.
    const SubdivisionLimit& limit_curve() {
        const SubdivisionLevels& d = built();
        return limit_.get(per_span_, [&](int n) { return d.curve ? build_limit(*d.curve, doc_, n) : SubdivisionLimit{}; });
    }

    void draw_levels(Canvas& canvas, const Overlays& ov, const SubdivisionLevels& d) {
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        const int shown = d.shown;
        const SubdivisionLimit& lim = limit_curve();
        if (ov[limit] && lim.points.size() > 1)
            canvas.polyline(thinned(canvas.view(), lim.points), with_alpha(limit_color(th), 0.7f), 6.0f * s, doc_.closed);
        for (int k = 1; ov[levels] && k < shown; ++k) {
            // Older levels fainter: level k of `shown` at opacity 0.2 .. 0.6.
            const float a = 0.2f + 0.4f * float(k) / float(shown);
            canvas.polyline(thinned(canvas.view(), d.levels[std::size_t(k)].points), with_alpha(th.polygon, a), 1.5f * s,
                            doc_.closed);
        }
        const auto& current = d.levels[std::size_t(shown)];
        if (shown > 0) canvas.polyline(thinned(canvas.view(), current.points), th.curve, 2.0f * s, doc_.closed);
        if (!ov[points] || shown == 0 || current.points.size() > kMaxMarkedPoints) return;
        // Dots shrink as the level fills up, so the polygon stays visible between them.
        double length = 0.0;
        for (std::size_t i = 1; i < current.points.size(); ++i)
            length += glm::length(current.points[i] - current.points[i - 1]);
        const double spacing_px = length * canvas.view().pixels_per_unit() / double(current.points.size());
        const float r = static_cast<float>(std::clamp(0.28 * spacing_px, 1.5 * s, 3.5 * s));
        for (std::size_t i = 0; i < current.points.size(); ++i)
            canvas.point(current.points[i], r, current.is_edge_point[i] ? th.series_color(0) : th.series_color(2),
                         th.background);
    }

    void draw_legend(Canvas& canvas, const Overlays& ov, const SubdivisionLevels& d) {
        const Theme& th = canvas.theme();
        std::vector<LegendRow> rows;
        if (ov[points] && d.shown > 0 && d.levels[std::size_t(d.shown)].points.size() <= kMaxMarkedPoints) {
            rows.push_back({i18n::tr("edge point (new)"), th.series_color(0), true});
            rows.push_back({i18n::tr("vertex point (old, moved)"), th.series_color(2), true});
        }
        if (d.shown > 0)
            rows.push_back({i18n::format(i18n::tr("level {level}"), {{"level", d.shown}}), th.curve, false});
        if (ov[levels] && d.shown > 1) rows.push_back({i18n::tr("earlier levels"), with_alpha(th.polygon, 0.5f), false});
        if (ov[limit])
            rows.push_back({limit_curve().exact ? i18n::tr("limit curve") : i18n::tr("limit (approximated)"),
                            limit_color(th), false});
        ui::draw_legend(canvas, rows, doc_.points);  // the shared card, not this member
    }

    Cached<Scene, SubdivisionLevels> levels_;
    Cached<int, SubdivisionLimit> limit_;
    int per_span_ = 16;  // limit samples per span, from the canvas (see draw)
    const i18n::Catalog* catalog_ = nullptr;  // the one levels_ and limit_ were worded in
    double step_timer_ = 0.0;
};

DemoDescriptor describe() {
    const state::Json square = {{-2, -2}, {-2, 2}, {2, 2}, {2, -2}};
    const state::Json zigzag = {{-3.5, -1}, {-2, 1.5}, {-0.5, -1}, {1, 1.5}, {2.5, -1}, {3.5, 1}};
    const state::Json star = {{0, 3},    {0.8, 0.9},   {2.9, 0.9},   {1.2, -0.4}, {1.8, -2.4},
                              {0, -1.2}, {-1.8, -2.4}, {-1.2, -0.4}, {-2.9, 0.9}, {-0.8, 0.9}};
    return {
        "subdivision",
        N_("Subdivision curves"),
        N_("Chaikin, the cubic B-spline rule, four-point and Lane-Riesenfeld, level by level"),
        80,
        N_("Subdivision defines a smooth curve by a rule instead of a formula: refine the control polygon, "
        "refine the result again, and the polygons converge. Each level doubles the points. Edge points are "
        "new points made from an edge; vertex points are old points moved to a new place.\n\n"
        "Chaikin cuts every corner: each edge pᵢpᵢ₊₁ gives ¾pᵢ + ¼pᵢ₊₁ and ¼pᵢ + ¾pᵢ₊₁. The limit is the "
        "quadratic B-spline of the polygon.\n"
        "Cubic B-spline rule: edge point eᵢ = ½(pᵢ + pᵢ₊₁), vertex point vᵢ = (pᵢ₋₁ + 6pᵢ + pᵢ₊₁)/8; the "
        "limit is the uniform cubic B-spline (C²).\n"
        "Four-point: old points stay, and eᵢ = (½ + w)(pᵢ + pᵢ₊₁) − w(pᵢ₋₁ + pᵢ₊₂). The curve passes "
        "through every control point; w = 1/16 is the classic choice, w = 0 keeps the polygon. Its limit "
        "has no closed formula.\n"
        "Lane-Riesenfeld of degree d: double every point, then average neighbours d times; the limit is "
        "the uniform B-spline of degree d (d = 2 is Chaikin, d = 3 the cubic rule).\n\n"
        "Open polygons keep their two end points at every level."),
        // TRANSLATORS: LaTeX; translate only the words inside \text{...}.
        {N_(R"(\text{Chaikin: } Q_{2i} = \tfrac{3}{4} P_i + \tfrac{1}{4} P_{i+1},\qquad Q_{2i+1} = \tfrac{1}{4} P_i + \tfrac{3}{4} P_{i+1})"),
         // TRANSLATORS: LaTeX; translate only the words inside \text{...}.
         N_(R"(\text{cubic: } E_i = \tfrac{1}{2} (P_i + P_{i+1}),\qquad V_i = \tfrac{1}{8} (P_{i-1} + 6 P_i + P_{i+1}))"),
         // TRANSLATORS: LaTeX; translate only the words inside \text{...}.
         N_(R"(\text{four-point: } Q_{2i+1} = \left(\tfrac{1}{2} + w\right)(P_i + P_{i+1}) - w\,(P_{i-1} + P_{i+2}),\qquad w = \tfrac{1}{16})")},
        {{N_("Chaikin: cutting the corners of a square"),
          {{"points", square}, {"scheme", "chaikin"}, {"levels", 3}, {"closed", true}}},
         {N_("Cubic B-spline rule: open zigzag"),
          {{"points", zigzag}, {"scheme", "cubic-bspline"}, {"levels", 2}, {"closed", false}}},
         {N_("Four-point: a star through its points"),
          {{"points", star}, {"scheme", "four-point"}, {"tension", 0.0625}, {"levels", 4}, {"closed", true}}},
         {N_("Four-point, w = 0: the polygon itself"),
          {{"points", star}, {"scheme", "four-point"}, {"tension", 0.0}, {"levels", 3}, {"closed", true}}},
         {N_("Lane-Riesenfeld d = 5: very smooth, far from the points"),
          {{"points", star}, {"scheme", "lane-riesenfeld"}, {"degree", 5}, {"levels", 4}, {"closed", true}}},
         {N_("Lane-Riesenfeld d = 1: midpoints only"),
          {{"points", square}, {"scheme", "lane-riesenfeld"}, {"degree", 1}, {"levels", 2}, {"closed", true}}}},
        {{"polygon", N_("Control polygon (level 0)"), 'p', true},
         {"levels", N_("Earlier levels, fading"), 'l', true},
         {"points", N_("Edge and vertex points"), 'e', true},
         {"limit", N_("Limit curve"), 'c', true},
         {"legend", N_("Legend on the canvas"), 'k', true}}};
}

}  // namespace

SPLINELAB_REGISTER_DEMO(SubdivisionDemo, describe);
SPLINELAB_USE_EXERCISE_SUPPORT(curve_scene_support);

}  // namespace splinelab::ui
