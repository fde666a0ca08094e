// Hermite curves: each cubic segment is fixed by its end points and end
// tangents, p(t) = H₀(t) P₀ + H₁(t) P₁ + H₂(t) m₀ + H₃(t) m₁; segments that
// share a point and its tangent join with C1 continuity.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <imgui.h>

#include "math/hermite.hpp"
#include "state/curve_scene.hpp"
#include "ui/legacy_demo.hpp"
#include "ui/function_plot.hpp"
#include "ui/point_editor.hpp"
#include "ui/tessellate.hpp"

namespace splinelab::ui {
namespace {

using Scene = state::HermiteScene<glm::dvec2>;
using Spline = HermiteSpline<glm::dvec2>;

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

// Segment i's colour from the series, skipping the tangents' and the
// marker's colours so a segment never looks like an arrow.
ImU32 segment_colour(const Theme& th, std::size_t i) {
    const auto near = [](ImU32 a, ImU32 b) {
        int d = 0;
        for (int shift : {IM_COL32_R_SHIFT, IM_COL32_G_SHIFT, IM_COL32_B_SHIFT})
            d += std::abs(int((a >> shift) & 0xFF) - int((b >> shift) & 0xFF));
        return d < 120;
    };
    std::vector<ImU32> usable;
    for (ImU32 c : th.series)
        if (!near(c, th.tangent) && !near(c, th.marker)) usable.push_back(c);
    return usable.empty() ? th.curve : usable[i % usable.size()];
}

class HermiteDemo final : public LegacyDemo {
public:
    HermiteDemo() {
        scene_.points = {{-3.0, -1.0}, {0.0, 1.0}, {3.0, -0.5}};
        scene_.tangents = {{1.5, 4.5}, {3.0, 0.0}, {1.5, -3.0}};
    }

    void advance(double dt) override {
        if (!playing_) return;
        const double a = domain_start(), b = domain_end();
        t_ += dt * 0.5;
        if (t_ > b) t_ = a + std::fmod(t_ - a, std::max(b - a, 1e-9));
    }

    void legacy_controls(Canvas& canvas) override {
        refresh();
        const int n = static_cast<int>(scene_.points.size());
        ImGui::Text("%d points, %d segment%s, C1 at every joint", n, std::max(0, n - 1), n == 2 ? "" : "s");
        ImGui::TextWrapped("Tangent handles are drawn at Pᵢ + mᵢ/3; drag one to change mᵢ, right-click it to take "
                           "the tangent from the neighbours.");
        ImGui::TextDisabled("Double-click: add, right-click a point: delete");

        float t = static_cast<float>(t_);
        if (ImGui::SliderFloat("t", &t, static_cast<float>(domain_start()), static_cast<float>(domain_end()), "%.3f"))
            t_ = t;
        ImGui::SameLine();
        if (ImGui::Button(playing_ ? "Pause" : "Play")) playing_ = !playing_;
        if (!spline_) return;

        const SegmentLocation loc = spline_->locate(t_);
        ImGui::Text("Segment %d, local t = %.3f", static_cast<int>(loc.index), loc.t);
        PlotSpec spec;
        spec.title = "Hermite basis H₀ H₁ (points), H₂ H₃ (tangents)";
        spec.y_min = -0.25;
        spec.y_max = 1.1;
        spec.function_count = 4;
        spec.marker = loc.t;
        spec.highlight = highlighted_basis(loc);
        function_plot(
            spec, [](int i, double x) { return hermite_basis(x)[std::size_t(i)]; }, canvas.theme(),
            canvas.ui_scale(), 130.0f * canvas.ui_scale());

        ImGui::Spacing();
        ImGui::TextUnformatted("p(t) = [t³ t² t 1] M_H [P₀ P₁ m₀ m₁]ᵀ");
        const auto m = hermite_matrix();
        if (ImGui::BeginTable("##mh", 5, ImGuiTableFlags_SizingFixedFit)) {
            const char* rows[4] = {"t³", "t²", "t", "1"};
            for (std::size_t r = 0; r < 4; ++r) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextDisabled("%s", rows[r]);
                for (std::size_t c = 0; c < 4; ++c) {
                    ImGui::TableNextColumn();
                    ImGui::Text("%3.0f", m[r][c]);
                }
            }
            ImGui::EndTable();
        }
    }

