// A demo's toggleable overlays, declared once (key, label, shortcut, default)
// and used for the checkboxes, the keyboard shortcuts, the step-by-step
// reveal and the "overlays" object of the state document, so a shared link
// shows exactly what was switched on. The App owns the values; a demo reads
// them, by the index of its declaration, while it draws.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "math/result.hpp"
#include "state/json_fields.hpp"

namespace splinelab::ui {

struct OverlaySpec {
    const char* key;    // name in the state document
    const char* label;  // checkbox text
    char shortcut = 0;  // key that toggles it, or 0
    bool on = true;     // the default
};

using OverlaySpecs = std::vector<OverlaySpec>;

// The on/off values of one demo's overlays, in declaration order.
class Overlays {
public:
    Overlays() = default;
    explicit Overlays(const OverlaySpecs& specs);

    // Out-of-range indices read as off, so a demo never reads past the list.
    bool operator[](std::size_t i) const { return i < on_.size() && on_[i] != 0; }
    void set(std::size_t i, bool on);
    std::size_t size() const { return on_.size(); }

private:
    std::vector<char> on_;
};

// An overlay's label in the active language (declared in English, marked N_).
std::string overlay_name(const OverlaySpec& spec);
// What an overlay's checkbox says: its label and its shortcut, "Convex hull  [h]".
std::string overlay_label(const OverlaySpec& spec);

// One checkbox per overlay, with its shortcut in the label (wrapped inside the
// row when too long for it). True if one changed.
bool overlay_checkboxes(const OverlaySpecs& specs, Overlays& values);

state::Json write_overlays(const OverlaySpecs& specs, const Overlays& values);
// The values a document's "overlays" object gives, starting from `current`:
// missing keys keep their value; unknown keys and non-booleans are errors.
Result<Overlays> read_overlays(const state::Json& doc, const OverlaySpecs& specs, const Overlays& current);

}  // namespace splinelab::ui
