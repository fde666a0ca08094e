#include "overlays.hpp"

#include <cctype>
#include <cstdio>

#include <imgui.h>

namespace splinelab::ui {

void overlay_checkboxes(const OverlayList& overlays) {
    for (const auto& o : overlays) {
        char label[96];
        if (o.shortcut) std::snprintf(label, sizeof label, "%s  [%c]", o.label, o.shortcut);
        else std::snprintf(label, sizeof label, "%s", o.label);
        ImGui::Checkbox(label, o.on);
    }
}

bool overlay_shortcuts(const OverlayList& overlays) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput || io.KeyCtrl || io.KeyAlt || io.KeySuper) return false;
    bool changed = false;
    for (int i = 0; i < io.InputQueueCharacters.Size; ++i) {
        const auto c = static_cast<char>(std::tolower(static_cast<int>(io.InputQueueCharacters[i])));
        for (const auto& o : overlays)
            if (o.shortcut && c == o.shortcut) {
                *o.on = !*o.on;
                changed = true;
            }
    }
    return changed;
}

state::Json write_overlays(const OverlayList& overlays) {
    state::Json j = state::Json::object();
    for (const auto& o : overlays) j[o.key] = *o.on;
    return j;
}

std::string read_overlays(const state::Json& doc, const OverlayList& overlays) {
    if (!doc.contains("overlays")) return "";
    const state::Json& obj = doc["overlays"];
    if (!obj.is_object()) return "\"overlays\" must be an object of true/false switches";
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        const Overlay* match = nullptr;
        for (const auto& o : overlays)
            if (it.key() == o.key) match = &o;
        if (!match) return "unknown overlay \"" + it.key() + "\"";
        if (!it.value().is_boolean()) return "overlay \"" + it.key() + "\" must be true or false";
    }
    for (const auto& o : overlays)
        if (obj.contains(o.key)) *o.on = obj[o.key].get<bool>();
    return "";
}

}  // namespace splinelab::ui
