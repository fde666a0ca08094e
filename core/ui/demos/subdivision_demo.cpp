// Subdivision curves: a control polygon and a refinement rule, applied level
// after level (Chaikin corner cutting, the cubic B-spline rule, the
// four-point scheme, Lane-Riesenfeld of degree d), and the limit they
// converge to. Each level is drawn, older ones fainter; the newest level's
// edge points (cut from an edge) and vertex points (old points moved) are
// coloured apart.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "state/curve_scene.hpp"
#include "ui/legacy_demo.hpp"
#include "ui/legend.hpp"
#include "ui/point_editor.hpp"
#include "ui/tessellate.hpp"

namespace splinelab::ui {
namespace {

using P = glm::dvec2;
using Scene = state::SubdivisionScene<P>;

// [SECTION] limits of what is drawn

constexpr int kMaxLevel = 8;
// All levels drawn together stay below this many points, so a frame stays
// fast with a large polygon; deeper levels are refused with a notice.
constexpr std::size_t kMaxDrawnPoints = 200000;
// The refinement that stands in for a limit curve without a closed form.
constexpr std::size_t kMaxApproximationPoints = 40000;
constexpr double kStepSeconds = 0.9;
// Point names are drawn up to this many points; more would bury the picture.
constexpr std::size_t kMaxLabels = 40;
// Edge and vertex points are marked up to this many; beyond, they would merge.
constexpr std::size_t kMaxMarkedPoints = 4096;

bool same_scene(const Scene& a, const Scene& b) {
    return a.points == b.points && a.closed == b.closed && a.levels == b.levels && a.rule.scheme == b.rule.scheme &&
           a.rule.degree == b.rule.degree && a.rule.tension == b.rule.tension;
}

// Degree and tension only mean something for their own scheme; fixing the
// others keeps save -> load -> save identical.
void normalize_rule(SubdivisionRule& rule) {
    if (rule.scheme == SubdivisionScheme::chaikin) rule.degree = 2;
    else if (rule.scheme != SubdivisionScheme::lane_riesenfeld) rule.degree = 3;
    if (rule.scheme != SubdivisionScheme::four_point) rule.tension = 1.0 / 16.0;
}

// Pink in both themes: apart from the control points, the polygons and the
// edge/vertex colours.
ImU32 limit_color(const Theme& th) { return th.series_color(th.dark ? 6 : 3); }

// Deep levels put many points within one pixel; thick anti-aliased lines
// through sub-pixel segments bulge at their joins, so points closer than
// half a pixel to the last kept one are dropped (the last point is kept).
std::vector<P> thinned(const View2D& view, const std::vector<P>& points) {
    const double min_world = 0.5 / view.pixels_per_unit();
    if (points.size() < 3) return points;
    std::vector<P> out;
    out.reserve(points.size());
    out.push_back(points.front());
    for (std::size_t i = 1; i + 1 < points.size(); ++i)
        if (glm::length(points[i] - out.back()) >= min_world) out.push_back(points[i]);
    out.push_back(points.back());
    return out;
}

// [SECTION] the derived levels and limit curve, recomputed when the scene changes

struct Derived {
    Scene scene;  // what this was computed from
    bool valid = false;
    std::string error;  // too few points or another refusal: nothing to draw
    std::vector<SubdivisionLevel<P>> levels;
    int shown = 0;           // deepest level drawn (<= scene.levels)
    std::string guard_note;  // why fewer levels than requested are drawn
    int limit_samples = 0;   // per span; also the cache key of `limit`
    std::vector<P> limit;
    bool limit_exact = false;
    std::string limit_note;
};

class SubdivisionDemo final : public LegacyDemo {
public:
    SubdivisionDemo() { reset(); }

    void reset() {
        scene_ = Scene{};
        scene_.points = {{-3.0, -1.5}, {-2.5, 1.5}, {0.0, 2.5}, {2.5, 1.5}, {3.0, -1.5}, {0.0, -0.5}};
        scene_.rule = SubdivisionRule::chaikin();
        scene_.levels = 3;
        scene_.closed = true;
    }

