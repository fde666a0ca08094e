// Natural (C2) cubic spline interpolation, open and closed: one tridiagonal
// solve for all knot tangents, so the curve is C2 everywhere and every segment
// depends on every point. The demo makes both visible: a curvature plot that
// is continuous across the knots, and segments shaded by how much a drag
// changed them.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "math/curvature.hpp"
#include "math/natural_cubic.hpp"
#include "state/curve_scene.hpp"
#include "ui/legacy_demo.hpp"
#include "ui/function_plot.hpp"
#include "ui/point_editor.hpp"
#include "ui/tessellate.hpp"

namespace splinelab::ui {
namespace {

using P = glm::dvec2;
using Scene = state::NaturalCubicScene<P>;
using Spline = HermiteSpline<P>;

constexpr int kLocalitySamples = 24;  // per segment, for the change measure

bool same_scene(const Scene& a, const Scene& b) {
    return a.points == b.points && a.ends.condition == b.ends.condition &&
           a.ends.start_tangent == b.ends.start_tangent && a.ends.end_tangent == b.ends.end_tangent &&
           a.parameterization == b.parameterization && a.params == b.params;
}

ImU32 mix(ImU32 a, ImU32 b, float t) {
    const ImVec4 x = ImGui::ColorConvertU32ToFloat4(a), y = ImGui::ColorConvertU32ToFloat4(b);
    return ImGui::ColorConvertFloat4ToU32(
        {x.x + (y.x - x.x) * t, x.y + (y.y - x.y) * t, x.z + (y.z - x.z) * t, x.w + (y.w - x.w) * t});
}

// Signed curvature of one segment at local t (curvature does not depend on
// the parameterisation, so the local derivatives serve).
double segment_curvature(const CubicHermite<P>& seg, double t) {
    return signed_curvature(seg.derivative(t), seg.second_derivative(t));
}

// 12 -> "₁₂" (U+2080..2089).
std::string subscript(std::size_t k) {
    std::string out;
    for (char d : std::to_string(k)) {
        out += "\xE2\x82";
        out += static_cast<char>(0x80 + (d - '0'));
    }
    return out;
}

const char* boundary_name(EndCondition c) {
    switch (c) {
        case EndCondition::Natural: return "natural";
        case EndCondition::Clamped: return "clamped";
        case EndCondition::Closed: return "closed";
        case EndCondition::NotAKnot: return "not-a-knot";
    }
    return "";
}

template <bool StartsClosed>
class NaturalCubicDemo final : public LegacyDemo {
public:
    static constexpr const char* kId = StartsClosed ? "natural-cubic-closed" : "natural-cubic";

    NaturalCubicDemo() {
        if (StartsClosed) {
            scene_.points = {{-3, 0}, {-1.5, 2}, {1, 2.2}, {3, 0.5}, {2, -2}, {-1, -1.8}};
            scene_.ends.condition = EndCondition::Closed;
        } else {
            scene_.points = {{-4, -1}, {-2.5, 1.5}, {-0.5, 0.5}, {1, 2}, {2.5, -0.5}, {4, 1}};
        }
    }

    void legacy_controls(Canvas& canvas) override {
        const Theme& th = canvas.theme();
        const float sc = canvas.ui_scale();
        refresh();
        ImGui::TextUnformatted("Boundary condition");
        const EndCondition conditions[] = {EndCondition::Natural, EndCondition::Clamped, EndCondition::Closed,
                                           EndCondition::NotAKnot};
        for (int i = 0; i < 4; ++i) {
            if (i % 2 == 1) ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f);
            if (ImGui::RadioButton(boundary_name(conditions[i]), scene_.ends.condition == conditions[i]))
                set_condition(conditions[i]);
        }
        ImGui::TextUnformatted("Parameterisation");
        if (ImGui::RadioButton("uniform", scene_.params.empty() && scene_.parameterization == Parameterization::Uniform)) {
            scene_.parameterization = Parameterization::Uniform;
            scene_.params.clear();
        }
        ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f);
        if (ImGui::RadioButton("chord length",
                               scene_.params.empty() && scene_.parameterization == Parameterization::ChordLength)) {
            scene_.parameterization = Parameterization::ChordLength;
            scene_.params.clear();
        }
        if (!scene_.params.empty()) {
            ImGui::TextDisabled("Explicit parameters from the state.");
            if (ImGui::SmallButton("Use uniform/chord length instead")) scene_.params.clear();
        }
        ImGui::TextDisabled("Double-click: add, right-click: delete");
        refresh();
        if (!spline_) return;

