#include "control.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "i18n/translate.hpp"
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
    if (!s.help.empty() && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("%s", control_help(s).c_str());
}

int option_count(const ControlSpec& s) { return static_cast<int>(s.choices.size()); }

// A text for ImGui's printf-style slider format: a '%' in a translation is
// shown as written instead of read as a conversion.
std::string literal_format(const std::string& text) {
    std::string out;
    for (char c : text) {
        out += c;
        if (c == '%') out += '%';
    }
    return out;
}

}  // namespace

std::string control_label(const ControlSpec& s) { return i18n::tr(s.label); }

std::string control_help(const ControlSpec& s) {
    if (s.help_args.empty()) return i18n::tr(s.help);
    MessageArgs args = s.help_args;
    for (MessageArg& a : args) a.value = i18n::tr(a.value);
    return fill_template(i18n::tr(s.help), args);
}

std::string control_choice(const ControlSpec& s, std::size_t i) {
    return i < s.choices.size() ? i18n::tr(s.choices[i]) : std::string();
}

std::string control_none(const ControlSpec& s) { return s.none ? std::string(i18n::tr(s.none)) : std::string(); }

std::string visible_label(const ControlSpec& s) { return with_key_hint(control_label(s), s.key); }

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
            // Too long for the column: the label above (on more lines when
            // longer than the row), the widget the whole row.
            fitting_text(shown.c_str());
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
            const std::string format = s.none && v == static_cast<int>(r.min) ? literal_format(control_none(s)) : "%d";
            if (ImGui::SliderInt(label.c_str(), &v, static_cast<int>(r.min), static_cast<int>(r.max), format.c_str())) {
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
            if (fitting_checkbox(label.c_str(), &on)) {
                value = on ? 1.0 : 0.0;
                changed = true;
            }
            break;
        }
        case ControlKind::choice: {
            fitting_text(control_label(s).c_str(), true);
            help_tooltip(s);
            const int current = static_cast<int>(std::lround(value));
            for (int i = 0; i < option_count(s); ++i) {
                const std::string option = control_choice(s, std::size_t(i)) + "##" + s.name + std::to_string(i);
                if (i > 0) same_line_if_fits(radio_width(option.c_str()));
                if (fitting_radio(option.c_str(), current == i) && current != i) {
                    value = i;
                    changed = true;
                }
                help_tooltip(s);
            }
            break;
        }
        case ControlKind::menu: {
            const int current = static_cast<int>(std::lround(value));
            const std::string preview = current >= 0 ? control_choice(s, std::size_t(current)) : std::string();
            if (ImGui::BeginCombo(label.c_str(), preview.c_str())) {
                for (int i = 0; i < option_count(s); ++i)
                    if (ImGui::Selectable((control_choice(s, std::size_t(i)) + "##" + std::to_string(i)).c_str(), current == i) &&
                        current != i) {
                        value = i;
                        changed = true;
                    }
                ImGui::EndCombo();
            }
            break;
        }
        case ControlKind::button:
            if (fitting_button(label.c_str())) {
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
        return make_error(ErrorCode::not_finite, s.name, N_("\"{name}\" must be a finite number"), {{"name", s.name}});
    if (!c.is_enabled())
        return make_error(ErrorCode::invalid, s.name, N_("\"{name}\" is not available now"), {{"name", s.name}});
    switch (s.kind) {
        case ControlKind::slider:
        case ControlKind::number:
        case ControlKind::integer: {
            const ControlRange r = c.current_range();
            if (value < r.min || value > r.max)
                return make_error(ErrorCode::out_of_range, s.name, N_("\"{name}\" must be between {min} and {max}"),
                                  {{"name", s.name}, {"min", number_text(r.min)}, {"max", number_text(r.max)}});
            if (s.kind == ControlKind::integer) value = std::round(value);
            break;
        }
        case ControlKind::checkbox: value = value != 0.0 ? 1.0 : 0.0; break;
        case ControlKind::choice:
        case ControlKind::menu:
            if (value != std::floor(value) || value < 0 || value >= double(option_count(s)))
                return make_error(ErrorCode::out_of_range, s.name,
                                  N_("\"{name}\" must be an option index from 0 to {last}"),
                                  {{"name", s.name}, {"last", std::to_string(option_count(s) - 1)}});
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
    // `name` is the id; the texts are the ones the panel shows.
    state::Json j = {{"name", s.name}, {"label", control_label(s)}, {"kind", control_kind_name(s.kind)},
                     {"help", control_help(s)}, {"enabled", c.is_enabled()}};
    if (s.kind == ControlKind::slider || s.kind == ControlKind::integer || s.kind == ControlKind::number) {
        j["min"] = r.min;
        j["max"] = r.max;
        j["step"] = s.kind == ControlKind::integer ? 1.0 : s.step > 0 ? s.step : (r.max - r.min) / 100.0;
    }
    if (!s.choices.empty()) {
        state::Json choices = state::Json::array();
        for (std::size_t i = 0; i < s.choices.size(); ++i) choices.push_back(control_choice(s, i));
        j["choices"] = std::move(choices);
    }
    if (s.key) j["key"] = std::string(1, s.key);
    if (s.kind != ControlKind::button && c.get) j["value"] = c.get();
    return j;
}

}  // namespace splinelab::ui