    void advance(double dt) override {
        if (!playing_) return;
        step_timer_ += dt;
        if (step_timer_ < kStepSeconds) return;
        step_timer_ = 0.0;
        // Step one level deeper; after the deepest level that can be drawn, start over at 0.
        const int top = derived_.valid && derived_.error.empty() && !derived_.guard_note.empty() ? derived_.shown
                                                                                                  : kMaxLevel;
        scene_.levels = scene_.levels >= top ? 0 : scene_.levels + 1;
    }

    void legacy_controls(Canvas& canvas) override {
        static const char* names[] = {"Chaikin", "Cubic B-spline", "Four-point", "Lane-Riesenfeld"};
        int scheme = static_cast<int>(scene_.rule.scheme);
        if (ImGui::Combo("Scheme", &scheme, names, IM_ARRAYSIZE(names))) {
            scene_.rule.scheme = static_cast<SubdivisionScheme>(scheme);
            if (scene_.rule.scheme == SubdivisionScheme::lane_riesenfeld) scene_.rule.degree = 3;
            normalize_rule(scene_.rule);
        }
        if (scene_.rule.scheme == SubdivisionScheme::lane_riesenfeld) {
            ImGui::SliderInt("degree d", &scene_.rule.degree, min_lane_riesenfeld_degree, max_lane_riesenfeld_degree);
            scene_.rule.degree = std::clamp(scene_.rule.degree, min_lane_riesenfeld_degree, max_lane_riesenfeld_degree);
        }
        if (scene_.rule.scheme == SubdivisionScheme::four_point) {
            float w = static_cast<float>(scene_.rule.tension);
            const float w_max = static_cast<float>(max_four_point_tension) - 1e-4f;
            if (ImGui::SliderFloat("tension w", &w, 0.0f, w_max, "%.4f"))
                scene_.rule.tension = std::clamp(static_cast<double>(w), 0.0, double(w_max));
            ImGui::SameLine();
            if (ImGui::SmallButton("1/16")) scene_.rule.tension = 1.0 / 16.0;
        }
        ImGui::Checkbox("Closed polygon", &scene_.closed);

        ImGui::BeginDisabled(scene_.levels <= 0);
        if (ImGui::Button(" - ")) level_step(-1);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("One level back  [,]");
        ImGui::EndDisabled();
        ImGui::SameLine();
        ImGui::Text("Level %d of %d", scene_.levels, kMaxLevel);
        ImGui::SameLine();
        ImGui::BeginDisabled(scene_.levels >= kMaxLevel);
        if (ImGui::Button(" + ")) level_step(+1);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("One level deeper  [.]");
        ImGui::EndDisabled();
        ImGui::SameLine();
        if (ImGui::Button(playing_ ? "Stop [s]" : "Step ▶ [s]")) toggle_playing();
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Step through the levels, one every %.1f s", kStepSeconds);
        ImGui::TextDisabled("Double-click: add, right-click: delete");

        refresh(canvas.view());
        if (!derived_.error.empty()) return;
        const auto& lv = derived_.levels[std::size_t(derived_.shown)];
        const auto edges = static_cast<std::size_t>(std::count(lv.is_edge_point.begin(), lv.is_edge_point.end(), true));
        ImGui::Text("Level %d: %zu points", derived_.shown, lv.points.size());
        if (derived_.shown > 0) {
            ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(canvas.theme().series_color(0)), "  ● %zu edge points",
                               edges);
            ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(canvas.theme().series_color(2)), "  ● %zu vertex points",
                               lv.points.size() - edges);
            if (lv.points.size() > kMaxMarkedPoints)
                ImGui::TextDisabled("  (too dense to mark: more than %zu points)", kMaxMarkedPoints);
        }
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled("%s", derived_.limit_note.c_str());
        ImGui::PopTextWrapPos();
    }

