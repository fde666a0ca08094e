#include "control.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "math/number_text.hpp"
#include "widgets.hpp"

namespace splinelab::ui {
namespace {

std::string widget_label(const ControlSpec& s) { return visible_label(s) + "##" + s.name; }

// The kinds whose label ImGui draws to the right of the widget.
bool label_beside(ControlKind kind) {
    return kind == ControlKind::slider || kind == ControlKind::integer || kind == ControlKind::number ||
           kind == ControlKind::menu;
}

void help_tooltip(const ControlSpec& s) {
    if (!s.help.empty() && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", s.help.c_str());
}

int option_count(const ControlSpec& s) { return static_cast<int>(s.choices.size()); }

}  // namespace

std::string visible_label(const ControlSpec& s) { return with_key_hint(s.label, s.key); }

LabelColumn label_column(const Controls& controls) {
    const float row = ImGui::GetContentRegionAvail().x;
    LabelColumn column;
    for (const Control& c : controls) {
        if (!label_beside(c.spec.kind)) continue;
        const float width = ImGui::CalcTextSize(visible_label(c.spec).c_str()).x;
        if (width <= 0.5f * row) column.label_width = std::max(column.label_width, width);
    }
    column.widget_width = std::max(1.0f, row - column.label_width - ImGui::GetStyle().ItemInnerSpacing.x);
    return column;
}

std::optional<double> draw_control(const Control& c, const LabelColumn& column) {
    const ControlSpec& s = c.spec;
    std::string label = widget_label(s);
    if (label_beside(s.kind)) {
        const std::string shown = visible_label(s);
        if (ImGui::CalcTextSize(shown.c_str()).x > column.label_width + 0.5f) {
            // Too long for the column: the label above, the widget the whole row.
            ImGui::TextUnformatted(shown.c_str());
            ImGui::SetNextItemWidth(-FLT_MIN);
            label = "##" + s.name;
        } else {
            ImGui::SetNextItemWidth(column.widget_width);
        }
    }
    const ControlRange r = c.current_range();
    bool changed = false;
    double value = c.get ? c.get() : 0.0;
    switch (s.kind) {
        case ControlKind::slider: {
            float v = static_cast<float>(value);
            if (ImGui::SliderFloat(label.c_str(), &v, static_cast<float>(r.min), static_cast<float>(r.max), s.format)) {
                value = std::clamp(double(v), r.min, r.max);
                changed = true;
            }
            break;
        }
        case ControlKind::integer: {
            int v = static_cast<int>(std::lround(value));
            const char* format = s.none && v == static_cast<int>(r.min) ? s.none : "%d";
            if (ImGui::SliderInt(label.c_str(), &v, static_cast<int>(r.min), static_cast<int>(r.max), format)) {
                value = std::clamp(double(v), r.min, r.max);
                changed = true;
            }
            break;
        }
        case ControlKind::number: {
            double v = value;
            if (ImGui::InputDouble(label.c_str(), &v, 0.0, 0.0, s.format, ImGuiInputTextFlags_EnterReturnsTrue) &&
                std::isfinite(v)) {
                value = std::clamp(v, r.min, r.max);
                changed = true;
            }
            break;
        }
        case ControlKind::checkbox: {
            bool on = value != 0.0;
            if (ImGui::Checkbox(label.c_str(), &on)) {
                value = on ? 1.0 : 0.0;
                changed = true;
            }
            break;
        }
        case ControlKind::choice: {
            ImGui::TextDisabled("%s", s.label.c_str());
            help_tooltip(s);
            const int current = static_cast<int>(std::lround(value));
            for (int i = 0; i < option_count(s); ++i) {
                const std::string option = s.choices[std::size_t(i)] + "##" + s.name + std::to_string(i);
                if (i > 0) same_line_if_fits(radio_width(option.c_str()));
                if (ImGui::RadioButton(option.c_str(), current == i) && current != i) {
                    value = i;
                    changed = true;
                }
                help_tooltip(s);
            }
            break;
        }
        case ControlKind::menu: {
            const int current = static_cast<int>(std::lround(value));
            const char* preview = current >= 0 && current < option_count(s) ? s.choices[std::size_t(current)].c_str() : "";
            if (ImGui::BeginCombo(label.c_str(), preview)) {
                for (int i = 0; i < option_count(s); ++i)
                    if (ImGui::Selectable(s.choices[std::size_t(i)].c_str(), current == i) && current != i) {
                        value = i;
                        changed = true;
                    }
                ImGui::EndCombo();
            }
            break;
        }
        case ControlKind::button:
            if (ImGui::Button(label.c_str())) {
                value = 1.0;
                changed = true;
            }
            break;
    }
    if (s.kind != ControlKind::choice) help_tooltip(s);
    if (!changed) return std::nullopt;
    return value;
}

std::optional<ControlChange> draw_controls(Controls& controls, std::size_t first, std::size_t last,
                                           const LabelColumn& column) {
    std::optional<ControlChange> change;
    bool previous_was_button = false;
    for (std::size_t i = first; i < last && i < controls.size(); ++i) {
        Control& c = controls[i];
        const bool button = c.spec.kind == ControlKind::button;
        if (button && previous_was_button) same_line_if_fits(widget_label(c.spec).c_str());
        ImGui::BeginDisabled(!c.is_enabled());
        if (const std::optional<double> value = draw_control(c, column)) change = ControlChange{&c, *value};
        ImGui::EndDisabled();
        previous_was_button = button;
    }
    return change;
}

Result<void> set_control_value(Control& c, double value) {
    const ControlSpec& s = c.spec;
    if (!std::isfinite(value))
        return make_error(ErrorCode::not_finite, "\"" + s.name + "\" must be a finite number", s.name);
    if (!c.is_enabled()) return make_error(ErrorCode::invalid, "\"" + s.name + "\" is not available now", s.name);
    switch (s.kind) {
        case ControlKind::slider:
        case ControlKind::number:
        case ControlKind::integer: {
            const ControlRange r = c.current_range();
            if (value < r.min || value > r.max)
                return make_error(ErrorCode::out_of_range,
                                  "\"" + s.name + "\" must be between " + number_text(r.min) + " and " +
                                      number_text(r.max),
                                  s.name);
            if (s.kind == ControlKind::integer) value = std::round(value);
            break;
        }
        case ControlKind::checkbox: value = value != 0.0 ? 1.0 : 0.0; break;
        case ControlKind::choice:
        case ControlKind::menu:
            if (value != std::floor(value) || value < 0 || value >= double(option_count(s)))
                return make_error(ErrorCode::out_of_range,
                                  "\"" + s.name + "\" must be an option index from 0 to " +
                                      std::to_string(option_count(s) - 1),
                                  s.name);
            break;
        case ControlKind::button: value = 1.0; break;
    }
    if (c.check)
        if (Result<void> ok = c.check(value); !ok) return ok;
    if (c.set) c.set(value);
    return {};
}

bool apply_control_key(Control& c) {
    if (!c.is_enabled() || !c.get || !c.set) return false;
    switch (c.spec.kind) {
        case ControlKind::checkbox: c.set(c.get() != 0.0 ? 0.0 : 1.0); return true;
        case ControlKind::choice:
        case ControlKind::menu: {
            const int n = option_count(c.spec);
            if (n == 0) return false;
            c.set(double((static_cast<int>(std::lround(c.get())) + 1) % n));
            return true;
        }
        case ControlKind::button: c.set(1.0); return true;
        default: return false;
    }
}

const char* control_kind_name(ControlKind kind) {
    switch (kind) {
        case ControlKind::slider: return "slider";
        case ControlKind::integer: return "integer";
        case ControlKind::checkbox: return "checkbox";
        case ControlKind::choice: return "choice";
        case ControlKind::menu: return "menu";
        case ControlKind::button: return "button";
        case ControlKind::number: return "number";
    }
    return "";
}

state::Json control_json(const Control& c) {
    const ControlSpec& s = c.spec;
    const ControlRange r = c.current_range();
    state::Json j = {{"name", s.name}, {"label", s.label}, {"kind", control_kind_name(s.kind)},
                     {"help", s.help},  {"enabled", c.is_enabled()}};
    if (s.kind == ControlKind::slider || s.kind == ControlKind::integer || s.kind == ControlKind::number) {
        j["min"] = r.min;
        j["max"] = r.max;
        j["step"] = s.kind == ControlKind::integer ? 1.0 : s.step > 0 ? s.step : (r.max - r.min) / 100.0;
    }
    if (!s.choices.empty()) j["choices"] = s.choices;
    if (s.key) j["key"] = std::string(1, s.key);
    if (s.kind != ControlKind::button && c.get) j["value"] = c.get();
    return j;
}

}  // namespace splinelab::ui
