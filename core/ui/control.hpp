// A panel control as data: what it is called, what kind of widget it is, its
// range, the help text, an optional key, and a binding to the demo's state.
// The ImGui panel, the help overlay, the keyboard map in the docs and the
// page's accessible mirror are all made from these declarations, so they
// cannot drift apart. Values travel as doubles: a checkbox is 0/1, a choice
// or menu the index of its option, a button is pressed by setting 1.
// The texts are declared in English (marked N_ for the catalogs) and
// translated where they are shown: control_label, control_help and
// control_choice below.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "math/result.hpp"
#include "state/json_fields.hpp"

namespace splinelab::ui {

enum class ControlKind { slider, integer, checkbox, choice, menu, button, number };

// A choice or menu control's value for `value`: its index among the
// `options` the control's choices name, or -1 (no option shown) for a value
// set another way, such as an α between the named ones.
template <class T, std::size_t N>
int choice_index(const T (&options)[N], const T& value) {
    const T* at = std::find(options, options + N, value);
    return at == options + N ? -1 : static_cast<int>(at - options);
}

struct ControlSpec {
    std::string name;   // stable id, e.g. "degree": for the mirror, tests and docs
    std::string label;  // what the panel shows
    ControlKind kind = ControlKind::slider;
    double min = 0.0, max = 1.0;  // slider, integer, number
    double step = 0.0;            // keyboard / mirror step; 0: (max - min) / 100
    std::vector<std::string> choices;  // choice, menu
    std::string help;   // one sentence: the tooltip and the mirror's description
    char key = 0;       // checkbox: toggles; choice/menu: next option; button: presses
    const char* format = "%.3f";  // slider / number display
    const char* none = nullptr;   // integer: what the panel shows at `min` (a "no selection" value)
    // Values for {placeholders} in `help`, declared like it: each value is
    // translated too when shown ("Runs {parameter} along the curve, looping.").
    MessageArgs help_args = {};
};

// A declaration's texts in the active language, as every view shows them
// (panel, tooltips, help overlay, key map, mirror, announcements).
std::string control_label(const ControlSpec& spec);
std::string control_help(const ControlSpec& spec);
// Option i of a choice or menu; "" past the last.
std::string control_choice(const ControlSpec& spec, std::size_t i);
// The integer's `none` text, or "" when it has none.
std::string control_none(const ControlSpec& spec);

struct ControlRange {
    double min, max;
};

// A declaration bound to one demo instance (the lambdas capture it).
struct Control {
    ControlSpec spec;
    std::function<double()> get;
    std::function<void(double)> set;
    // Optional: a range that follows the scene (t over the curve's domain).
    std::function<ControlRange()> range;
    // Optional: greyed out (and skipped by keys) when false.
    std::function<bool()> enabled;
    // Optional: refuses a value in range that the scene cannot take (a knot
    // past its neighbour), with the message the app shows for it; asked by
    // set_control_value before `set`, so the mirror's bad value changes nothing.
    std::function<Result<void>(double)> check;

    ControlRange current_range() const { return range ? range() : ControlRange{spec.min, spec.max}; }
    bool is_enabled() const { return !enabled || enabled(); }
};

using Controls = std::vector<Control>;

// A control the user operated in the panel and the value asked for. The
// caller applies it (Control::set), so it can look at the scene just before:
// the app counts the points then, for the announcement, and only then.
struct ControlChange {
    Control* control = nullptr;
    double value = 0.0;
};

// What the panel shows as a control's label: the translated label and its key,
// "closed curve  [o]" (a choice shows only the label above its radios).
std::string visible_label(const ControlSpec& spec);

// The panel's label column: sliders, numbers and menus have their label to
// the right of the widget, and every widget is as wide as the longest such
// label leaves of the row, so no label is cut off at the panel's edge. A
// label longer than half the row goes above its widget instead, on more
// lines when it is longer than the row.
struct LabelColumn {
    float label_width = 0.0f;   // the widest label beside its widget
    float widget_width = 0.0f;  // what is left of the row for the widget
};
LabelColumn label_column(const Controls& controls);

// Draws one control as its ImGui widget; the value asked for when the user
// changed it (not yet applied). A checkbox's, radio's or button's label too
// long for the row wraps inside it (fitting_checkbox and the others).
std::optional<double> draw_control(const Control& control, const LabelColumn& column);
// Controls [first, last), in order, with radios and buttons kept on one row
// while they fit; the one the user operated, if any.
std::optional<ControlChange> draw_controls(Controls& controls, std::size_t first, std::size_t last,
                                           const LabelColumn& column);

// Sets a control from outside the panel (the mirror, a key, a test): checks
// the kind, the range, the option count and `check`, then calls the binding.
Result<void> set_control_value(Control& control, double value);
// The key's action: toggle, next option or press. False if the key does
// nothing for this kind.
bool apply_control_key(Control& control);

// {"name", "label", "kind", "min", "max", "step", "value", "choices", "help",
// "key", "enabled"}: the mirror's description of a control.
state::Json control_json(const Control& control);
const char* control_kind_name(ControlKind kind);

}  // namespace splinelab::ui