    void legacy_draw(Canvas& canvas) override {
        level_shortcuts();
        EditorOptions opts;
        opts.min_points = 1;
        opts.closed = scene_.closed;
        editor_.update(canvas, scene_.points, opts);
        refresh(canvas.view());

        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        const auto& pts = scene_.points;
        if (show_polygon_ || !derived_.error.empty()) {
            std::vector<P> poly = pts;
            if (scene_.closed && poly.size() > 2) poly.push_back(poly.front());
            canvas.dashed_polyline(poly, th.polygon, 1.5f * s, 5.0f * s);
        }
        if (!derived_.error.empty()) {
            canvas.notice(derived_.error);
        } else {
            draw_levels(canvas);
            if (!derived_.guard_note.empty()) canvas.notice(derived_.guard_note);
        }
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const int idx = static_cast<int>(i);
            const bool hot = idx == editor_.hovered() || idx == editor_.active();
            const float r = canvas.handle_radius() * (hot ? 1.35f : 1.0f);
            canvas.point(pts[i], r, idx == editor_.active() ? th.point_active : hot ? th.point_hover : th.point,
                         th.point_outline);
            if (pts.size() <= kMaxLabels) canvas.label(pts[i], "P" + std::to_string(i), th.text);
        }
        if (derived_.error.empty() && show_legend_) draw_legend(canvas);
    }

    state::Json save_state() const override { return state::curve_scene_fields<P>(state::CurveScene<P>{scene_}); }

    std::string load_state(const state::Json& doc) override {
        auto parsed = state::parse_curve_scene<P>({"subdivision", doc});
        if (!parsed) return parsed.error();
        Scene scene = std::get<Scene>(parsed.value());
        // Too few points for the rule is a state the editor can reach (it
        // shows a notice); an empty polygon is not.
        if (scene.points.empty()) return "\"points\" must hold at least 1 point";
        normalize_rule(scene.rule);
        scene_ = std::move(scene);
        return "";
    }

    OverlayList overlays() override {
        return {{"polygon", "Control polygon (level 0)", 'p', &show_polygon_},
                {"levels", "Earlier levels, fading", 'l', &show_levels_},
                {"points", "Edge and vertex points", 'e', &show_points_},
                {"limit", "Limit curve", 'c', &show_limit_},
                {"legend", "Legend on the canvas", 'k', &show_legend_}};
    }

    std::vector<std::string> formulas() const override {
        return {R"(\text{Chaikin: } Q_{2i} = \tfrac{3}{4} P_i + \tfrac{1}{4} P_{i+1},\qquad Q_{2i+1} = \tfrac{1}{4} P_i + \tfrac{3}{4} P_{i+1})",
                R"(\text{cubic: } E_i = \tfrac{1}{2} (P_i + P_{i+1}),\qquad V_i = \tfrac{1}{8} (P_{i-1} + 6 P_i + P_{i+1}))",
                R"(\text{four-point: } Q_{2i+1} = \left(\tfrac{1}{2} + w\right)(P_i + P_{i+1}) - w\,(P_{i-1} + P_{i+2}),\qquad w = \tfrac{1}{16})"};
    }

    std::string explanation() const override {
        return "Subdivision defines a smooth curve by a rule instead of a formula: refine the control polygon, "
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
               "Open polygons keep their two end points at every level.";
    }

    std::vector<Preset> presets() const override {
        const state::Json square = {{-2, -2}, {-2, 2}, {2, 2}, {2, -2}};
        const state::Json zigzag = {{-3.5, -1}, {-2, 1.5}, {-0.5, -1}, {1, 1.5}, {2.5, -1}, {3.5, 1}};
        const state::Json star = {{0, 3}, {0.8, 0.9}, {2.9, 0.9}, {1.2, -0.4}, {1.8, -2.4},
                                  {0, -1.2}, {-1.8, -2.4}, {-1.2, -0.4}, {-2.9, 0.9}, {-0.8, 0.9}};
        return {{"Chaikin: cutting the corners of a square",
                 {{"points", square}, {"scheme", "chaikin"}, {"levels", 3}, {"closed", true}}},
                {"Cubic B-spline rule: open zigzag",
                 {{"points", zigzag}, {"scheme", "cubic-bspline"}, {"levels", 2}, {"closed", false}}},
                {"Four-point: a star through its points",
                 {{"points", star}, {"scheme", "four-point"}, {"tension", 0.0625}, {"levels", 4}, {"closed", true}}},
                {"Four-point, w = 0: the polygon itself",
                 {{"points", star}, {"scheme", "four-point"}, {"tension", 0.0}, {"levels", 3}, {"closed", true}}},
                {"Lane-Riesenfeld d = 5: very smooth, far from the points",
                 {{"points", star}, {"scheme", "lane-riesenfeld"}, {"degree", 5}, {"levels", 4}, {"closed", true}}},
                {"Lane-Riesenfeld d = 1: midpoints only",
                 {{"points", square}, {"scheme", "lane-riesenfeld"}, {"degree", 1}, {"levels", 2}, {"closed", true}}}};
    }

    std::vector<P> legacy_handles() const override { return scene_.points; }

