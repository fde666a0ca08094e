// Cardinal splines and Catmull-Rom: a Hermite spline whose tangents come from
// the neighbours, m_i = 2s (p_(i+1) - p_(i-1)) / (t_(i+1) - t_(i-1)), with the
// tension s (1/2 is Catmull-Rom), the knot spacing alpha (uniform, centripetal,
// chordal), the end modes and the exact Bezier form of every segment.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "math/cardinal.hpp"
#include "state/curve_scene.hpp"
#include "ui/legacy_demo.hpp"
#include "ui/point_editor.hpp"
#include "ui/tessellate.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

using P = glm::dvec2;
using Scene = state::CardinalScene<P>;
using Spline = HermiteSpline<P>;

bool same_scene(const Scene& a, const Scene& b) {
    const CardinalOptions &x = a.options, &y = b.options;
    return a.points == b.points && x.tension == y.tension && x.alpha == y.alpha && x.end_mode == y.end_mode &&
           x.closed == y.closed && x.tangent_rule == y.tangent_rule;
}

double cross(P a, P b) { return a.x * b.y - a.y * b.x; }

// Where two polyline edges ab and cd cross properly, if they do.
bool edges_cross(P a, P b, P c, P d, P& at) {
    const P r = b - a, s = d - c;
    const double den = cross(r, s);
    if (std::abs(den) < 1e-300) return false;
    const double t = cross(c - a, s) / den, u = cross(c - a, r) / den;
    if (t <= 0.0 || t >= 1.0 || u <= 0.0 || u >= 1.0) return false;
    at = a + t * r;
    return true;
}

// A segment that crosses itself: the loop a large uniform tangent ties into a
// short chord. Sampled densely enough for a teaching figure, not a proof.
bool segment_loop(const CubicHermite<P>& seg, P& at) {
    constexpr int k = 40;
    P s[k + 1];
    for (int i = 0; i <= k; ++i) s[i] = seg.evaluate(double(i) / k);
    for (int i = 0; i < k; ++i)
        for (int j = i + 2; j < k; ++j)
            if (edges_cross(s[i], s[i + 1], s[j], s[j + 1], at)) return true;
    return false;
}

class CatmullRomDemo final : public LegacyDemo {
public:
    CatmullRomDemo() {
        // Steep end segments keep the reflected phantoms inside the fitted view.
        scene_.points = {{-4, -0.5}, {-3.6, 1.3}, {-1.2, 0.3}, {1, 1.8}, {3.7, -0.5}, {4, 1.2}};
    }

    void legacy_controls(Canvas& canvas) override {
        CardinalOptions& o = scene_.options;
        // ---- tension
        float s = static_cast<float>(o.tension);
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
        if (ImGui::SliderFloat("tension s", &s, -0.5f, 1.5f, "%.2f")) o.tension = s;
        ImGui::SameLine();
        if (ImGui::SmallButton("½")) o.tension = 0.5;
        const bool catmull_rom = o.tension == 0.5;
        ImGui::Text("s = %.2f: %s spline", o.tension, catmull_rom ? "Catmull-Rom" : "cardinal");
        if (!catmull_rom) {
            ImGui::SameLine();
            ImGui::TextDisabled(o.tension == 0.0 ? "(zero tangents: corners)" : o.tension < 0.5 ? "(tighter)"
                                                                                                : "(looser)");
        }

        // ---- knot spacing
        ImGui::Spacing();
        ImGui::TextUnformatted("Knot spacing tᵢ₊₁ − tᵢ = |pᵢ₊₁ − pᵢ|^α");
        int which = o.alpha == alpha_uniform ? 0 : o.alpha == alpha_centripetal ? 1 : o.alpha == alpha_chordal ? 2 : 3;
        if (ImGui::RadioButton("uniform", which == 0)) o.alpha = alpha_uniform;
        same_line_if_fits(radio_width("centripetal"));
        if (ImGui::RadioButton("centripetal", which == 1)) o.alpha = alpha_centripetal;
        same_line_if_fits(radio_width("chordal"));
        if (ImGui::RadioButton("chordal", which == 2)) o.alpha = alpha_chordal;
        float a = static_cast<float>(o.alpha);
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
        if (ImGui::SliderFloat("α", &a, 0.0f, 1.0f, "%.2f")) o.alpha = a;

        // ---- tangent rule
        const char* rules[] = {"chord difference", "Barry-Goldman"};
        int rule = o.tangent_rule == TangentRule::BarryGoldman ? 1 : 0;
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
        if (ImGui::Combo("tangent rule", &rule, rules, 2))
            o.tangent_rule = rule == 1 ? TangentRule::BarryGoldman : TangentRule::ChordDifference;
        if (o.alpha == 0.0) ImGui::TextDisabled("With uniform knots both rules agree.");

        // ---- ends
        ImGui::Spacing();
        ImGui::Checkbox("closed curve", &o.closed);
        ImGui::BeginDisabled(o.closed);
        const char* ends[] = {"tangent guides", "duplicate ends", "reflect ends"};
        int end = static_cast<int>(o.end_mode);
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
        if (ImGui::Combo("ends", &end, ends, 3)) o.end_mode = static_cast<EndMode>(end);
        ImGui::EndDisabled();
        ImGui::TextDisabled("Double-click: add, right-click: delete");

        refresh();
        if (spline_) {
            ImGui::Text("%d points, %d segments", static_cast<int>(scene_.points.size()),
                        static_cast<int>(spline_->segment_count()));
            if (loops_.empty()) {
                ImGui::TextUnformatted("No segment crosses itself.");
            } else {
                ImGui::PushStyleColor(ImGuiCol_Text, canvas.theme().marker);
                ImGui::TextWrapped("%d segment(s) loop back over themselves.", static_cast<int>(loops_.size()));
                ImGui::PopStyleColor();
            }
        }
    }

