#include "parameter_axis.hpp"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

namespace splinelab::ui {

void parameter_axis(const std::vector<double>& nodes, double marker, std::pair<double, double> domain,
                    const Theme& th, float s) {
    const float w = ImGui::GetContentRegionAvail().x, h = 30.0f * s;
    const ImVec2 o = ImGui::GetCursorScreenPos();
    ImGui::Dummy({w, h});
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float pad = 12.0f * s, y = o.y + 10.0f * s;
    const double a = domain.first, span = std::max(domain.second - a, 1e-12);
    const auto sx = [&](double t) { return o.x + pad + float((t - a) / span) * (w - 2 * pad); };
    dl->AddLine({sx(a), y}, {sx(a + span), y}, th.axis, 1.5f * s);
    for (std::size_t i = 0; i < nodes.size(); ++i) dl->AddCircleFilled({sx(nodes[i]), y}, 3.5f * s, th.series_color(int(i)));
    const float x = sx(marker);
    dl->AddTriangleFilled({x, y + 3 * s}, {x - 5 * s, y + 11 * s}, {x + 5 * s, y + 11 * s}, th.marker);
    char lo[24], hi[24];
    std::snprintf(lo, sizeof lo, "%.3g", a);
    std::snprintf(hi, sizeof hi, "%.3g", a + span);
    dl->AddText({sx(a) - 4 * s, y + 5 * s}, th.muted_text, lo);
    dl->AddText({sx(a + span) - ImGui::CalcTextSize(hi).x + 4 * s, y + 5 * s}, th.muted_text, hi);
}

}  // namespace splinelab::ui
