#include "overlays.hpp"

#include <string>

#include <imgui.h>

#include "i18n/translate.hpp"
#include "widgets.hpp"

namespace splinelab::ui {

Overlays::Overlays(const OverlaySpecs& specs) {
    for (const auto& s : specs) on_.push_back(s.on ? 1 : 0);
}

void Overlays::set(std::size_t i, bool on) {
    if (i < on_.size()) on_[i] = on ? 1 : 0;
}

std::string overlay_name(const OverlaySpec& o) { return i18n::tr(o.label); }

std::string overlay_label(const OverlaySpec& o) { return with_key_hint(overlay_name(o), o.shortcut); }

bool overlay_checkboxes(const OverlaySpecs& specs, Overlays& values) {
    bool changed = false;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const OverlaySpec& o = specs[i];
        const std::string label = overlay_label(o) + "##ov" + std::to_string(i);
        bool on = values[i];
        if (fitting_checkbox(label.c_str(), &on)) {
            values.set(i, on);
            changed = true;
        }
    }
    return changed;
}

state::Json write_overlays(const OverlaySpecs& specs, const Overlays& values) {
    state::Json j = state::Json::object();
    for (std::size_t i = 0; i < specs.size(); ++i) j[specs[i].key] = values[i];
    return j;
}

Result<Overlays> read_overlays(const state::Json& doc, const OverlaySpecs& specs, const Overlays& current) {
    Overlays out = current;
    if (!doc.contains("overlays")) return out;
    const state::Json& obj = doc["overlays"];
    if (!obj.is_object())
        return make_error(ErrorCode::wrong_type, N_("\"overlays\" must be an object of true/false switches"), "overlays");
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        std::size_t match = specs.size();
        for (std::size_t i = 0; i < specs.size(); ++i)
            if (it.key() == specs[i].key) match = i;
        if (match == specs.size())
            return make_error(ErrorCode::unknown_field, "overlays." + it.key(), N_("unknown overlay \"{name}\""),
                              {{"name", it.key()}});
        if (!it.value().is_boolean())
            return make_error(ErrorCode::wrong_type, "overlays." + it.key(), N_("overlay \"{name}\" must be true or false"),
                              {{"name", it.key()}});
        out.set(match, it.value().get<bool>());
    }
    return out;
}

}  // namespace splinelab::ui
