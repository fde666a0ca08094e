#include "function_plot.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <imgui.h>

#include "result_table.hpp"
#include "widgets.hpp"

namespace splinelab::ui {

PlotArea reserve_plot_area(float height, const Theme& theme, bool outline) {
    const float width = ImGui::GetContentRegionAvail().x;
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 p1{p0.x + width, p0.y + height};
    ImGui::Dummy({width, height});
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(p0, p1, theme.background);
    if (outline) dl->AddRect(p0, p1, theme.axis);
    return {p0, p1, width, height, dl};
}

void function_plot(const PlotSpec& spec, const std::function<double(int, double)>& value, const Theme& theme,
                   float ui_scale, float height) {
    ImGui::PushTextWrapPos(0.0f);  // a long title wraps at the panel's edge, never cut off
    ImGui::TextUnformatted(spec.title.c_str());
    ImGui::PopTextWrapPos();
    const PlotArea area = reserve_plot_area(height, theme, true);
    const ImVec2 p0 = area.p0, p1 = area.p1;
    const float width = area.width;
    ImDrawList* dl = area.draw_list;

    const float pad = 4 * ui_scale;
    const auto sx = [&](double x) {
        return p0.x + pad + float((x - spec.x_min) / (spec.x_max - spec.x_min)) * (width - 2 * pad);
    };
    const auto sy = [&](double y) {
        return p1.y - pad - float((y - spec.y_min) / (spec.y_max - spec.y_min)) * (height - 2 * pad);
    };
    if (spec.y_min < 0 && spec.y_max > 0) dl->AddLine({p0.x, sy(0)}, {p1.x, sy(0)}, theme.grid);

    dl->PushClipRect(p0, p1, true);
    std::vector<ImVec2> pts(static_cast<std::size_t>(spec.samples) + 1);
    for (int f = 0; f < spec.function_count; ++f) {
        for (int k = 0; k <= spec.samples; ++k) {
            const double x = spec.x_min + (spec.x_max - spec.x_min) * k / spec.samples;
            pts[std::size_t(k)] = {sx(x), sy(value(f, x))};
        }
        const float w = (f == spec.highlight ? 3.5f : 2.0f) * ui_scale;
        dl->AddPolyline(pts.data(), spec.samples + 1, theme.series_color(f), ImDrawFlags_None, w);
    }
    const bool has_marker = spec.marker >= spec.x_min && spec.marker <= spec.x_max;
    if (has_marker) {
        const float mx = sx(spec.marker);
        dl->AddLine({mx, p0.y}, {mx, p1.y}, theme.marker, 1.5f * ui_scale);
        for (int f = 0; f < spec.function_count; ++f)
            dl->AddCircleFilled({mx, sy(value(f, spec.marker))}, 4 * ui_scale, theme.series_color(f));
    }
    dl->PopClipRect();

    if (has_marker && spec.show_marker_values && spec.function_count > 0) {
        // The weights at the marker, in the functions' colours: this is what
        // "each control point's influence at t" means numerically. As many to
        // a row as fit in the panel, so a large UI scale wraps them.
        for (int f = 0; f < spec.function_count; ++f) {
            const std::string text = std::to_string(f) + ": " + format_cell(value(f, spec.marker), "%.3f");
            if (f > 0) same_line_if_fits(ImGui::CalcTextSize(text.c_str()).x);
            ImGui::PushStyleColor(ImGuiCol_Text, theme.series_color(f));
            ImGui::TextUnformatted(text.c_str());
            ImGui::PopStyleColor();
        }
    }
}

}  // namespace splinelab::ui