private:
    // [SECTION] stepping through the levels

    void level_step(int direction) { scene_.levels = std::clamp(scene_.levels + direction, 0, kMaxLevel); }
    void toggle_playing() {
        playing_ = !playing_;
        step_timer_ = 0.0;
    }
    // ',' and '.' (the keys under < and >) step a level; 's' starts or stops the stepping.
    void level_shortcuts() {
        const ImGuiIO& io = ImGui::GetIO();
        if (io.WantTextInput || io.KeyCtrl || io.KeyAlt || io.KeySuper) return;
        for (int i = 0; i < io.InputQueueCharacters.Size; ++i) {
            switch (io.InputQueueCharacters[i]) {
                case ',': level_step(-1); break;
                case '.': level_step(+1); break;
                case 's': toggle_playing(); break;
                default: break;
            }
        }
    }

    // [SECTION] derived data

    void refresh(const View2D& view) {
        if (!derived_.valid || !same_scene(derived_.scene, scene_)) recompute();
        if (derived_.error.empty()) update_limit(view);
    }

    void recompute() {
        derived_ = Derived{};
        derived_.scene = scene_;
        derived_.valid = true;
        auto curve = SubdivisionCurve<P>::create(scene_.points, scene_.closed, scene_.rule);
        if (!curve) {
            const std::size_t need = minimum_points(scene_.rule, scene_.closed);
            char buf[256];
            std::snprintf(buf, sizeof buf,
                          "%s %s subdivision%s needs at least %zu points (it has %zu). Double-click to add points.",
                          scene_.closed ? "Closed" : "Open", scheme_name(scene_.rule.scheme),
                          scene_.rule.scheme == SubdivisionScheme::lane_riesenfeld
                              ? (" of degree " + std::to_string(scene_.rule.degree)).c_str()
                              : "",
                          need, scene_.points.size());
            derived_.error = scene_.points.size() < need ? std::string(buf) : curve.error();
            return;
        }
        // The deepest level whose points, summed over all levels, fit the budget.
        std::size_t count = scene_.points.size(), total = count;
        int shown = 0;
        for (int k = 1; k <= scene_.levels; ++k) {
            count = refined_count(scene_.rule, scene_.closed, count);
            total += count;
            if (total > kMaxDrawnPoints) {
                char buf[200];
                std::snprintf(buf, sizeof buf,
                              "Level %d would need %zu points in all, more than this demo draws (%zu). Showing "
                              "level %d: remove points or step back.",
                              scene_.levels, total, kMaxDrawnPoints, shown);
                derived_.guard_note = buf;
                break;
            }
            shown = k;
        }
        auto levels = curve->levels(shown);
        if (!levels) {
            derived_.error = levels.error();
            return;
        }
        derived_.levels = std::move(levels).value();
        derived_.shown = shown;
        curve_ = std::move(curve).value();
    }

    void update_limit(const View2D& view) {
        // Screen-adaptive: a few pixels per sample along the polygon.
        const auto spans = std::max<std::size_t>(1, scene_.points.size());
        const int per_span = std::clamp(
            samples_for_polygon(view, scene_.points, 3.0, 8, 1 << 20) / static_cast<int>(spans) + 1, 4, 128);
        if (per_span == derived_.limit_samples) return;
        derived_.limit_samples = per_span;
        auto limit = curve_->sample_limit_curve(per_span);
        if (limit) {
            derived_.limit = std::move(limit).value();
            derived_.limit_exact = true;
            derived_.limit_note = "Limit curve: the " + std::string(scheme_name(scene_.rule.scheme)) +
                                  " limit sampled exactly (a uniform B-spline).";
            return;
        }
        // No closed form: a deep refinement stands in for it.
        std::size_t count = scene_.points.size();
        int level = 0;
        while (level < kMaxLevel) {
            const std::size_t next = refined_count(scene_.rule, scene_.closed, count);
            if (next > kMaxApproximationPoints) break;
            count = next;
            ++level;
        }
        auto approx = curve_->refined(level);
        derived_.limit = approx ? std::move(approx).value() : std::vector<P>{};
        derived_.limit_exact = false;
        std::string why = limit.error();
        if (!why.empty()) why[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(why[0])));
        derived_.limit_note = why + "; the limit overlay shows level " + std::to_string(level) + " instead.";
    }

    // [SECTION] drawing

    void draw_levels(Canvas& canvas) {
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        const int shown = derived_.shown;
        if (show_limit_ && derived_.limit.size() > 1) {
            canvas.polyline(thinned(canvas.view(), derived_.limit), with_alpha(limit_color(th), 0.7f), 6.0f * s, scene_.closed);
        }
        if (show_levels_) {
            // Older levels fainter: level k of `shown` at opacity 0.2 .. 0.6.
            for (int k = 1; k < shown; ++k) {
                const float a = 0.2f + 0.4f * float(k) / float(shown);
                canvas.polyline(thinned(canvas.view(), derived_.levels[std::size_t(k)].points), with_alpha(th.polygon, a), 1.5f * s,
                                scene_.closed);
            }
        }
        const auto& current = derived_.levels[std::size_t(shown)];
        if (shown > 0) canvas.polyline(thinned(canvas.view(), current.points), th.curve, 2.0f * s, scene_.closed);
        if (show_points_ && shown > 0 && current.points.size() <= kMaxMarkedPoints) {
            // Dots shrink as the level fills up, so the polygon stays visible between them.
            double length = 0.0;
            for (std::size_t i = 1; i < current.points.size(); ++i)
                length += glm::length(current.points[i] - current.points[i - 1]);
            const double spacing_px = length * canvas.view().pixels_per_unit() / double(current.points.size());
            const float r = static_cast<float>(std::clamp(0.28 * spacing_px, 1.5 * s, 3.5 * s));
            for (std::size_t i = 0; i < current.points.size(); ++i)
                canvas.point(current.points[i], r,
                             current.is_edge_point[i] ? th.series_color(0) : th.series_color(2), th.background);
        }
    }

    void draw_legend(Canvas& canvas) {
        const Theme& th = canvas.theme();
        std::vector<LegendRow> rows;
        if (show_points_ && derived_.shown > 0 &&
            derived_.levels[std::size_t(derived_.shown)].points.size() <= kMaxMarkedPoints) {
            rows.push_back({"edge point (new)", th.series_color(0), true});
            rows.push_back({"vertex point (old, moved)", th.series_color(2), true});
        }
        if (derived_.shown > 0) rows.push_back({"level " + std::to_string(derived_.shown), th.curve, false});
        if (show_levels_ && derived_.shown > 1) rows.push_back({"earlier levels", with_alpha(th.polygon, 0.5f), false});
        if (show_limit_)
            rows.push_back({derived_.limit_exact ? "limit curve" : "limit (approximated)", limit_color(th), false});
        ui::draw_legend(canvas, rows);  // the shared card, not this member
    }

    Scene scene_;
    Derived derived_;
    std::optional<SubdivisionCurve<P>> curve_;
    bool playing_ = false;
    double step_timer_ = 0.0;
    bool show_polygon_ = true;
    bool show_levels_ = true;
    bool show_points_ = true;
    bool show_limit_ = true;
    bool show_legend_ = true;
    PointEditor editor_;
};

}  // namespace

SPLINELAB_REGISTER_LEGACY_DEMO(80, "subdivision", "Subdivision curves",
                        "Chaikin, the cubic B-spline rule, four-point and Lane-Riesenfeld, level by level",
                        SubdivisionDemo);

}  // namespace splinelab::ui
