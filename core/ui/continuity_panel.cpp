#include "continuity_panel.hpp"

#include <imgui.h>

#include "i18n/translate.hpp"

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
        ImGui::TextDisabled("%s", i18n::tr("No joints: one polynomial piece."));
        return;
    }
    const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY |
                                  ImGuiTableFlags_SizingFixedFit;
    const float rows = static_cast<float>(std::min<std::size_t>(joints.size(), 8) + 1);
    if (!ImGui::BeginTable("##continuity", 7, flags, {0, ImGui::GetTextLineHeightWithSpacing() * (rows + 0.5f)}))
        return;
    ImGui::TableSetupScrollFreeze(0, 1);
    // TRANSLATORS: a column of the continuity table: the tangent angle at a joint.
    for (const char* h : {"u", "C0", "C1", "C2", "G1", "G2", i18n::trc("table column", "angle")}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    const ImVec4 yes = ImGui::ColorConvertU32ToFloat4(theme.series_color(2));
    const ImVec4 no = ImGui::ColorConvertU32ToFloat4(theme.marker);
    for (const auto& j : joints) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::Text("%.3g", j.u);
        for (bool v : {j.continuity.c0, j.continuity.c1, j.continuity.c2, j.continuity.g1, j.continuity.g2}) {
            ImGui::TableNextColumn();
            ImGui::TextColored(v ? yes : no, "%s", v ? i18n::trc("table cell", "yes") : i18n::trc("table cell", "no"));
        }
        ImGui::TableNextColumn();
        ImGui::Text("%.2f°", j.continuity.tangent_angle * 57.29577951308232);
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
