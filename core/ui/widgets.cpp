#include "widgets.hpp"

#include <imgui.h>

namespace splinelab::ui {

float button_width(const char* label) {
    return ImGui::CalcTextSize(label, nullptr, true).x + 2 * ImGui::GetStyle().FramePadding.x;
}

float radio_width(const char* label) {
    return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label, nullptr, true).x;
}

void same_line_if_fits(float width) {
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width <= right) ImGui::SameLine();
}

void same_line_if_fits(const char* next, float extra) { same_line_if_fits(button_width(next) + extra); }

std::string with_key_hint(const std::string& label, char key) {
    return key ? label + "  [" + key + "]" : label;
}

void hint_text(const char* text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("%s", text);
    ImGui::PopStyleColor();
}

std::string subscript(std::size_t k) {
    std::string out;
    for (char d : std::to_string(k)) {
        out += "\xE2\x82";
        out += static_cast<char>(0x80 + (d - '0'));
    }
    return out;
}

}  // namespace splinelab::ui
