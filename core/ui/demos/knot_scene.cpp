#include "knot_scene.hpp"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "state/json_fields.hpp"
#include "state/limits.hpp"

namespace splinelab::ui {

// [SECTION] points

std::vector<std::string> point_names(const View2D& view, const std::vector<glm::dvec2>& points) {
    std::vector<std::string> names(points.size());
    std::vector<std::size_t> shown_as(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        shown_as[i] = i;
        names[i] = "P" + std::to_string(i);
        const glm::dvec2 s = view.to_screen(points[i]);
        for (std::size_t j : {i - 1, std::size_t(0)}) {
            if (i == 0 || glm::length(view.to_screen(points[j]) - s) >= 3.0) continue;
            shown_as[i] = shown_as[j];
            names[shown_as[i]] += " = P" + std::to_string(i);
            names[i].clear();
            break;
        }
    }
    return names;
}

void point_label(Canvas& canvas, glm::dvec2 at, const std::string& text, ImU32 color, float radius_px) {
    const double s = canvas.ui_scale();
    const double gap = 4.0 + double(radius_px) / s;  // in unscaled pixels, as Canvas::label takes them
    const double width = double(ImGui::CalcTextSize(text.c_str()).x);
    const double right = canvas.view().viewport_origin().x + canvas.view().viewport_size().x;
    const bool flip = canvas.view().to_screen(at).x + gap * s + width > right - 4.0;
    // Flipped labels go below the point, clear of the labels of points on its row.
    const double below = gap + double(ImGui::GetFontSize()) / s;
    canvas.label(at, text, color, flip ? glm::dvec2{-gap - width / s, below} : glm::dvec2{gap, -gap});
}

// [SECTION] sampling

std::vector<SpanSamples> sample_spans(const View2D& view, const KnotVector& knots,
                                      const std::vector<glm::dvec2>& control,
                                      const std::function<glm::dvec2(double)>& eval) {
    std::vector<SpanSamples> out;
    const std::vector<double>& t = knots.values();
    const auto p = static_cast<std::size_t>(knots.degree());
    const std::size_t n = std::min(control.size(), knots.control_count());
    const glm::dvec2 v0 = view.viewport_origin() - glm::dvec2(8.0), v1 = v0 + view.viewport_size() + glm::dvec2(16.0);
    std::size_t piece = 0;
    for (std::size_t i = p; i < n; ++i) {
        if (!(t[i] < t[i + 1])) continue;
        glm::dvec2 lo(1e300), hi(-1e300), prev{};
        double len = 0;
        for (std::size_t j = i - p; j <= i; ++j) {
            const glm::dvec2 s = view.to_screen(control[j]);
            lo = glm::min(lo, s);
            hi = glm::max(hi, s);
            if (j > i - p) len += glm::length(s - prev);
            prev = s;
        }
        const bool visible = hi.x >= v0.x && lo.x <= v1.x && hi.y >= v0.y && lo.y <= v1.y;
        if (visible && std::isfinite(len)) {
            const int count = std::clamp(static_cast<int>(len / 3.0), 2, 256);
            SpanSamples s{i, piece, {}};
            s.points.reserve(static_cast<std::size_t>(count) + 1);
            for (int k = 0; k <= count; ++k) s.points.push_back(eval(t[i] + (t[i + 1] - t[i]) * k / count));
            out.push_back(std::move(s));
        }
        ++piece;
    }
    return out;
}

void draw_span_samples(Canvas& canvas, const std::vector<SpanSamples>& spans, ImU32 color, float thickness) {
    std::vector<glm::dvec2> run;
    for (std::size_t k = 0; k < spans.size(); ++k) {
        const bool joins = k > 0 && spans[k].piece == spans[k - 1].piece + 1;
        if (!joins) {
            canvas.polyline(run, color, thickness);
            run.clear();
        }
        run.insert(run.end(), spans[k].points.begin() + (joins ? 1 : 0), spans[k].points.end());
    }
    canvas.polyline(run, color, thickness);
}

}  // namespace splinelab::ui