    void legacy_draw(Canvas& canvas) override {
        refresh();
        edit(canvas);
        refresh();

        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        if (!spline_) {
            canvas.notice(scene_.points.size() < 2
                              ? "A Hermite segment needs two end points: double-click to add a second point."
                              : "No Hermite curve: " + spline_error_ + ".");
        } else {
            const auto segments = spline_->to_bezier_segments();
            for (std::size_t i = 0; i < segments.size(); ++i) {
                const auto& b = segments[i];
                const std::vector<glm::dvec2> ctrl(b.begin(), b.end());
                if (show_bezier_) {
                    canvas.dashed_polyline(ctrl, th.polygon, 1.2f * s, 4.0f * s);
                    for (std::size_t k : {1u, 2u}) canvas.point(b[k], 3.5f * s, th.hull_edge, th.point_outline);
                }
                const CubicHermite<glm::dvec2> seg = spline_->segment(i);
                const ImU32 colour = show_segments_ ? segment_colour(th, i) : th.curve;
                canvas.polyline(sample_curve([&](double u) { return seg.evaluate(u); }, 0.0, 1.0,
                                             samples_for_polygon(canvas.view(), ctrl)),
                                colour, 2.5f * s);
            }
            if (show_point_) {
                const glm::dvec2 p = spline_->evaluate(t_);
                canvas.arrow(p, p + spline_->derivative(t_) * kHandleScale, th.marker, 2.0f * s);
                canvas.point(p, 5.0f * s, th.marker, th.point_outline);
                char buf[40];
                std::snprintf(buf, sizeof buf, "p(%.2f), p'/3", t_);
                canvas.label(p, buf, th.marker, {8, 22});
            }
        }

        const std::size_t n = scene_.points.size();
        for (std::size_t i = 0; show_tangents_ && i < n; ++i) {
            const int idx = static_cast<int>(n + i);
            const bool hot = idx == editor_.hovered() || idx == editor_.active();
            const glm::dvec2 h = tangent_handle(i);
            // A ring around the arrow's tip: the grab spot, with the head visible in it.
            canvas.point(h, canvas.handle_radius() * (hot ? 1.35f : 1.1f), hot ? th.point_hover : th.background,
                         th.tangent);
            canvas.arrow(scene_.points[i], h, th.tangent, (hot ? 3.0f : 2.0f) * s);
            canvas.label(h, "m" + std::to_string(i), th.tangent);
        }
        for (std::size_t i = 0; i < n; ++i) {
            const int idx = static_cast<int>(i);
            const bool hot = idx == editor_.hovered() || idx == editor_.active();
            const ImU32 fill = idx == editor_.active() ? th.point_active : hot ? th.point_hover : th.point;
            canvas.point(scene_.points[i], canvas.handle_radius() * (hot ? 1.35f : 1.0f), fill, th.point_outline);
            canvas.label(scene_.points[i], "P" + std::to_string(i), th.text, {8, 22});
        }
    }

    state::Json save_state() const override {
        state::Json j = state::curve_scene_fields<glm::dvec2>(state::CurveScene<glm::dvec2>{scene_});
        j["t"] = t_;
        return j;
    }

    std::string load_state(const state::Json& doc) override {
        auto parsed = state::parse_curve_scene<glm::dvec2>({"hermite", doc});
        if (!parsed) return parsed.error();
        const auto& scene = std::get<Scene>(parsed.value());
        // One point is a degenerate scene the editor can reach (and undo to).
        if (scene.points.empty()) return "\"points\" needs at least 1 point";
        if (!scene.params.empty() && scene.params.size() != scene.points.size())
            return "\"params\" must have one entry per point (" + std::to_string(scene.points.size()) + "), got " +
                   std::to_string(scene.params.size());
        double lo = -1e9, hi = 1e9;
        if (scene.points.size() >= 2) {
            auto curve = state::build_curve<glm::dvec2>(state::CurveScene<glm::dvec2>{scene});
            if (!curve) return curve.error();
            lo = curve->begin();
            hi = curve->end();
        }
        auto t = state::read_number(doc, "t", lo > -1e9 ? 0.5 * (lo + hi) : 0.0, lo, hi);
        if (!t) return t.error();
        scene_ = scene;
        t_ = t.value();
        editor_.select(-1);
        return "";
    }

    OverlayList overlays() override {
        return {{"tangents", "Tangent handles mᵢ (drawn at 1/3)", 'a', &show_tangents_},
                {"point", "Point p(t) and velocity p'(t)/3", 't', &show_point_},
                {"segments", "Colour each segment", 's', &show_segments_},
                {"bezier", "Bezier control points of each segment", 'c', &show_bezier_}};
    }