    void legacy_draw(Canvas& canvas) override {
        EditorOptions opts;
        opts.min_points = 2;
        opts.closed = scene_.options.closed;
        editor_.update(canvas, scene_.points, opts);
        refresh();

        const Theme& th = canvas.theme();
        const float sc = canvas.ui_scale();
        if (show_polygon_)
            canvas.dashed_polyline(polygon_with_closure(), th.polygon, 1.2f * sc, 5.0f * sc);
        if (!spline_) {
            canvas.notice(error_);
            draw_points(canvas);
            return;
        }
        if (show_phantoms_) draw_phantoms(canvas);

        // The curve, segment by segment, sampled by each segment's Bezier polygon.
        const auto& bez = bezier_;
        for (std::size_t i = 0; i < bez.size(); ++i) {
            const CubicHermite<P> seg = spline_->segment(i);
            const int n = samples_for_polygon(canvas.view(), {bez[i].begin(), bez[i].end()}, 3.0, 4, 2048);
            canvas.polyline(sample_curve([&](double t) { return seg.evaluate(t); }, 0.0, 1.0, n), th.curve,
                            2.5f * sc);
        }
        if (show_bezier_) {
            // b1 = pᵢ + hᵢ mᵢ / 3 and b2 = pᵢ₊₁ − hᵢ mᵢ₊₁ / 3: the exact Bezier form.
            const ImU32 c = th.series_color(2);
            for (const auto& b : bez) {
                canvas.polyline({b[0], b[1]}, c, 1.2f * sc);
                canvas.polyline({b[2], b[3]}, c, 1.2f * sc);
                canvas.point(b[1], 3.5f * sc, c, th.point_outline);
                canvas.point(b[2], 3.5f * sc, c, th.point_outline);
            }
        }
        if (show_tangents_) {
            // mᵢ times a third of the average neighbouring knot interval: in
            // the uniform case the arrow is s (pᵢ₊₁ − pᵢ₋₁) / 3 and ends on the
            // next segment's Bezier point b₁.
            const auto& pts = spline_->points();
            const auto& tan = spline_->tangents();
            const auto& u = spline_->params();
            const std::size_t count = scene_.options.closed ? pts.size() - 1 : pts.size();
            for (std::size_t i = 0; i < count; ++i) {
                double span = 0;
                if (scene_.options.closed) {
                    const std::size_t m = pts.size() - 1;
                    span = 0.5 * ((u[i + 1] - u[i]) + (i == 0 ? u[m] - u[m - 1] : u[i] - u[i - 1]));
                } else if (i == 0) {
                    span = u[1] - u[0];
                } else if (i + 1 == pts.size()) {
                    span = u[i] - u[i - 1];
                } else {
                    span = 0.5 * (u[i + 1] - u[i - 1]);
                }
                canvas.arrow(pts[i], pts[i] + tan[i] * (span / 3.0), th.tangent, 2.0f * sc);
            }
        }
        if (show_loops_)
            for (const P& at : loops_) {
                canvas.point(at, 3.0f * sc, th.marker, th.marker);
                canvas.label(at, "loop", th.marker, {16, 12});
            }
        draw_points(canvas);
    }

    state::Json save_state() const override {
        return state::curve_scene_fields<P>(state::CurveScene<P>{scene_});
    }

