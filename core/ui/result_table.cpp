#include "result_table.hpp"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

namespace splinelab::ui {

void draw_result_table(const ResultTable& table, int max_visible_rows) {
    if (!table.caption.empty()) ImGui::TextUnformatted(table.caption.c_str());
    std::size_t width = table.columns.size();
    for (const auto& row : table.rows) width = std::max(width, row.size());
    if (width == 0) return;
    const int rows = static_cast<int>(table.rows.size()) + (table.columns.empty() ? 0 : 1);
    const bool scroll = rows > max_visible_rows;
    const ImVec2 size{0.0f, scroll ? ImGui::GetTextLineHeightWithSpacing() * (float(max_visible_rows) + 0.5f) : 0.0f};
    ImGuiTableFlags flags = ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg;
    if (scroll) flags |= ImGuiTableFlags_ScrollY;
    if (!ImGui::BeginTable(("##" + table.id).c_str(), static_cast<int>(width), flags, size)) return;
    if (!table.columns.empty()) {
        for (const auto& c : table.columns) ImGui::TableSetupColumn(c.c_str());
        if (scroll) ImGui::TableSetupScrollFreeze(0, 1);
        ImGui::TableHeadersRow();
    }
    // Only the rows in view are laid out: a table of thousands of rows (a
    // long walk, a big knot vector) costs what a screenful does.
    ImGuiListClipper clipper;
    clipper.Begin(static_cast<int>(table.rows.size()));
    while (clipper.Step())
        for (int r = clipper.DisplayStart; r < clipper.DisplayEnd; ++r) {
            const auto& row = table.rows[std::size_t(r)];
            ImGui::TableNextRow();
            for (std::size_t c = 0; c < row.size(); ++c) {
                ImGui::TableNextColumn();
                if (c == 0) ImGui::TextDisabled("%s", row[c].c_str());
                else ImGui::TextUnformatted(row[c].c_str());
            }
        }
    ImGui::EndTable();
}

state::Json result_table_json(const ResultTable& table) {
    return {{"id", table.id}, {"caption", table.caption}, {"columns", table.columns}, {"rows", table.rows}};
}

std::string format_cell(double value, const char* format) {
    char buf[48];
    std::snprintf(buf, sizeof buf, format, value);
    return buf;
}

}  // namespace splinelab::ui