    std::vector<std::string> formulas() const override {
        return {R"(p(t) = H_0(t)\,P_0 + H_1(t)\,P_1 + H_2(t)\,m_0 + H_3(t)\,m_1)",
                R"(H_0 = 2t^3 - 3t^2 + 1,\quad H_1 = -2t^3 + 3t^2,\quad H_2 = t^3 - 2t^2 + t,\quad H_3 = t^3 - t^2)",
                R"(p(t) = \begin{bmatrix} t^3 & t^2 & t & 1 \end{bmatrix} \begin{bmatrix} 2 & -2 & 1 & 1 \\ -3 & 3 & -2 & -1 \\ 0 & 0 & 1 & 0 \\ 1 & 0 & 0 & 0 \end{bmatrix} \begin{bmatrix} P_0 \\ P_1 \\ m_0 \\ m_1 \end{bmatrix})",
                R"(b_0 = P_0,\quad b_1 = P_0 + \tfrac{1}{3} m_0,\quad b_2 = P_1 - \tfrac{1}{3} m_1,\quad b_3 = P_1)"};
    }

    std::string explanation() const override {
        return "A cubic Hermite segment is pinned down by four facts: where it starts and ends (P₀, P₁) and the "
               "velocity it has there (m₀, m₁). Writing p(t) = at³ + bt² + ct + d and imposing p(0), p(1), p'(0), "
               "p'(1) gives four linear equations; their inverse is the basis matrix M_H, and its columns are the "
               "blending functions\n"
               "H₀ = 2t³ − 3t² + 1,  H₁ = −2t³ + 3t²,  H₂ = t³ − 2t² + t,  H₃ = t³ − t²,\n"
               "so p(t) = H₀P₀ + H₁P₁ + H₂m₀ + H₃m₁.\n\n"
               "A longer curve strings segments together, each joint sharing one point and one tangent, so the "
               "pieces meet with equal first derivatives (C1) and each point moves only its two segments. The same "
               "cubic is the Bezier curve P₀, P₀ + m₀/3, P₁ − m₁/3, P₁. A zero tangent is still C1, yet the curve "
               "can turn a sharp corner there: parametric continuity is not the same as a smooth-looking curve.";
    }

    std::vector<Preset> presets() const override {
        return {{"One segment", {{"points", {{-2, 0}, {2, 0}}}, {"tangents", {{3, 6}, {3, -6}}}, {"t", 0.5}}},
                {"Arch (3 points)",
                 {{"points", {{-3, -1}, {0, 1}, {3, -0.5}}}, {"tangents", {{1.5, 4.5}, {3, 0}, {1.5, -3}}}, {"t", 0.5}}},
                {"Wave (5 points)",
                 {{"points", {{-4, 0}, {-2, 1.5}, {0, 0}, {2, -1.5}, {4, 0}}},
                  {"tangents", {{2, 3}, {2, 0}, {2, -3}, {2, 0}, {2, 3}}},
                  {"t", 1.5}}},
                {"Loop (long tangents)", {{"points", {{-1, 0}, {1, 0}}}, {"tangents", {{8, 8}, {8, -8}}}, {"t", 0.5}}},
                {"Zero tangent: C1 with a corner",
                 {{"points", {{-3, 0}, {0, 2}, {3, 0}}}, {"tangents", {{2, 3}, {0, 0}, {2, -3}}}, {"t", 1.0}}}};
    }

    std::optional<PiecewiseCurve<glm::dvec2>> inspected_curve() const override {
        // From the scene, not the draw cache: the shell may ask before a frame.
        if (scene_.points.size() < 3) return std::nullopt;
        auto curve = state::build_curve<glm::dvec2>(state::CurveScene<glm::dvec2>{scene_});
        if (!curve) return std::nullopt;
        return std::move(curve).value();
    }

    std::vector<glm::dvec2> legacy_handles() const override { return handle_positions(); }

private:
    double domain_start() const { return spline_ ? spline_->domain_start() : 0.0; }
    double domain_end() const { return spline_ ? spline_->domain_end() : 1.0; }
    glm::dvec2 tangent_handle(std::size_t i) const { return scene_.points[i] + scene_.tangents[i] * kHandleScale; }

