#include "view3d.hpp"

#include <algorithm>

#include <imgui.h>

namespace splinelab::ui::view3d {
namespace {

// A surface colour: the series colour softened towards the background (a
// pastel in the light theme, muted in the dark one), times the brightness.
ImU32 shade(ImU32 color, ImU32 background, double intensity) {
    const ImVec4 c = ImGui::ColorConvertU32ToFloat4(color), b = ImGui::ColorConvertU32ToFloat4(background);
    const float k = static_cast<float>(std::clamp(intensity, 0.0, 1.0));
    const auto mix = [k](float x, float y) { return (0.6f * x + 0.4f * y) * k; };
    return ImGui::ColorConvertFloat4ToU32({mix(c.x, b.x), mix(c.y, b.y), mix(c.z, b.z), 1.0f});
}

}  // namespace

std::vector<glm::dvec2> projected(const OrbitCamera& camera, const std::vector<glm::dvec3>& points) {
    std::vector<glm::dvec2> out;
    out.reserve(points.size());
    const auto project = camera.projector();
    for (const auto& p : points) out.push_back(project(p).image);
    return out;
}

void polyline3(Canvas& canvas, const OrbitCamera& camera, const std::vector<glm::dvec3>& points, ImU32 color,
               float width, bool dashed) {
    std::vector<glm::dvec2> run;
    const auto flush = [&] {
        if (dashed) canvas.dashed_polyline(run, color, width, 5.0f * canvas.ui_scale());
        else canvas.polyline(run, color, width);
        run.clear();
    };
    const auto project = camera.projector();
    for (const auto& p : points) {
        const auto q = project(p);
        if (!q.visible) {
            flush();
            continue;
        }
        run.push_back(q.image);
    }
    flush();
}

void arrow3(Canvas& canvas, const OrbitCamera& camera, glm::dvec3 from, glm::dvec3 to, ImU32 color, const char* name) {
    const auto a = camera.project(from), b = camera.project(to);
    if (!a.visible || !b.visible) return;
    canvas.arrow(a.image, b.image, color, 2.5f * canvas.ui_scale());
    canvas.label(b.image, name, color);
}

void draw_shaded_mesh(Canvas& canvas, const OrbitCamera& camera, const SurfaceTessellation& mesh,
                      const std::vector<std::uint32_t>& triangles) {
    const Theme& th = canvas.theme();
    std::vector<OrbitCamera::Projected> proj(mesh.positions.size());
    const auto project = camera.projector();
    for (std::size_t k = 0; k < proj.size(); ++k) proj[k] = project(mesh.positions[k]);
    struct Tri {
        double depth;
        std::uint32_t first;
    };
    std::vector<Tri> order;
    order.reserve(triangles.size() / 3);
    for (std::uint32_t t = 0; t + 2 < triangles.size(); t += 3) {
        const auto &a = proj[triangles[t]], &b = proj[triangles[t + 1]], &c = proj[triangles[t + 2]];
        if (a.visible && b.visible && c.visible) order.push_back({a.depth + b.depth + c.depth, t});
    }
    // Painter's algorithm: farthest first, so nearer triangles cover them.
    std::sort(order.begin(), order.end(), [](const Tri& x, const Tri& y) { return x.depth > y.depth; });
    const glm::dvec3 eye = camera.eye();
    const double grow = 0.5 / canvas.view().pixels_per_unit();
    // Above and to the left of the eye, so curvature shows as a gradient.
    const glm::dvec3 light = glm::normalize(-0.5 * camera.forward() + 0.8 * camera.up() - 0.6 * camera.right());
    std::vector<glm::dvec2> corners(3);
    for (const Tri& tri : order) {
        const std::uint32_t i0 = triangles[tri.first], i1 = triangles[tri.first + 1], i2 = triangles[tri.first + 2];
        // The surface normals at the corners are unit and never NaN (the
        // math library takes limits at degenerate points); average them.
        glm::dvec3 n = mesh.normals[i0] + mesh.normals[i1] + mesh.normals[i2];
        n = glm::length(n) > 1e-9 ? glm::normalize(n) : mesh.normals[i0];
        const glm::dvec3 centre = (mesh.positions[i0] + mesh.positions[i1] + mesh.positions[i2]) / 3.0;
        const bool front = glm::dot(n, eye - centre) >= 0.0;
        if (!front) n = -n;  // two-sided lighting: the back is lit too, in its own colour
        const double lambert = std::max(0.0, glm::dot(n, light));
        const ImU32 fill = shade(front ? th.series_color(0) : th.series_color(1), th.background, 0.3 + 0.7 * lambert);
        // Grown by half a pixel, so anti-aliased edges of neighbours overlap
        // instead of letting the background show through as seams.
        corners = {proj[i0].image, proj[i1].image, proj[i2].image};
        const glm::dvec2 mid = (corners[0] + corners[1] + corners[2]) / 3.0;
        for (auto& q : corners) {
            const double len = glm::length(q - mid);
            if (len > 0.0) q += (q - mid) * (grow / len);
        }
        canvas.filled_convex(corners, fill);
    }
}

}  // namespace splinelab::ui::view3d
