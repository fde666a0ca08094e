// What the side panel draws, measured as ImGui laid it out in the last frame:
// the panel's window, its row, and how far the widest item reached past the
// row. ImGui's cursor-max is the right edge of every item drawn (checkboxes,
// radios and buttons with their labels, text, wrapped or not), so this sees
// what is really on screen, not what a label would need on one line. Shared
// by the label tests of every locale. Tables are measured cell by cell, as
// ImGui clips a cell at its column and a table at its edge.
#pragma once

#include <algorithm>
#include <initializer_list>
#include <string>
#include <vector>

#include <imgui_internal.h>

namespace splinelab::test {

inline ImGuiWindow* panel_window() {
    for (ImGuiWindow* w : GImGui->Windows)
        if (std::string(w->Name).find("##splinelab/##panel") == 0) return w;
    return nullptr;
}

// The panel's work area, which leaves out the padding and the scrollbar
// when there is one.
inline float panel_row_width() {
    const ImGuiWindow* w = panel_window();
    return w ? w->WorkRect.GetWidth() : 0.0f;
}

// How far the widest item of `w`'s last frame reaches past its row (0 when
// everything fits).
inline float overflow(const ImGuiWindow* w) { return std::max(0.0f, w->DC.CursorMaxPos.x - w->WorkRect.Max.x); }

// Opens the panel's collapsing sections (as clicking their headers does) so
// the next frame draws everything in them: ImGui keeps a header's state in
// its window's storage under the header's id, made from its "###" suffix.
inline void open_panel_sections(ImGuiWindow* w, std::initializer_list<const char*> ids) {
    for (const char* id : ids) w->StateStorage.SetInt(ImHashStr((std::string("###") + id).c_str(), 0, w->ID), 1);
}

// The tables `w` laid out in the last frame (a table that scrolls is a
// child window of `w`, but its outer window is still `w`).
inline std::vector<const ImGuiTable*> tables_in(const ImGuiWindow* w) {
    std::vector<const ImGuiTable*> out;
    for (int i = 0; i < GImGui->Tables.GetMapSize(); ++i)
        if (const ImGuiTable* t = GImGui->Tables.TryGetMapData(i))
            if (t->OuterWindow == w && t->LastFrameActive >= GImGui->FrameCount - 1) out.push_back(t);
    return out;
}

// How far what a table shows runs past where it can be read (0 when all of
// it can): a cell's text, or a header's, past its column (ImGui clips it
// there, or cuts a header with an ellipsis), or a column past the table's
// edge when the table cannot scroll sideways to it. A table that scrolls
// sideways inside the row is read by scrolling, so its columns may lie past
// the edge; its cells still have to fit their columns. Only the cells ImGui
// laid out count: rows and columns scrolled out of view are skipped.
inline float table_overflow(const ImGuiTable& t) {
    float reach = 0.0f;
    for (int c = 0; c < t.ColumnsCount; ++c) {
        const ImGuiTableColumn& col = t.Columns[c];
        if (!col.IsEnabled) continue;
        const float content = std::max({col.ContentMaxXFrozen, col.ContentMaxXUnfrozen, col.ContentMaxXHeadersUsed,
                                        col.ContentMaxXHeadersIdeal});
        reach = std::max(reach, content - col.WorkMaxX);
        // A column's cells end at WorkMaxX; past it is only the spacing
        // before the next column.
        if (!(t.Flags & ImGuiTableFlags_ScrollX)) reach = std::max(reach, col.WorkMaxX - t.OuterRect.Max.x);
    }
    return reach;
}

}  // namespace splinelab::test