    std::string load_state(const state::Json& doc) override {
        auto scene = state::parse_curve_scene<P>({"catmull-rom", doc});
        if (!scene) return scene.error();
        const Scene& s = std::get<Scene>(scene.value());
        if (s.points.empty()) return "\"points\" needs at least 2 points, got 0";
        scene_ = s;
        editor_.select(-1);
        refresh();
        return "";
    }

    std::vector<P> legacy_handles() const override { return scene_.points; }

    OverlayList overlays() override {
        return {{"polygon", "Control polygon", 'p', &show_polygon_},
                {"tangents", "Derived tangents (mᵢ/3)", 't', &show_tangents_},
                {"phantoms", "Phantom end points", 'e', &show_phantoms_},
                {"bezier", "Bezier control points of each segment", 'z', &show_bezier_},
                {"loops", "Mark looping segments", 'l', &show_loops_}};
    }

    std::vector<std::string> formulas() const override {
        return {R"(m_i = s\,(P_{i+1} - P_{i-1}),\qquad s = \tfrac{1}{2}\ \text{gives Catmull-Rom})",
                R"(t_{i+1} = t_i + \lVert P_{i+1} - P_i \rVert^{\alpha},\qquad \alpha = 0,\ \tfrac{1}{2},\ 1)",
                R"(m_i = 2s\,\frac{P_{i+1} - P_{i-1}}{t_{i+1} - t_{i-1}})"};
    }

    std::string explanation() const override {
        return "A cardinal spline is a Hermite spline that works out its own tangents from the data: at every point "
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
               "so with uniform knots they end on the Bezier points.";
    }

    std::vector<Preset> presets() const override {
        const state::Json wave = {{-4, -0.5}, {-3.6, 1.3}, {-1.2, 0.3}, {1, 1.8}, {3.7, -0.5}, {4, 1.2}};
        const state::Json tight = {{0, 0}, {1, 1}, {1.1, 1}, {2, 0}};
        const auto doc = [](const state::Json& pts, double s, double alpha, const char* end, const char* rule,
                            bool closed) {
            return state::Json{{"points", pts},   {"tension", s},      {"alpha", alpha},
                               {"end", end},      {"tangent_rule", rule}, {"closed", closed}};
        };
        return {{"Catmull-Rom wave", doc(wave, 0.5, 0.0, "reflect", "chord-difference", false)},
                {"Uniform loop (α = 0)", doc(tight, 0.5, 0.0, "reflect", "barry-goldman", false)},
                {"Same points, centripetal (α = ½)", doc(tight, 0.5, 0.5, "reflect", "barry-goldman", false)},
                {"Same points, chordal (α = 1)", doc(tight, 0.5, 1.0, "reflect", "barry-goldman", false)},
                {"Centripetal with the chord-difference tangent still loops",
                 doc({{0, 0}, {1.5, 0.9}, {1.2, 0.9}, {-2.7, 1.8}}, 0.5, 0.5, "reflect", "chord-difference", false)},
                {"Tight cardinal (s = 0.2)", doc(wave, 0.2, 0.0, "reflect", "chord-difference", false)},
                {"Tangent guides at the ends", doc(wave, 0.5, 0.0, "tangent-guides", "chord-difference", false)},
                {"Closed loop",
                 doc({{-3, 0}, {-1.5, 2}, {1, 2.2}, {3, 0.5}, {2, -2}, {-1, -1.8}}, 0.5, 0.5, "reflect",
                     "barry-goldman", true)}};
    }

    std::optional<PiecewiseCurve<P>> inspected_curve() const override {
        auto spline = cardinal_spline(scene_.points, scene_.options);
        if (!spline) return std::nullopt;
        return piecewise_from(spline.value(), scene_.options.closed);
    }

private:
    // Rebuilds the spline and what is derived from it when the scene changed.
    void refresh() {
        if (cached_ && same_scene(cached_scene_, scene_)) return;
        cached_scene_ = scene_;
        cached_ = true;
        loops_.clear();
        bezier_.clear();
        auto spline = cardinal_spline(scene_.points, scene_.options);
        if (!spline) {
            spline_.reset();
            error_ = friendly(spline.error());
            return;
        }
        spline_ = std::move(spline).value();
        bezier_ = spline_->to_bezier_segments();
        // A loop check per segment costs ~800 edge tests; skip it for huge inputs.
        if (bezier_.size() <= 400) {
            for (std::size_t i = 0; i < bezier_.size(); ++i) {
                P at;
                if (segment_loop(spline_->segment(i), at)) loops_.push_back(at);
            }
        }
    }

