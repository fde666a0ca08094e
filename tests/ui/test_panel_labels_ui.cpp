// Every label the side panel draws for a demo's declarations (controls and
// overlays, with their key hints) fits the panel at its default width and
// font. ImGui does not wrap a checkbox's or a button's label: a longer one is
// cut at the panel's edge, and the key hint at its end is the part lost.
#include <algorithm>
#include <string>

#include <doctest/doctest.h>
#include <imgui_internal.h>

#include "ui/control.hpp"
#include "ui/overlays.hpp"
#include "ui/widgets.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using splinelab::test::UiHarness;

namespace {

// The panel's row width as drawn in the last frame: its work area, which
// leaves out the padding and the scrollbar when there is one.
float panel_row_width() {
    for (ImGuiWindow* w : GImGui->Windows)
        if (std::string(w->Name).find("##splinelab/##panel") == 0) return w->WorkRect.GetWidth();
    return 0.0f;
}

float text_width(const std::string& text) { return ImGui::CalcTextSize(text.c_str(), nullptr, true).x; }

// The widest thing draw_control puts on one row for this control: a checkbox
// is its box and text; a slider's, number's or menu's label sits beside the
// widget or, when too long for that, alone above it; a choice has its label
// above and one radio per option; a button is its text and frame padding.
float widest_part(const ui::ControlSpec& s) {
    const std::string label = ui::visible_label(s);
    switch (s.kind) {
        case ui::ControlKind::checkbox: return ui::radio_width(label.c_str());
        case ui::ControlKind::button: return ui::button_width(label.c_str());
        case ui::ControlKind::choice: {
            float widest = text_width(s.label);
            for (const std::string& option : s.choices) widest = std::max(widest, ui::radio_width(option.c_str()));
            return widest;
        }
        default: return text_width(label);
    }
}

}  // namespace

TEST_CASE("every control and overlay label, with its key hint, fits the default panel width") {
    int checked = 0;
    for (const auto* info : ui::DemoRegistry::instance().list()) {
        UiHarness ui(info->id);  // 1280 x 800 at scale 1: the wide layout, the panel at its default width
        const float row = panel_row_width();
        REQUIRE(row > 200.0f);
        for (const ui::Control& c : ui.app().demo().controls()) {
            INFO(info->id << ": control \"" << ui::visible_label(c.spec) << "\" needs " << widest_part(c.spec)
                          << " px of " << row);
            CHECK(widest_part(c.spec) <= row);
            ++checked;
        }
        for (const ui::OverlaySpec& o : info->overlays) {
            const std::string label = ui::overlay_label(o);
            INFO(info->id << ": overlay \"" << label << "\" needs " << ui::radio_width(label.c_str()) << " px of "
                          << row);
            CHECK(ui::radio_width(label.c_str()) <= row);
            ++checked;
        }
    }
    CHECK(checked > 50);
}

TEST_CASE("the measure sees a label too long for the panel") {
    UiHarness ui("surface");
    const float row = panel_row_width();
    const ui::OverlaySpec long_label{"x", "Iso-curves at u, v with S(u,v), both tangents and the normal", 'i'};
    CHECK(ui::radio_width(ui::overlay_label(long_label).c_str()) > row);
    const ui::OverlaySpec short_label{"x", "Hull", 'h'};
    CHECK(ui::radio_width(ui::overlay_label(short_label).c_str()) < row);
}