        const int segs = static_cast<int>(spline_->segment_count());
        ImGui::Text("%d points, %d segments", static_cast<int>(scene_.points.size()), segs);
        if (!change_.empty()) {
            ImGui::Text("%s: %d of %d segments changed", editor_.active() >= 0 ? "Dragging" : "Last drag",
                        changed_, segs);
            ImGui::TextDisabled("(%d by more than a pixel)", visibly_changed_);
        } else {
            ImGui::TextDisabled("Drag a point to see which segments change.");
        }
        ImGui::Spacing();
        curvature_plot(th, sc);
    }

    void legacy_draw(Canvas& canvas) override {
        const Theme& th = canvas.theme();
        const float sc = canvas.ui_scale();
        pixels_per_unit_ = canvas.view().pixels_per_unit();
        refresh();
        const std::size_t n = scene_.points.size();
        const bool clamped = scene_.ends.condition == EndCondition::Clamped && n >= 2;
        const bool closed = scene_.ends.condition == EndCondition::Closed;

        // ---- one editor for the points and (clamped) the two tangent handles
        std::vector<P> h = legacy_handles();
        EditorOptions opts;
        opts.min_points = 2 + (clamped ? 2 : 0);
        opts.closed = closed;
        const bool was_dragging = editor_.active() >= 0;
        const EditEvents ev = editor_.update(canvas, h, opts);
        if (ev.added >= 0) {
            const P world = h[std::size_t(ev.added)];
            const std::size_t at = PointEditor::insertion_index(canvas, scene_.points, world, closed);
            scene_.points.insert(scene_.points.begin() + std::ptrdiff_t(at), world);
            scene_.params.clear();  // explicit parameters no longer match
            editor_.select(static_cast<int>(at));
        } else if (ev.deleted >= 0 && std::size_t(ev.deleted) < n) {
            scene_.points.erase(scene_.points.begin() + ev.deleted);
            scene_.params.clear();
        } else if (ev.moved && editor_.active() >= 0) {
            const std::size_t a = std::size_t(editor_.active());
            if (a < n) scene_.points[a] = h[a];
            else if (a == n) scene_.ends.start_tangent = (h[a] - scene_.points[0]) * 3.0 / end_interval(false);
            else scene_.ends.end_tangent = (h[a] - scene_.points[n - 1]) * 3.0 / end_interval(true);
        }
        const bool dragging = editor_.active() >= 0;
        if (dragging && !was_dragging) take_baseline();
        refresh();
        if (dragging) measure_change();

        if (show_polygon_) {
            std::vector<P> poly = scene_.points;
            if (closed && poly.size() > 2) poly.push_back(poly.front());
            canvas.dashed_polyline(poly, th.polygon, 1.2f * sc, 5.0f * sc);
        }
        if (!spline_) {
            canvas.notice(error_);
            draw_points(canvas, false);
            return;
        }
        if (show_locality_ && !baseline_.empty() && dragging) {
            // The curve as it was when the drag started, faintly.
            for (const auto& seg : baseline_) canvas.polyline(seg, th.muted_text, 1.0f * sc);
        }
        const bool shade = show_locality_ && !change_.empty();
        for (std::size_t i = 0; i < bezier_.size(); ++i) {
            const CubicHermite<P> seg = spline_->segment(i);
            const int samples = samples_for_polygon(canvas.view(), {bezier_[i].begin(), bezier_[i].end()}, 3.0, 4, 2048);
            ImU32 colour = th.curve;
            float width = 2.5f * sc;
            if (shade) {
                const float k = change_[i];
                colour = mix(th.curve, th.series_color(0), k);
                width = (2.5f + 4.0f * k) * sc;
            }
            canvas.polyline(sample_curve([&](double t) { return seg.evaluate(t); }, 0.0, 1.0, samples), colour,
                            width);
        }
        if (shade) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "%d of %d segments changed", changed_,
                          static_cast<int>(spline_->segment_count()));
            const glm::dvec2 corner = canvas.view().viewport_origin() +
                                      glm::dvec2(12.0 * sc, 40.0 * sc + ImGui::GetFontSize());
            canvas.label(canvas.view().to_world(corner), buf, th.series_color(0), {0, 0});
        }
        if (show_comb_) draw_comb(canvas);
        if (clamped) {
            const auto hs = legacy_handles();
            canvas.arrow(scene_.points[0], hs[n], th.tangent, 2.0f * sc);
            canvas.arrow(scene_.points[n - 1], hs[n + 1], th.tangent, 2.0f * sc);
        }
        draw_points(canvas, clamped);
    }

    state::Json save_state() const override {
        state::Json j = state::curve_scene_fields<P>(state::CurveScene<P>{scene_});
        return j;
    }

    std::string load_state(const state::Json& doc) override {
        auto scene = state::parse_curve_scene<P>({kId, doc});
        if (!scene) return scene.error();
        const Scene& s = std::get<Scene>(scene.value());
        if (s.points.size() < 2) return "\"points\" needs at least 2 points, got " + std::to_string(s.points.size());
        const std::size_t want = s.points.size() + (s.ends.condition == EndCondition::Closed ? 1 : 0);
        if (!s.params.empty() && s.params.size() != want)
            return "\"params\" must have " + std::to_string(want) + " entries (one per point" +
                   (s.ends.condition == EndCondition::Closed ? " plus the closing seam" : "") + "), got " +
                   std::to_string(s.params.size());
        scene_ = s;
        editor_.select(-1);
        baseline_.clear();
        change_.clear();
        refresh();
        return "";
    }

    // The points, then (clamped) the tips of the two end-tangent handles,
    // drawn where the end segments' inner Bezier points lie: p ± h m / 3.
    std::vector<P> legacy_handles() const override {
        std::vector<P> h = scene_.points;
        const std::size_t n = h.size();
        if (scene_.ends.condition == EndCondition::Clamped && n >= 2) {
            h.push_back(scene_.points[0] + scene_.ends.start_tangent * end_interval(false) / 3.0);
            h.push_back(scene_.points[n - 1] + scene_.ends.end_tangent * end_interval(true) / 3.0);
        }
        return h;
    }

    OverlayList overlays() override {
        return {{"polygon", "Data polygon", 'p', &show_polygon_},
                {"locality", "Shade segments a drag changes", 'l', &show_locality_},
                {"comb", "Curvature comb", 'c', &show_comb_}};
    }

    std::vector<std::string> formulas() const override {
        return {R"(p_{i-1}''(u_i) = p_i''(u_i)\quad\text{at every interior knot})",
                R"(h_i\,m_{i-1} + 2(h_{i-1} + h_i)\,m_i + h_{i-1}\,m_{i+1} = 3\,(h_i\,d_{i-1} + h_{i-1}\,d_i),\qquad d_i = \frac{P_{i+1} - P_i}{h_i})",
                R"(\text{natural: } p''(u_0) = p''(u_n) = 0\qquad \text{clamped: } p'(u_0) = T_0,\ p'(u_n) = T_n)"};
    }

    std::string explanation() const override {
        return "A natural cubic spline asks for more than Catmull-Rom: through every point, and C² at every knot "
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
               "plot shows the C² part: κ bends at the knots but never jumps.";
    }

    std::vector<Preset> presets() const override {
        const state::Json wave = {{-4, -1}, {-2.5, 1.5}, {-0.5, 0.5}, {1, 2}, {2.5, -0.5}, {4, 1}};
        const state::Json loop = {{-3, 0}, {-1.5, 2}, {1, 2.2}, {3, 0.5}, {2, -2}, {-1, -1.8}};
        const state::Json uneven = {{-4, 0}, {-3.6, 0.6}, {-3.2, 0}, {1, 1.5}, {4, -0.5}};
        return {{"Natural wave", {{"points", wave}, {"boundary", "natural"}, {"parameterization", "uniform"}}},
                {"Clamped ends",
                 {{"points", wave},
                  {"boundary", "clamped"},
                  {"end_tangents", {{3, 0}, {3, 0}}},
                  {"parameterization", "uniform"}}},
                {"Not-a-knot", {{"points", wave}, {"boundary", "not-a-knot"}, {"parameterization", "uniform"}}},
                {"Closed loop", {{"points", loop}, {"boundary", "closed"}, {"parameterization", "uniform"}}},
                {"Closed loop, chord length",
                 {{"points", loop}, {"boundary", "closed"}, {"parameterization", "chord-length"}}},
                {"Uneven spacing, uniform", {{"points", uneven}, {"boundary", "natural"}, {"parameterization", "uniform"}}},
                {"Uneven spacing, chord length",
                 {{"points", uneven}, {"boundary", "natural"}, {"parameterization", "chord-length"}}}};
    }

    std::optional<PiecewiseCurve<P>> inspected_curve() const override {
        auto spline = build(scene_);
        if (!spline) return std::nullopt;
        return piecewise_from(spline.value(), scene_.ends.condition == EndCondition::Closed);
    }

