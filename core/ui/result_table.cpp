#include "result_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <imgui.h>
#include <imgui_internal.h>

#include "math/number_text.hpp"
#include "widgets.hpp"

namespace splinelab::ui {

namespace {

// Only the first rows are measured: a long table's rows are numbers of one
// format, and measuring thousands of them every frame would cost what the
// clipper below saves.
constexpr std::size_t kMeasuredRows = 256;

float text_width(const char* begin, const char* end) { return ImGui::CalcTextSize(begin, end, true).x; }

// The widest word of `text`: a cell wraps between words (ImGui's word wrap),
// so it needs no less room than that.
float widest_word(const std::string& text) {
    float widest = 0.0f;
    const char* end = text.c_str() + text.size();
    for (const char* s = text.c_str(); s < end;) {
        const char* space = std::find(s, end, ' ');
        widest = std::max(widest, text_width(s, space));
        if (space == end) break;
        s = space + 1;
    }
    return widest;
}

// How wide each column is: on one line (`natural`, what ImGui's fixed-fit
// columns take) and wrapped between words (`least`). The cells of a
// scrolling table stay on one line, as the clipper wants rows of one height.
struct ColumnWidths {
    std::vector<float> natural, least;
};

ColumnWidths column_widths(const ResultTable& table, std::size_t columns, bool wrap_cells) {
    // Whole pixels, no narrower than ImGui's narrowest column: the sums
    // compared with the row below are the widths ImGui gives.
    const float narrowest = std::max(1.0f, ImGui::GetStyle().FramePadding.x);
    ColumnWidths w{std::vector<float>(columns, narrowest), std::vector<float>(columns, narrowest)};
    const auto measure = [&](std::size_t c, const std::string& text, bool wraps) {
        const float one_line = std::ceil(text_width(text.c_str(), text.c_str() + text.size()));
        w.natural[c] = std::max(w.natural[c], one_line);
        w.least[c] = std::max(w.least[c], wraps ? std::ceil(widest_word(text)) : one_line);
    };
    for (std::size_t c = 0; c < table.columns.size(); ++c) measure(c, table.columns[c], true);
    for (std::size_t r = 0; r < std::min(table.rows.size(), kMeasuredRows); ++r)
        for (std::size_t c = 0; c < table.rows[r].size(); ++c) measure(c, table.rows[r][c], wrap_cells);
    return w;
}

// The columns' widths in `room` px: each on one line when the table fits so;
// otherwise every column wraps, each given room in proportion to what it
// lacks; when even the widest words do not fit, the least widths (and the
// table scrolls sideways: `fits` is false).
struct Layout {
    std::vector<float> widths;
    bool fits = true;
};

Layout layout_columns(const ColumnWidths& w, float room) {
    const float gaps = 2.0f * ImGui::GetStyle().CellPadding.x * float(w.natural.size() - 1);
    float natural = gaps, least = gaps;
    for (std::size_t c = 0; c < w.natural.size(); ++c) {
        natural += w.natural[c];
        least += w.least[c];
    }
    if (natural <= room) return {w.natural, true};
    if (least > room) return {w.least, false};
    const float share = (room - least) / (natural - least);
    Layout out{w.least, true};
    for (std::size_t c = 0; c < out.widths.size(); ++c)
        out.widths[c] = std::floor(w.least[c] + share * (w.natural[c] - w.least[c]));
    return out;
}

// The height of a row whose cells wrap at the columns' widths.
float row_height(const std::vector<std::string>& cells, const std::vector<float>& widths) {
    float lines = ImGui::GetTextLineHeight();
    for (std::size_t c = 0; c < cells.size() && c < widths.size(); ++c)
        lines = std::max(lines, ImGui::CalcTextSize(cells[c].c_str(), nullptr, true, widths[c]).y);
    return lines + 2.0f * ImGui::GetStyle().CellPadding.y;
}

void cell(const std::string& text, bool muted) {
    ImGui::PushTextWrapPos(0.0f);  // the column's right edge
    if (muted) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextUnformatted(text.c_str(), ImGui::FindRenderedTextEnd(text.c_str()));
    if (muted) ImGui::PopStyleColor();
    ImGui::PopTextWrapPos();
}

// A table too wide for the row even wrapped, shown row by row: the row's
// header across the row, then each column's header beside the row's value
// in it, both wrapping, so no column is lost past the panel's edge (the
// responsive "stacked" table).
void draw_stacked(const ResultTable& table, float room) {
    float widest = 1.0f;
    for (std::size_t c = 1; c < table.columns.size(); ++c)
        widest = std::max(widest, std::ceil(text_width(table.columns[c].c_str(), nullptr)));
    const float label = std::floor(std::min(widest, 0.5f * room));
    const float value = std::max(1.0f, std::floor(room - label - 2.0f * ImGui::GetStyle().CellPadding.x));
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        const auto& row = table.rows[r];
        if (r > 0) ImGui::Separator();
        if (!row.empty()) fitting_text(row[0]);
        if (!ImGui::BeginTable(("##" + table.id + "-row" + std::to_string(r)).c_str(), 2, ImGuiTableFlags_SizingFixedFit))
            continue;
        ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed, label);
        ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed, value);
        for (std::size_t c = 1; c < row.size(); ++c) {
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            cell(c < table.columns.size() ? table.columns[c] : std::string(), true);
            ImGui::TableSetColumnIndex(1);
            cell(row[c], false);
        }
        ImGui::EndTable();
    }
}

}  // namespace

