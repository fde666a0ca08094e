#include "result_table.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include <imgui.h>

#include "widgets.hpp"

namespace splinelab::ui {

namespace {

// The width ImGui gives the table's fixed-fit columns (no borders): the
// widest cell of each column, its header included, and the cell padding
// between columns. Only the first rows are measured: a long table's rows are
// numbers of one format, and measuring thousands of them every frame would
// cost what the clipper below saves.
float natural_width(const ResultTable& table, std::size_t columns) {
    constexpr std::size_t kMeasuredRows = 256;
    std::vector<float> widest(columns, 0.0f);
    for (std::size_t c = 0; c < table.columns.size(); ++c)
        widest[c] = ImGui::CalcTextSize(table.columns[c].c_str(), nullptr, true).x;
    for (std::size_t r = 0; r < std::min(table.rows.size(), kMeasuredRows); ++r)
        for (std::size_t c = 0; c < table.rows[r].size(); ++c) widest[c] = std::max(widest[c], ImGui::CalcTextSize(table.rows[r][c].c_str()).x);
    const ImGuiStyle& style = ImGui::GetStyle();
    float width = 2.0f * style.CellPadding.x * float(columns - 1);
    for (float w : widest) width += std::max(w, std::max(1.0f, style.FramePadding.x));
    return width;
}

}  // namespace

void draw_result_table(const ResultTable& table, int max_visible_rows) {
    if (!table.caption.empty()) fitting_text(table.caption);
    std::size_t width = table.columns.size();
    for (const auto& row : table.rows) width = std::max(width, row.size());
    if (width == 0) return;
    const int rows = static_cast<int>(table.rows.size()) + (table.columns.empty() ? 0 : 1);
    const bool scroll = rows > max_visible_rows;
    // A table wider than the panel's row (a translation's headers, a large UI
    // scale) scrolls sideways inside the row instead of running past its edge;
    // a scrolling table is a child window, so it is given the height of its
    // rows and of the scrollbar under them (and scrolls down too, should a
    // row be taller than that).
    const bool wide = natural_width(table, width) > ImGui::GetContentRegionAvail().x;
    const ImGuiStyle& style = ImGui::GetStyle();
    const float row_height = ImGui::GetTextLineHeight() + 2.0f * style.CellPadding.y;
    float height = 0.0f;
    if (scroll) height = ImGui::GetTextLineHeightWithSpacing() * (float(max_visible_rows) + 0.5f);
    else if (wide) height = row_height * float(rows) + style.ScrollbarSize + 2.0f;
    if (scroll && wide) height += style.ScrollbarSize;
    const ImVec2 size{0.0f, height};
    ImGuiTableFlags flags = ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg;
    if (scroll || wide) flags |= ImGuiTableFlags_ScrollY;
    if (wide) flags |= ImGuiTableFlags_ScrollX;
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