    std::string friendly(const std::string& err) const {
        const auto& o = scene_.options;
        if (o.closed && scene_.points.size() < 3) return "A closed curve needs at least three points: add one.";
        if (!o.closed && o.end_mode == EndMode::TangentGuides && scene_.points.size() < 4)
            return "With tangent guides the first and last points only steer the ends: add points until there "
                   "are four.";
        if (err.find("coincide") != std::string::npos)
            return "Two neighbouring points sit on top of each other, so their knot interval |Δp|^α is zero. "
                   "Move one of them, or use uniform spacing (α = 0).";
        return "This configuration has no curve: " + err + ".";
    }

    std::vector<P> polygon_with_closure() const {
        std::vector<P> poly = scene_.points;
        if (scene_.options.closed && poly.size() > 2) poly.push_back(poly.front());
        return poly;
    }

    void draw_phantoms(Canvas& canvas) {
        const auto& o = scene_.options;
        const auto& p = scene_.points;
        if (o.closed || o.end_mode == EndMode::TangentGuides || p.size() < 2) return;
        const Theme& th = canvas.theme();
        const float sc = canvas.ui_scale();
        const std::size_t n = p.size();
        const bool reflect = o.end_mode == EndMode::Reflect;
        // The phantoms the math library stands in for the missing neighbours.
        const P before = reflect ? 2.0 * p[0] - p[1] : p[0];
        const P after = reflect ? 2.0 * p[n - 1] - p[n - 2] : p[n - 1];
        const std::string name = "P" + std::to_string(n);
        if (reflect) {
            canvas.dashed_polyline({before, p[0]}, th.muted_text, 1.0f * sc, 4.0f * sc);
            canvas.dashed_polyline({p[n - 1], after}, th.muted_text, 1.0f * sc, 4.0f * sc);
            canvas.point(before, 4.0f * sc, th.background, th.muted_text);
            canvas.point(after, 4.0f * sc, th.background, th.muted_text);
            canvas.label(before, "P₋₁", th.muted_text);
            canvas.label(after, name, th.muted_text, {-14.0 - 9.0 * double(name.size()), -6});
        } else {
            canvas.point(before, canvas.handle_radius() * 1.8f, th.background, th.muted_text);
            canvas.point(after, canvas.handle_radius() * 1.8f, th.background, th.muted_text);
            canvas.label(before, "P₋₁ = P0", th.muted_text, {10, 14});
            canvas.label(after, name + " = P" + std::to_string(n - 1), th.muted_text, {10, 14});
        }
    }

    void draw_points(Canvas& canvas) {
        const Theme& th = canvas.theme();
        const bool guides = !scene_.options.closed && scene_.options.end_mode == EndMode::TangentGuides;
        const std::size_t n = scene_.points.size();
        for (std::size_t i = 0; i < n; ++i) {
            const int idx = static_cast<int>(i);
            const bool hot = idx == editor_.hovered() || idx == editor_.active();
            const float r = canvas.handle_radius() * (hot ? 1.35f : 1.0f);
            const bool guide = guides && (i == 0 || i + 1 == n);
            const ImU32 fill = idx == editor_.active() ? th.point_active
                               : hot                   ? th.point_hover
                               : guide                 ? th.background
                                                       : th.point;
            canvas.point(scene_.points[i], r, fill, guide ? th.point : th.point_outline);
            // A point crowding its predecessor gets its label below, so both stay readable.
            const bool crowded = i > 0 && glm::length(canvas.view().to_screen(scene_.points[i]) -
                                                      canvas.view().to_screen(scene_.points[i - 1])) <
                                              36.0 * double(canvas.ui_scale());
            canvas.label(scene_.points[i], "P" + std::to_string(i), guide ? th.muted_text : th.text,
                         crowded ? glm::dvec2(8, 30) : glm::dvec2(8, -8));
        }
    }

    Scene scene_;
    PointEditor editor_;
    bool show_polygon_ = true;
    bool show_tangents_ = true;
    bool show_phantoms_ = true;
    bool show_bezier_ = false;
    bool show_loops_ = true;

    // Derived from scene_ (see refresh()).
    bool cached_ = false;
    Scene cached_scene_;
    std::optional<Spline> spline_;
    std::string error_;
    std::vector<std::array<P, 4>> bezier_;
    std::vector<P> loops_;
};

}  // namespace

SPLINELAB_REGISTER_LEGACY_DEMO(40, "catmull-rom", "Catmull-Rom and cardinal splines",
                        "Tangents from the neighbours: tension, knot spacing, end modes and the Bezier form",
                        CatmullRomDemo);

}  // namespace splinelab::ui
