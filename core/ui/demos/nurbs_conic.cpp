#include "nurbs_conic.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include <imgui.h>

#include "i18n/translate.hpp"
#include "ui/result_table.hpp"

namespace splinelab::ui {

void draw_reference(Canvas& canvas, const NurbsCurve<glm::dvec2>& c, const Conic& r) {
    const Theme& th = canvas.theme();
    const float s = canvas.ui_scale();
    std::vector<glm::dvec2> conic;
    for (int k = 0; k <= 256; ++k) {
        const double a = 2.0 * 3.14159265358979323846 * k / 256.0;
        conic.push_back(r.center + std::cos(a) * r.axis_u + std::sin(a) * r.axis_v);
    }
    canvas.dashed_polyline(conic, th.tangent, 1.5f * s, 6.0f * s);
    const std::string text =
        i18n::format(i18n::tr("max radial error {error}"), {{"error", format_cell(conic_error(c, r), "%.1e")}});
    // In the canvas's lower right corner, clear of the points and their labels.
    const glm::dvec2 corner = canvas.view().viewport_origin() + canvas.view().viewport_size();
    const double w = double(ImGui::CalcTextSize(text.c_str()).x);
    canvas.label(canvas.view().to_world(corner - glm::dvec2(w + 16.0 * s, 12.0 * s)), text, th.tangent, {0, 0});
}

}  // namespace splinelab::ui