private:
    static Result<Spline> build(const Scene& s) {
        if (!s.params.empty()) return natural_cubic_spline(s.points, s.params, s.ends);
        return natural_cubic_spline(s.points, s.parameterization, s.ends);
    }

    // h of the first (or last) segment, for the clamped handles; 1 without a curve.
    double end_interval(bool last) const {
        if (!spline_ || spline_->params().size() < 2) return 1.0;
        const auto& u = spline_->params();
        return last ? u[u.size() - 1] - u[u.size() - 2] : u[1] - u[0];
    }

    void set_condition(EndCondition c) {
        if (c == scene_.ends.condition) return;
        if (c == EndCondition::Clamped) {
            // Start from the tangents the curve has now, so nothing jumps.
            if (spline_ && scene_.ends.condition != EndCondition::Closed) {
                scene_.ends.start_tangent = spline_->tangents().front();
                scene_.ends.end_tangent = spline_->tangents().back();
            } else if (scene_.points.size() >= 2) {
                const std::size_t n = scene_.points.size();
                scene_.ends.start_tangent = scene_.points[1] - scene_.points[0];
                scene_.ends.end_tangent = scene_.points[n - 1] - scene_.points[n - 2];
            }
        }
        // Explicit parameters have one more entry when closed.
        if ((c == EndCondition::Closed) != (scene_.ends.condition == EndCondition::Closed)) scene_.params.clear();
        scene_.ends.condition = c;
    }

    void refresh() {
        if (cached_ && same_scene(cached_scene_, scene_)) return;
        const bool shape_only = cached_ && cached_scene_.points.size() == scene_.points.size() &&
                                cached_scene_.ends.condition == scene_.ends.condition;
        cached_scene_ = scene_;
        cached_ = true;
        bezier_.clear();
        // A change that is not a drag of the same configuration ends the locality view.
        if (!(shape_only && editor_.active() >= 0)) {
            baseline_.clear();
            change_.clear();
        }
        auto spline = build(scene_);
        if (!spline) {
            spline_.reset();
            error_ = friendly(spline.error());
            return;
        }
        spline_ = std::move(spline).value();
        bezier_ = spline_->to_bezier_segments();
    }

    std::string friendly(const std::string& err) const {
        const std::size_t n = scene_.points.size();
        const EndCondition c = scene_.ends.condition;
        if (n < minimum_points(c))
            return std::string("The ") + boundary_name(c) + " boundary needs at least " +
                   std::to_string(minimum_points(c)) + " points: double-click to add one.";
        if (err.find("coincide") != std::string::npos || err.find("zero") != std::string::npos)
            return "Two neighbouring points coincide, so their chord-length interval is zero. Move one of them, "
                   "or switch to uniform parameters.";
        return "This configuration has no spline: " + err + ".";
    }

    void take_baseline() {
        baseline_.clear();
        change_.clear();
        if (!spline_) return;
        baseline_.resize(spline_->segment_count());
        for (std::size_t i = 0; i < baseline_.size(); ++i) {
            const CubicHermite<P> seg = spline_->segment(i);
            baseline_[i] = sample_curve([&](double t) { return seg.evaluate(t); }, 0.0, 1.0, kLocalitySamples);
        }
    }

    // Per segment, the largest distance between its samples now and at the
    // start of the drag, mapped to [0, 1] on a log scale (1 = the most
    // changed segment, 0 = unchanged or a ten-thousandth of that).
    void measure_change() {
        if (!spline_ || baseline_.size() != spline_->segment_count()) {
            change_.clear();
            return;
        }
        std::vector<double> raw(baseline_.size(), 0.0);
        double most = 0.0;
        for (std::size_t i = 0; i < baseline_.size(); ++i) {
            const CubicHermite<P> seg = spline_->segment(i);
            for (int k = 0; k <= kLocalitySamples; ++k)
                raw[i] = std::max(raw[i], glm::length(seg.evaluate(double(k) / kLocalitySamples) - baseline_[i][std::size_t(k)]));
            most = std::max(most, raw[i]);
        }
        const double scale = std::max(1e-12, glm::length(bounds_of(scene_.points).max - bounds_of(scene_.points).min));
        const double pixel = 1.0 / std::max(1e-12, pixels_per_unit_);
        change_.assign(raw.size(), 0.0f);
        changed_ = visibly_changed_ = 0;
        for (std::size_t i = 0; i < raw.size(); ++i) {
            if (raw[i] > 1e-9 * scale) ++changed_;
            if (raw[i] > pixel) ++visibly_changed_;
            if (most > 0 && raw[i] > 0)
                change_[i] = static_cast<float>(std::clamp(1.0 + std::log10(raw[i] / most) / 4.0, 0.0, 1.0));
        }
    }

    void draw_comb(Canvas& canvas) {
        const Theme& th = canvas.theme();
        const float sc = canvas.ui_scale();
        const std::size_t segs = spline_->segment_count();
        // Dense tips (curvature peaks are narrow), a tooth every third sample.
        const int per = static_cast<int>(std::clamp<std::size_t>(4000 / std::max<std::size_t>(segs, 1), 3, 48));
        double most = 0.0;
        std::vector<CombTooth> teeth;
        teeth.reserve(segs * std::size_t(per + 1));
        for (std::size_t i = 0; i < segs; ++i) {
            const CubicHermite<P> seg = spline_->segment(i);
            for (int k = 0; k <= per; ++k) {
                const double t = double(k) / per;
                teeth.push_back(comb_tooth(seg.evaluate(t), seg.derivative(t), seg.second_derivative(t), 1.0));
                most = std::max(most, std::abs(teeth.back().curvature));
            }
        }
        if (!(most > 0) || !std::isfinite(most)) return;
        const Bounds<P> b = bounds_of(scene_.points);
        // Longest tooth: 15% of the figure. Teeth point away from the centre
        // of curvature (tip = foot − c κ n), so they do not cross the curve.
        const double scale = -0.15 * glm::length(b.max - b.min) / most;
        const ImU32 c = mix(th.series_color(1), th.background, 0.35f);
        std::vector<P> tips;
        tips.reserve(teeth.size());
        for (std::size_t i = 0; i < teeth.size(); ++i) {
            const P tip = teeth[i].foot + scale * teeth[i].curvature * teeth[i].normal;
            if (i % 3 == 0) canvas.polyline({teeth[i].foot, tip}, c, 1.0f * sc);
            tips.push_back(tip);
        }
        canvas.polyline(tips, th.series_color(1), 1.5f * sc);
    }

    void draw_points(Canvas& canvas, bool clamped) {
        const Theme& th = canvas.theme();
        const std::vector<P> h = legacy_handles();
        for (std::size_t i = 0; i < h.size(); ++i) {
            const int idx = static_cast<int>(i);
            const bool hot = idx == editor_.hovered() || idx == editor_.active();
            const bool tangent = i >= scene_.points.size();
            const float r = canvas.handle_radius() * (hot ? 1.35f : 1.0f) * (tangent ? 0.8f : 1.0f);
            const ImU32 fill = idx == editor_.active() ? th.point_active
                               : hot                   ? th.point_hover
                               : tangent               ? th.tangent
                                                       : th.point;
            canvas.point(h[i], r, fill, th.point_outline);
            if (!tangent) canvas.label(h[i], "P" + std::to_string(i), th.text);
        }
        if (clamped && h.size() == scene_.points.size() + 2) {
            canvas.label(h[h.size() - 2], "T₀", th.tangent);
            canvas.label(h[h.size() - 1], "T" + subscript(scene_.points.size() - 1), th.tangent);
        }
    }

    // Signed curvature over the parameter, one polyline per segment so a jump
    // at a knot would show; knots as vertical lines.
    void curvature_plot(const Theme& th, float sc) {
        const std::size_t segs = spline_->segment_count();
        const auto& u = spline_->params();
        const int per = static_cast<int>(std::clamp<std::size_t>(600 / std::max<std::size_t>(segs, 1), 2, 40));
        std::vector<std::vector<double>> k(segs);
        double most = 0.0, lo = 0.0, hi = 0.0, jump = 0.0;
        for (std::size_t i = 0; i < segs; ++i) {
            const CubicHermite<P> seg = spline_->segment(i);
            k[i].resize(std::size_t(per) + 1);
            for (int j = 0; j <= per; ++j) {
                k[i][std::size_t(j)] = segment_curvature(seg, double(j) / per);
                const double kappa = k[i][std::size_t(j)];
                if (!std::isfinite(kappa)) continue;
                most = std::max(most, std::abs(kappa));
                lo = std::min(lo, kappa);
                hi = std::max(hi, kappa);
            }
            if (i > 0) jump = std::max(jump, std::abs(k[i].front() - k[i - 1].back()));
        }
        if (scene_.ends.condition == EndCondition::Closed && segs > 1)
            jump = std::max(jump, std::abs(k.front().front() - k.back().back()));
        // The y range always holds 0, so the sign of κ reads off the plot.
        if (!(hi > lo)) hi = 1.0;
        const double margin = 0.08 * (hi - lo);
        lo -= margin;
        hi += margin;

        ImGui::TextUnformatted("Signed curvature κ(u); knots dotted");
        const PlotArea area = reserve_plot_area(140.0f * sc, th, true);
        const ImVec2 p0 = area.p0, p1 = area.p1;
        const float width = area.width, height = area.height;
        ImDrawList* dl = area.draw_list;
        const float pad = 4 * sc;
        const double u0 = u.front(), u1 = u.back();
        const auto sx = [&](double x) { return p0.x + pad + float((x - u0) / (u1 - u0)) * (width - 2 * pad); };
        const auto sy = [&](double y) {
            return p1.y - pad - float((std::clamp(y, lo, hi) - lo) / (hi - lo)) * (height - 2 * pad);
        };
        dl->PushClipRect(p0, p1, true);
        dl->AddLine({p0.x, sy(0)}, {p1.x, sy(0)}, th.grid);
        const int hot = editor_.active() >= 0 ? editor_.active() : editor_.hovered();
        for (std::size_t i = 0; i < u.size(); ++i) {
            const float x = sx(u[i]);
            const bool is_hot = hot >= 0 && (std::size_t(hot) == i ||
                                            (scene_.ends.condition == EndCondition::Closed && hot == 0 && i + 1 == u.size()));
            const ImU32 c = is_hot ? th.marker : th.muted_text;
            for (float y = p0.y; y < p1.y; y += 6 * sc) dl->AddLine({x, y}, {x, std::min(y + 3 * sc, p1.y)}, c, sc);
        }
        std::vector<ImVec2> pts(std::size_t(per) + 1);
        for (std::size_t i = 0; i < segs; ++i) {
            for (int j = 0; j <= per; ++j) {
                const double x = u[i] + (u[i + 1] - u[i]) * j / per;
                const double y = k[i][std::size_t(j)];
                pts[std::size_t(j)] = {sx(x), sy(std::isfinite(y) ? y : 0.0)};
            }
            dl->AddPolyline(pts.data(), per + 1, th.series_color(1), ImDrawFlags_None, 2.0f * sc);
        }
        dl->PopClipRect();
        char buf[96];
        std::snprintf(buf, sizeof buf, "|κ| ≤ %.3g; largest jump at a knot: %.1e", most, jump);
        ImGui::TextUnformatted(buf);
    }

    Scene scene_;
    PointEditor editor_;
    bool show_polygon_ = true;
    bool show_locality_ = true;
    bool show_comb_ = false;
    double pixels_per_unit_ = 100.0;  // of the canvas, for "more than a pixel"

    bool cached_ = false;
    Scene cached_scene_;
    std::optional<Spline> spline_;
    std::string error_;
    std::vector<std::array<P, 4>> bezier_;

    // Locality: the curve when the drag started, and the change per segment.
    std::vector<std::vector<P>> baseline_;
    std::vector<float> change_;
    int changed_ = 0;
    int visibly_changed_ = 0;
};

}  // namespace

SPLINELAB_REGISTER_LEGACY_DEMO(50, "natural-cubic", "Natural cubic splines",
                        "C² interpolation from one tridiagonal solve: smooth curvature, no local control",
                        NaturalCubicDemo<false>);
SPLINELAB_REGISTER_LEGACY_DEMO(55, "natural-cubic-closed", "Closed natural cubic splines",
                        "A periodic C² spline through a loop of points: the seam is a knot like any other",
                        NaturalCubicDemo<true>);

}  // namespace splinelab::ui
