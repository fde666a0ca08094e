#include "bspline_common.hpp"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

namespace splinelab::ui {

using state::KnotMode;

// [SECTION] scene edits

std::string refit_custom_knots(KnotScene& scene, int old_degree) {
    if (scene.knot_mode != KnotMode::Custom) return "";
    if (KnotVector::from_values(scene.knots, scene.degree, scene.points.size())) return "";
    auto adapted = adapt_custom_knots(scene.knots, old_degree, scene.degree, scene.points.size());
    if (adapted.empty() || !KnotVector::from_values(adapted, scene.degree, scene.points.size())) {
        scene.knot_mode = KnotMode::OpenUniform;
        scene.knots.clear();
        return "The custom knots no longer fit, so the knots are open-uniform again.";
    }
    scene.knots = std::move(adapted);
    return "Custom knots adjusted to " + std::to_string(scene.knots.size()) + " knots (n + p + 1), with clamped ends.";
}

std::string set_scene_degree(KnotScene& scene, int p, int max_degree) {
    const int old = scene.degree;
    scene.degree = std::clamp(p, 1, max_degree);
    return refit_custom_knots(scene, old);
}

std::string set_scene_knot_mode(KnotScene& scene, KnotMode mode) {
    if (mode == KnotMode::Custom && scene.knot_mode != KnotMode::Custom) {
        auto kv = scene_knots(scene);
        if (!kv) return "Add control points first: there are no knots to start from.";
        scene.knots = kv->values();
    }
    scene.knot_mode = mode;
    return "";
}

std::optional<std::string> multiplicity_buttons(KnotEditor& editor, std::vector<double>& knots, int degree,
                                                std::size_t control_count) {
    std::optional<std::string> err;
    if (ImGui::Button("Raise multiplicity")) err = editor.raise_multiplicity(knots, degree, control_count);
    ImGui::SameLine();
    if (ImGui::Button("Lower")) err = editor.lower_multiplicity(knots, degree, control_count);
    return err;
}

// [SECTION] state checks

std::string check_demo_degree(const KnotScene& scene, int max_degree) {
    if (scene.degree <= max_degree) return "";
    return "\"degree\" must be between 1 and " + std::to_string(max_degree) + " in this demo, got " +
           std::to_string(scene.degree);
}

std::string check_custom_knots(const KnotScene& scene) {
    if (scene.knot_mode != KnotMode::Custom) return "";
    if (auto kv = KnotVector::from_values(scene.knots, scene.degree, scene.points.size()); !kv)
        return "\"knots\": " + kv.error();
    return "";
}

std::string too_few_points_message(int degree, std::size_t n) {
    const auto need = static_cast<std::size_t>(degree) + 1;
    return "Degree " + std::to_string(degree) + " needs at least " + std::to_string(need) +
           " control points, there are " + std::to_string(n) + ". Double-click to add points, or lower the degree.";
}

// [SECTION] canvas

void draw_point_at_u(Canvas& canvas, glm::dvec2 c, double u) {
    const Theme& th = canvas.theme();
    canvas.point(c, 5.0f * canvas.ui_scale(), th.marker, th.point_outline);
    char buf[40];
    std::snprintf(buf, sizeof buf, "C(%.2f)", u);
    canvas.label(c, buf, th.marker);
}

// [SECTION] parameter sweep

double ParameterSweep::u(double a, double b) const { return a + std::clamp(t, 0.0, 1.0) * (b - a); }

void ParameterSweep::controls(double a, double b) {
    float uf = static_cast<float>(u(a, b));
    if (ImGui::SliderFloat("u", &uf, static_cast<float>(a), static_cast<float>(b), "%.3f"))
        t = std::clamp((double(uf) - a) / (b - a), 0.0, 1.0);
    ImGui::SameLine();
    if (ImGui::Button(playing ? "Pause" : "Play")) playing = !playing;
}

}  // namespace splinelab::ui
