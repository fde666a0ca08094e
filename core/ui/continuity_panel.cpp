#include "continuity_panel.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <imgui.h>

#include "i18n/translate.hpp"
#include "result_table.hpp"
#include "widgets.hpp"

namespace splinelab::ui {

const char* continuity_label(const ContinuityReport& r) {
    if (r.c2) return "C2";
    if (r.c1 && r.g2) return "C1 G2";
    if (r.c1) return "C1";
    if (r.g2) return "G2";
    if (r.g1) return "G1";
    if (r.c0) return "C0";
    // TRANSLATORS: the continuity class of a joint where the pieces do not meet (not even C0).
    return i18n::trc("continuity class", "gap");
}

void continuity_table(const PiecewiseCurve<glm::dvec2>& curve, const Theme& theme) {
    const auto joints = curve.joints();
    if (joints.empty()) {
        fitting_text(i18n::tr("No joints: one polynomial piece."), true);
        return;
    }
    // TRANSLATORS: a column of the continuity table: the tangent angle at a joint.
    const char* headers[] = {"u", "C0", "C1", "C2", "G1", "G2", i18n::trc("table column", "angle")};
    const char* yes_no[] = {i18n::trc("table cell", "yes"), i18n::trc("table cell", "no")};
    std::vector<std::string> u, angle;
    for (const auto& j : joints) {
        u.push_back(format_cell(j.u, "%.3g"));
        angle.push_back(format_cell(j.continuity.tangent_angle * 57.29577951308232, "%.2f°"));
    }
    // Wider than the panel's row (a translation's "yes" and "no", a large UI
    // scale), the table scrolls sideways inside the row: the columns' natural
    // widths, each cell's padding and the borders between them.
    const ImGuiStyle& style = ImGui::GetStyle();
    const auto widest = [](const std::vector<std::string>& cells, const char* header) {
        float w = ImGui::CalcTextSize(header).x;
        for (const std::string& c : cells) w = std::max(w, ImGui::CalcTextSize(c.c_str()).x);
        return w;
    };
    float natural = widest(u, headers[0]) + widest(angle, headers[6]) + 7.0f * (2.0f * style.CellPadding.x + 1.0f);
    for (int c = 1; c <= 5; ++c)
        natural += std::max({ImGui::CalcTextSize(headers[c]).x, ImGui::CalcTextSize(yes_no[0]).x, ImGui::CalcTextSize(yes_no[1]).x});
    const bool wide = natural > ImGui::GetContentRegionAvail().x;
    const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY |
                                  ImGuiTableFlags_ScrollX | ImGuiTableFlags_SizingFixedFit;
    const float rows = static_cast<float>(std::min<std::size_t>(joints.size(), 8) + 1);
    const float height = ImGui::GetTextLineHeightWithSpacing() * (rows + 0.5f) + (wide ? style.ScrollbarSize : 0.0f);
    if (!ImGui::BeginTable("##continuity", 7, flags, {0, height})) return;
    ImGui::TableSetupScrollFreeze(0, 1);
    for (const char* h : headers) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    const ImVec4 yes = ImGui::ColorConvertU32ToFloat4(theme.series_color(2));
    const ImVec4 no = ImGui::ColorConvertU32ToFloat4(theme.marker);
    for (std::size_t i = 0; i < joints.size(); ++i) {
        const auto& c = joints[i].continuity;
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(u[i].c_str());
        for (bool v : {c.c0, c.c1, c.c2, c.g1, c.g2}) {
            ImGui::TableNextColumn();
            ImGui::TextColored(v ? yes : no, "%s", v ? yes_no[0] : yes_no[1]);
        }
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(angle[i].c_str());
    }
    ImGui::EndTable();
}

void continuity_marks(Canvas& canvas, const PiecewiseCurve<glm::dvec2>& curve) {
    const Theme& th = canvas.theme();
    for (const auto& j : curve.joints()) {
        const glm::dvec2 p = curve.position(j.u);
        canvas.label(p, continuity_label(j.continuity), th.muted_text, {6, 22});
    }
}

}  // namespace splinelab::ui
