// What the side panel draws, measured as ImGui laid it out in the last frame:
// the panel's window, its row, and how far the widest item reached past the
// row. ImGui's cursor-max is the right edge of every item drawn (checkboxes,
// radios and buttons with their labels, text, wrapped or not), so this sees
// what is really on screen, not what a label would need on one line. Shared
// by the label tests of every locale.
#pragma once

#include <algorithm>
#include <initializer_list>
#include <string>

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

}  // namespace splinelab::test