    // Points first, then (when shown) the tangent handles: one vector for the
    // editor, so hover, drag and stacked-point cycling work across both.
    std::vector<glm::dvec2> handle_positions() const {
        std::vector<glm::dvec2> h = scene_.points;
        if (show_tangents_)
            for (std::size_t i = 0; i < scene_.points.size(); ++i) h.push_back(tangent_handle(i));
        return h;
    }

    // The basis function whose coefficient is under the mouse: a point
    // lights up H₀/H₁, a tangent handle H₂/H₃, in the segment at t.
    int highlighted_basis(SegmentLocation loc) const {
        const int n = static_cast<int>(scene_.points.size());
        const int h = editor_.hovered() >= 0 ? editor_.hovered() : editor_.active();
        if (h < 0) return -1;
        const int knot = h % n, first = static_cast<int>(loc.index);
        if (knot != first && knot != first + 1) return -1;
        return (h >= n ? 2 : 0) + (knot - first);
    }

    void edit(Canvas& canvas) {
        std::vector<glm::dvec2> h = handle_positions();
        const std::size_t n = scene_.points.size();
        EditorOptions opts;
        opts.min_points = 1;
        const EditEvents ev = editor_.update(canvas, h, opts);
        const auto a = editor_.active();
        if (ev.moved && a >= 0) {
            const auto i = static_cast<std::size_t>(a);
            if (i < n) scene_.points[i] = h[i];
            else scene_.tangents[i - n] = (h[i] - scene_.points[i - n]) / kHandleScale;
        }
        if (ev.added >= 0) add_point(canvas, h[std::size_t(ev.added)]);
        if (ev.deleted >= 0) {
            const auto i = static_cast<std::size_t>(ev.deleted);
            if (i >= n) {
                scene_.tangents[i - n] = neighbour_tangent(scene_.points, scene_.params, i - n);
            } else if (n > 1) {
                const auto at = static_cast<std::ptrdiff_t>(i);
                scene_.points.erase(scene_.points.begin() + at);
                scene_.tangents.erase(scene_.tangents.begin() + at);
                if (!scene_.params.empty()) scene_.params.erase(scene_.params.begin() + at);
            }
            editor_.select(-1);
        }
    }

    // Inserts on the nearest edge of the point polygon (else at the end),
    // with a tangent taken from the new neighbours.
    void add_point(const Canvas& canvas, glm::dvec2 world) {
        auto& pts = scene_.points;
        const std::size_t at = PointEditor::insertion_index(canvas, pts, world, false);
        const auto pos = static_cast<std::ptrdiff_t>(at);
        if (!scene_.params.empty()) {
            auto& u = scene_.params;
            const double value = at == 0           ? u.front() - 1.0
                                 : at == u.size() ? u.back() + (u.size() > 1 ? u.back() - u[u.size() - 2] : 1.0)
                                                  : 0.5 * (u[at - 1] + u[at]);
            u.insert(u.begin() + pos, value);
        }
        pts.insert(pts.begin() + pos, world);
        scene_.tangents.insert(scene_.tangents.begin() + pos, neighbour_tangent(pts, scene_.params, at));
        editor_.select(static_cast<int>(at));
    }

    // Rebuilds the spline when the scene changed (O(n) to check).
    void refresh() {
        if (built_ && built_points_ == scene_.points && built_tangents_ == scene_.tangents &&
            built_params_ == scene_.params)
            return;
        built_ = true;
        built_points_ = scene_.points;
        built_tangents_ = scene_.tangents;
        built_params_ = scene_.params;
        spline_.reset();
        auto s = scene_.params.empty() ? Spline::from_tangents(scene_.points, scene_.tangents)
                                       : Spline::from_tangents(scene_.points, scene_.tangents, scene_.params);
        if (!s) {
            spline_error_ = s.error();
            return;
        }
        spline_ = std::move(s).value();
        t_ = std::clamp(t_, spline_->domain_start(), spline_->domain_end());
    }

    Scene scene_;
    double t_ = 0.5;
    bool playing_ = false;
    bool show_tangents_ = true;
    bool show_point_ = true;
    bool show_segments_ = false;
    bool show_bezier_ = false;
    PointEditor editor_;

    bool built_ = false;
    std::vector<glm::dvec2> built_points_, built_tangents_;
    std::vector<double> built_params_;
    std::optional<Spline> spline_;
    std::string spline_error_;
};

}  // namespace

SPLINELAB_REGISTER_LEGACY_DEMO(20, "hermite", "Hermite curves",
                        "Cubic segments from end points and tangents: the Hermite basis and C1 joints", HermiteDemo);

}  // namespace splinelab::ui
