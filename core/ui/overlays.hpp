// A demo's toggleable overlays, declared once and used for the checkboxes,
// the keyboard shortcuts, the step-by-step reveal and the "overlays" object
// of the state document, so a shared link shows exactly what was switched on.
#pragma once

#include <string>
#include <vector>

#include "state/json_fields.hpp"

namespace splinelab::ui {

struct Overlay {
    const char* key;    // name in the state document
    const char* label;  // checkbox text
    char shortcut;      // key that toggles it, or 0
    bool* on;
};

using OverlayList = std::vector<Overlay>;

// One checkbox per overlay, with its shortcut in the label.
void overlay_checkboxes(const OverlayList& overlays);
// Toggles overlays whose shortcut key was typed this frame (not while a text
// field has focus). Returns true if anything changed.
bool overlay_shortcuts(const OverlayList& overlays);

state::Json write_overlays(const OverlayList& overlays);
// Missing keys keep their value; unknown keys and non-booleans are errors.
std::string read_overlays(const state::Json& doc, const OverlayList& overlays);

}  // namespace splinelab::ui