void draw_result_table(const ResultTable& table, int max_visible_rows) {
    if (!table.caption.empty()) fitting_text(table.caption);
    std::size_t width = table.columns.size();
    for (const auto& row : table.rows) width = std::max(width, row.size());
    if (width == 0) return;
    const int rows = static_cast<int>(table.rows.size()) + (table.columns.empty() ? 0 : 1);
    const bool scroll = rows > max_visible_rows;
    const ImGuiStyle& style = ImGui::GetStyle();
    // A table wider than the panel's row (a translation's headers, a large UI
    // scale) wraps its headers and cells between words; one whose words alone
    // are too wide is shown row by row, or, when it is long, scrolls sideways
    // inside the row: never past its edge.
    const float room = ImGui::GetContentRegionAvail().x - (scroll ? style.ScrollbarSize : 0.0f);
    const Layout layout = layout_columns(column_widths(table, width, !scroll), room);
    if (!layout.fits && !scroll) {
        draw_stacked(table, room);
        return;
    }
    // A scrolling table is a child window, so it is given the height of its
    // rows and of the scrollbar under them (and scrolls down too, should a
    // row be taller than that).
    float height = 0.0f;
    if (scroll) {
        height = ImGui::GetTextLineHeightWithSpacing() * (float(max_visible_rows) + 0.5f);
        if (!table.columns.empty()) height += row_height(table.columns, layout.widths) - ImGui::GetTextLineHeightWithSpacing();
        if (!layout.fits) height += style.ScrollbarSize;
    }
    ImGuiTableFlags flags = ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg;
    if (scroll) flags |= ImGuiTableFlags_ScrollY;
    if (!layout.fits) flags |= ImGuiTableFlags_ScrollX;
    if (!ImGui::BeginTable(("##" + table.id).c_str(), static_cast<int>(width), flags, {0.0f, height})) return;
    for (std::size_t c = 0; c < width; ++c)
        ImGui::TableSetupColumn(c < table.columns.size() ? table.columns[c].c_str() : "", ImGuiTableColumnFlags_WidthFixed,
                                layout.widths[c]);
    if (!table.columns.empty()) {
        if (scroll) ImGui::TableSetupScrollFreeze(0, 1);
        // The header row as cells that wrap: ImGui's own headers are cut
        // with an ellipsis at the column's edge.
        ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
        for (std::size_t c = 0; c < table.columns.size(); ++c) {
            ImGui::TableSetColumnIndex(static_cast<int>(c));
            cell(table.columns[c], false);
        }
    }
    const auto draw_row = [&](const std::vector<std::string>& row) {
        ImGui::TableNextRow();
        for (std::size_t c = 0; c < row.size(); ++c) {
            ImGui::TableNextColumn();
            cell(row[c], c == 0);
        }
    };
    if (scroll) {
        // Only the rows in view are laid out: a table of thousands of rows (a
        // long walk, a big knot vector) costs what a screenful does.
        ImGuiListClipper clipper;
        clipper.Begin(static_cast<int>(table.rows.size()));
        while (clipper.Step())
            for (int r = clipper.DisplayStart; r < clipper.DisplayEnd; ++r) draw_row(table.rows[std::size_t(r)]);
    } else {
        for (const auto& row : table.rows) draw_row(row);
    }
    ImGui::EndTable();
}

state::Json result_table_json(const ResultTable& table) {
    return {{"id", table.id}, {"caption", table.caption}, {"columns", table.columns}, {"rows", table.rows}};
}

std::string format_cell(double value, const char* format) {
    // The conversion alone is printed through minus_sign_text, so a hyphen
    // in the text around it ("Catmull-Rom %.2f") stays a hyphen.
    const std::string f = format;
    std::string before, after, conversion;
    for (std::size_t i = 0; i < f.size(); ++i) {
        std::string& out = conversion.empty() ? before : after;
        if (f[i] == '%' && i + 1 < f.size() && f[i + 1] == '%') {
            out += '%';
            ++i;
        } else if (f[i] == '%' && conversion.empty()) {
            const std::size_t end = f.find_first_of("aAeEfFgG", i + 1);
            conversion = f.substr(i, end == std::string::npos ? std::string::npos : end - i + 1);
            i = end == std::string::npos ? f.size() : end;
        } else {
            out += f[i];
        }
    }
    if (conversion.empty()) return before;
    char buf[48];
    std::snprintf(buf, sizeof buf, conversion.c_str(), value);
    return before + minus_sign_text(buf) + after;
}

}  // namespace splinelab::ui
