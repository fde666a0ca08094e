// A table of results as data: the basis matrix, the finite differences, the
// compare demo's desiderata, basis values at u. The panel draws it with
// ImGui, and the page's accessible mirror shows it as a real HTML table, so
// the numbers a sighted user reads are the numbers a screen reader reads.
#pragma once

#include <string>
#include <vector>

#include "state/json_fields.hpp"

namespace splinelab::ui {

struct ResultTable {
    std::string id;       // stable, for the mirror and tests
    std::string caption;  // shown above the table
    std::vector<std::string> columns;            // header; empty for none
    std::vector<std::vector<std::string>> rows;  // the first cell of a row is its header
};

// Draws the caption and the table (row headers muted); a table with more
// than `max_visible_rows` rows scrolls.
void draw_result_table(const ResultTable& table, int max_visible_rows = 12);

// {"id", "caption", "columns", "rows"} for the mirror.
state::Json result_table_json(const ResultTable& table);

// A number as the panel shows it: printf `format` with one conversion and
// text around it ("%.3f", "p(%.2f)", "%.1f%%"), its minus U+2212
// (minus_sign_text).
std::string format_cell(double value, const char* format = "%.3f");

}  // namespace splinelab::ui
