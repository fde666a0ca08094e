#include "theme.hpp"

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace splinelab::ui {

Theme make_theme(bool dark) {
    Theme t;
    t.dark = dark;
    if (dark) {
        t.background = IM_COL32(12, 14, 18, 255);
        t.grid = IM_COL32(40, 46, 56, 255);
        t.axis = IM_COL32(80, 90, 105, 255);
        t.text = IM_COL32(240, 240, 240, 255);
        t.muted_text = IM_COL32(170, 176, 186, 255);
        t.curve = IM_COL32(255, 255, 255, 255);
        t.polygon = IM_COL32(150, 160, 175, 255);
        t.hull_fill = IM_COL32(90, 140, 255, 40);
        t.hull_edge = IM_COL32(110, 160, 255, 150);
        t.point = IM_COL32(255, 210, 60, 255);
        t.point_outline = IM_COL32(0, 0, 0, 255);
        t.point_hover = IM_COL32(255, 255, 255, 255);
        t.point_active = IM_COL32(255, 120, 40, 255);
        t.tangent = IM_COL32(90, 220, 255, 255);
        t.marker = IM_COL32(255, 80, 80, 255);
        t.notice_fill = IM_COL32(90, 30, 30, 235);
        t.notice_text = IM_COL32(255, 255, 255, 255);
        t.focus_ring = IM_COL32(255, 110, 255, 255);
        t.series = {IM_COL32(230, 159, 0, 255),   IM_COL32(86, 180, 233, 255), IM_COL32(0, 200, 140, 255),
                    IM_COL32(240, 228, 66, 255),  IM_COL32(60, 140, 255, 255), IM_COL32(255, 110, 40, 255),
                    IM_COL32(220, 130, 190, 255), IM_COL32(200, 200, 200, 255)};
    } else {
        t.background = IM_COL32(255, 255, 255, 255);
        t.grid = IM_COL32(228, 231, 236, 255);
        t.axis = IM_COL32(170, 176, 186, 255);
        t.text = IM_COL32(0, 0, 0, 255);
        t.muted_text = IM_COL32(70, 76, 86, 255);
        t.curve = IM_COL32(0, 0, 0, 255);
        t.polygon = IM_COL32(110, 118, 130, 255);
        t.hull_fill = IM_COL32(40, 90, 220, 30);
        t.hull_edge = IM_COL32(40, 90, 220, 200);  // 3.8:1 on white (WCAG 1.4.11)
        t.point = IM_COL32(0, 90, 200, 255);
        t.point_outline = IM_COL32(255, 255, 255, 255);
        t.point_hover = IM_COL32(215, 100, 0, 255);
        t.point_active = IM_COL32(210, 40, 40, 255);
        t.tangent = IM_COL32(0, 150, 90, 255);
        t.marker = IM_COL32(210, 0, 60, 255);
        t.notice_fill = IM_COL32(255, 236, 200, 245);
        t.notice_text = IM_COL32(60, 20, 0, 255);
        t.focus_ring = IM_COL32(150, 0, 150, 255);
        t.series = {IM_COL32(213, 94, 0, 255),   IM_COL32(0, 114, 178, 255), IM_COL32(0, 158, 115, 255),
                    IM_COL32(204, 121, 167, 255), IM_COL32(180, 120, 0, 255), IM_COL32(130, 90, 210, 255),
                    IM_COL32(120, 120, 120, 255), IM_COL32(0, 0, 0, 255)};
    }
    return t;
}

void apply_imgui_style(const Theme& theme, float ui_scale) {
    ImGuiStyle style;
    if (theme.dark) {
        ImGui::StyleColorsDark(&style);
        style.Colors[ImGuiCol_WindowBg] = ImVec4(0.07f, 0.08f, 0.10f, 1.0f);
        style.Colors[ImGuiCol_Text] = ImVec4(1, 1, 1, 1);
    } else {
        ImGui::StyleColorsLight(&style);
        style.Colors[ImGuiCol_WindowBg] = ImVec4(0.96f, 0.96f, 0.97f, 1.0f);
        style.Colors[ImGuiCol_Text] = ImVec4(0, 0, 0, 1);
        style.Colors[ImGuiCol_Border] = ImVec4(0.55f, 0.57f, 0.60f, 1.0f);
        style.Colors[ImGuiCol_FrameBg] = ImVec4(1, 1, 1, 1);
    }
    style.FrameBorderSize = 1.0f;
    style.FrameRounding = 3.0f;
    style.GrabMinSize = 14.0f;
    style.WindowRounding = 0.0f;
    style.ScaleAllSizes(ui_scale);
    ImGui::GetStyle() = style;
}

ImU32 with_alpha(ImU32 c, float alpha) {
    const auto a = static_cast<ImU32>(std::clamp(alpha, 0.0f, 1.0f) * float((c >> IM_COL32_A_SHIFT) & 0xFF));
    return (c & ~IM_COL32_A_MASK) | (a << IM_COL32_A_SHIFT);
}

ImU32 series_colour_avoiding(const Theme& theme, std::size_t i, std::initializer_list<ImU32> avoid) {
    const auto near = [](ImU32 a, ImU32 b) {
        int d = 0;
        for (int shift : {IM_COL32_R_SHIFT, IM_COL32_G_SHIFT, IM_COL32_B_SHIFT})
            d += std::abs(int((a >> shift) & 0xFF) - int((b >> shift) & 0xFF));
        return d < 120;
    };
    std::vector<ImU32> usable;
    for (ImU32 c : theme.series) {
        bool ok = true;
        for (ImU32 a : avoid) ok = ok && !near(c, a);
        if (ok) usable.push_back(c);
    }
    return usable.empty() ? theme.curve : usable[i % usable.size()];
}

}  // namespace splinelab::ui
