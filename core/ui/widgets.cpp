#include "widgets.hpp"

#include "i18n/translate.hpp"

#include <algorithm>

#include <imgui.h>
#include <imgui_internal.h>

namespace splinelab::ui {
namespace {

float room() { return ImGui::GetContentRegionAvail().x; }

// The end of the line that starts at `s` when wrapped at `wrap` px (ImGui's
// own word wrap, so the lines are the ones CalcTextSize measured), and where
// the next line starts: the blanks and the newline after a break are skipped,
// as ImFont::RenderText skips them.
const char* wrapped_line_end(const char* s, const char* end, float wrap, const char** next) {
    ImFont* font = ImGui::GetFont();
    const float scale = ImGui::GetFontSize() / font->FontSize;
    const char* newline = std::find(s, end, '\n');
    const char* eol = font->CalcWordWrapPositionA(scale, s, newline, wrap);
    if (eol <= s) eol = s + 1;  // a glyph wider than the row still advances
    if (eol > newline) eol = newline;
    const char* n = eol;
    while (n < end && (*n == ' ' || *n == '\t')) ++n;
    if (n < end && *n == '\n') ++n;
    *next = n;
    return eol;
}

// One item: the box (or circle) and its label wrapped beside it, as
// ImGui::Checkbox and ImGui::RadioButton draw them on one line.
bool wrapped_toggle(const char* label, bool on, bool radio) {
    ImGuiWindow* window = ImGui::GetCurrentWindow();
    if (window->SkipItems) return false;
    ImGuiContext& g = *GImGui;
    const ImGuiStyle& style = g.Style;
    const ImGuiID id = window->GetID(label);
    const char* end = ImGui::FindRenderedTextEnd(label);
    const float box = ImGui::GetFrameHeight();
    const ImVec2 pos = window->DC.CursorPos;
    const float wrap = std::max(1.0f, room() - box - style.ItemInnerSpacing.x);
    const ImVec2 text = ImGui::CalcTextSize(label, end, false, wrap);
    const ImRect total(pos.x, pos.y, pos.x + box + style.ItemInnerSpacing.x + text.x,
                       pos.y + text.y + style.FramePadding.y * 2.0f);
    ImGui::ItemSize(total, style.FramePadding.y);
    if (!ImGui::ItemAdd(total, id)) return false;

    bool hovered = false, held = false;
    const bool pressed = ImGui::ButtonBehavior(total, id, &hovered, &held);
    if (pressed) ImGui::MarkItemEdited(id);
    ImGui::RenderNavHighlight(total, id);
    const ImU32 frame =
        ImGui::GetColorU32(held && hovered ? ImGuiCol_FrameBgActive : hovered ? ImGuiCol_FrameBgHovered : ImGuiCol_FrameBg);
    const ImRect check(pos.x, pos.y, pos.x + box, pos.y + box);
    const float pad = std::max(1.0f, IM_FLOOR(box / 6.0f));
    if (radio) {
        const ImVec2 center(IM_ROUND(check.GetCenter().x), IM_ROUND(check.GetCenter().y));
        const float radius = (box - 1.0f) * 0.5f;
        window->DrawList->AddCircleFilled(center, radius, frame, 16);
        if (on) window->DrawList->AddCircleFilled(center, radius - pad, ImGui::GetColorU32(ImGuiCol_CheckMark), 16);
        if (style.FrameBorderSize > 0.0f) {
            window->DrawList->AddCircle(ImVec2(center.x + 1, center.y + 1), radius, ImGui::GetColorU32(ImGuiCol_BorderShadow), 16,
                                        style.FrameBorderSize);
            window->DrawList->AddCircle(center, radius, ImGui::GetColorU32(ImGuiCol_Border), 16, style.FrameBorderSize);
        }
    } else {
        ImGui::RenderFrame(check.Min, check.Max, frame, true, style.FrameRounding);
        if (on)
            ImGui::RenderCheckMark(window->DrawList, ImVec2(check.Min.x + pad, check.Min.y + pad),
                                   ImGui::GetColorU32(ImGuiCol_CheckMark), box - pad * 2.0f);
    }
    ImVec2 label_pos(check.Max.x + style.ItemInnerSpacing.x, check.Min.y + style.FramePadding.y);
    if (g.LogEnabled) ImGui::LogRenderedText(&label_pos, radio ? (on ? "(x)" : "( )") : (on ? "[x]" : "[ ]"));
    ImGui::RenderTextWrapped(label_pos, label, end, wrap);
    return pressed;
}

// A button as wide as the row, its label's lines centred in it as ImGui
// centres a button's one line.
bool wrapped_button(const char* label) {
    ImGuiWindow* window = ImGui::GetCurrentWindow();
    if (window->SkipItems) return false;
    ImGuiContext& g = *GImGui;
    const ImGuiStyle& style = g.Style;
    const ImGuiID id = window->GetID(label);
    const char* end = ImGui::FindRenderedTextEnd(label);
    const float width = std::max(1.0f, room());
    const float wrap = std::max(1.0f, width - style.FramePadding.x * 2.0f);
    const ImVec2 text = ImGui::CalcTextSize(label, end, false, wrap);
    const ImVec2 pos = window->DC.CursorPos;
    const ImRect bb(pos.x, pos.y, pos.x + width, pos.y + text.y + style.FramePadding.y * 2.0f);
    ImGui::ItemSize(bb.GetSize(), style.FramePadding.y);
    if (!ImGui::ItemAdd(bb, id)) return false;

    ImGuiButtonFlags flags = ImGuiButtonFlags_None;
    if (g.LastItemData.InFlags & ImGuiItemFlags_ButtonRepeat) flags |= ImGuiButtonFlags_Repeat;
    bool hovered = false, held = false;
    const bool pressed = ImGui::ButtonBehavior(bb, id, &hovered, &held, flags);
    const ImU32 col =
        ImGui::GetColorU32(held && hovered ? ImGuiCol_ButtonActive : hovered ? ImGuiCol_ButtonHovered : ImGuiCol_Button);
    ImGui::RenderNavHighlight(bb, id);
    ImGui::RenderFrame(bb.Min, bb.Max, col, true, style.FrameRounding);
    if (g.LogEnabled) ImGui::LogSetNextTextDecoration("[", "]");
    const float top = bb.Min.y + style.FramePadding.y;
    const float left = bb.Min.x + style.FramePadding.x;
    const float line_height = ImGui::GetFontSize();
    int line = 0;
    for (const char* s = label; s < end; ++line) {
        const char* next = nullptr;
        const char* eol = wrapped_line_end(s, end, wrap, &next);
        const float w = ImGui::CalcTextSize(s, eol).x;
        const ImVec2 at(IM_FLOOR(left + std::max(0.0f, wrap - w) * style.ButtonTextAlign.x), top + float(line) * line_height);
        ImGui::RenderText(at, s, eol, false);
        s = next;
    }
    return pressed;
}

}  // namespace

bool fitting_checkbox(const char* label, bool* value) {
    if (radio_width(label) <= room()) return ImGui::Checkbox(label, value);
    const bool pressed = wrapped_toggle(label, *value, false);
    if (pressed) *value = !*value;
    return pressed;
}

bool fitting_radio(const char* label, bool active) {
    if (radio_width(label) <= room()) return ImGui::RadioButton(label, active);
    return wrapped_toggle(label, active, true);
}

bool fitting_button(const char* label) {
    if (button_width(label) <= room()) return ImGui::Button(label);
    return wrapped_button(label);
}

void fitting_text(const char* text, bool disabled) {
    if (disabled) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    if (disabled) ImGui::PopStyleColor();
}

void fitting_text_colored(unsigned int colour, const std::string& text) {
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
    ImGui::PopStyleColor();
}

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

void point_editing_hint() { fitting_text(i18n::tr("Double-click: add, right-click: delete"), true); }

}  // namespace splinelab::ui
