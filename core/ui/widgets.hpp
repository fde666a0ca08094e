// Side-panel layout helpers: widgets that stay on the current line while they
// fit in the panel and wrap onto a new row when it is narrow (3x UI scale on a
// small screen).
#pragma once

#include <cstddef>
#include <string>

namespace splinelab::ui {

// The width ImGui gives a button labelled `label` (text after "##" hidden).
float button_width(const char* label);
// The width of a radio button or checkbox: the box, inner spacing and text.
float radio_width(const char* label);

// SameLine() only if a widget `width` px wide still fits in the panel to the
// right of the last item; otherwise the next widget starts a new row.
void same_line_if_fits(float width);
// The same for a button labelled `next`, plus `extra` px (e.g. a radio box).
void same_line_if_fits(const char* next, float extra = 0.0f);

// A checkbox, radio button or button whose label wraps inside the row.
// ImGui draws these labels on one line, so a long one (a translation, a large
// UI scale) runs past the panel's edge and is cut there, key hint first.
// While the label fits in the room left of the row these are ImGui's own
// widgets, so the layout is ImGui's; otherwise the same widget, with the same
// id (keyboard navigation, focus and tests find it as before), ImGui's
// colours and behaviour, is drawn with its label on as many lines as it needs,
// and is clickable over all of them. A button too wide becomes as wide as the
// row and as tall as its lines.
bool fitting_checkbox(const char* label, bool* value);
bool fitting_radio(const char* label, bool active);
bool fitting_button(const char* label);

// Text (muted when `disabled`) that wraps at the panel's edge instead of
// running past it; one line of text where it fits, as ImGui::TextUnformatted.
void fitting_text(const char* text, bool disabled = false);
// The hint of a demo whose points the mouse adds and deletes, in its panel.
void point_editing_hint();
inline void fitting_text(const std::string& text, bool disabled = false) { fitting_text(text.c_str(), disabled); }
// The same in `colour` (an ImU32), as ImGui::TextColored draws it.
void fitting_text_colored(unsigned int colour, const std::string& text);

// A label with its key as the panel shows it, "Convex hull  [h]"; no key: the label.
std::string with_key_hint(const std::string& label, char key);

// Muted text that wraps at the panel's edge: a hint on how to use a widget.
void hint_text(const char* text);

// 12 -> "₁₂" (U+2080..2089), for labels such as p₁₂.
std::string subscript(std::size_t k);

}  // namespace splinelab::ui
