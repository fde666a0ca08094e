// Nothing the side panel draws runs past its edge, in any locale and at the
// lecture scales. ImGui does not wrap a checkbox's, radio's or button's
// label: a long one would be cut at the panel's edge, and the key hint at its
// end is the part lost. The panel draws those with fitting_checkbox and the
// others, which wrap the label inside the row; what is measured here is what
// ImGui laid out, every item of the panel.
#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "locale_files.hpp"
#include "panel_measure.hpp"
#include "ui/control.hpp"
#include "ui/overlays.hpp"
#include "ui/result_table.hpp"
#include "ui/widgets.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using splinelab::test::UiHarness;

namespace {

// The panel's sections (App::side_panel): closed ones are opened, so their
// checkboxes and buttons are measured too.
void open_every_section(UiHarness& ui) {
    ImGuiWindow* panel = test::panel_window();
    REQUIRE(panel != nullptr);
    test::open_panel_sections(panel, {"controls", "explanation", "continuity", "lecture", "view", "export"});
    ui.frames(3);  // the sections drawn, then the scrollbar their length asks for, then the layout with it
}

const std::string kLong = "Iso-curves at u and v through S(u, v), with both tangents, the normal and the curvature";

// The demo's controls and overlays as the panel draws them (draw_controls,
// overlay_checkboxes), in a window with the panel's row, measured as ImGui
// laid them out: how far they reach past the row.
float controls_overflow(UiHarness& ui, const ui::DemoInfo& info) {
    const ImGuiWindow* panel = test::panel_window();
    REQUIRE(panel != nullptr);
    const float row = panel->WorkRect.GetWidth();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos({0, 0});
    ImGui::SetNextWindowSize({row + 2 * ImGui::GetStyle().WindowPadding.x, 4000});
    ImGui::Begin("##controls-probe", nullptr, ImGuiWindowFlags_NoScrollbar);
    const ImGuiWindow* w = ImGui::GetCurrentWindow();
    CHECK(w->WorkRect.GetWidth() == doctest::Approx(row).epsilon(0.01));
    ImGui::PushID("demo");
    ui::Controls& controls = ui.app().demo().controls();
    ui::draw_controls(controls, 0, controls.size(), ui::label_column(controls));
    ImGui::PopID();
    ui::Overlays overlays(info.overlays);
    ui::overlay_checkboxes(info.overlays, overlays);
    const float reach = test::overflow(w);
    ImGui::End();
    ImGui::Render();
    return reach;
}

}  // namespace

// In English, in the pseudo-locale (every message 40% longer) and in Korean,
// at UI scale 1 (the panel at its default width), 1.5 and 2 (a lecture hall).
TEST_CASE("every control and overlay, with its key hint, stays inside the panel's row in every locale and at every lecture scale") {
    int measured = 0;
    for (const auto* info : ui::DemoRegistry::instance().list()) {
        UiHarness ui(info->id);  // 1280 x 800: the wide layout, the panel beside the canvas
        for (const char* locale : {"en", "en-XA", "ko"}) {
            test::use_locale(ui.app(), locale);
            for (const float scale : {1.0f, 1.5f, 2.0f}) {
                ui.app().set_ui_scale(scale);
                ui.frames(2);  // the atlas with the locale's glyphs at this size, then the layout with them
                REQUIRE(test::panel_row_width() > 200.0f);
                const float reach = controls_overflow(ui, *info);
                INFO(std::string(locale) << " " << info->id << " at scale " << scale << ": the panel's row is "
                                         << test::panel_row_width() << " px; a control or overlay reaches " << reach
                                         << " px past it");
                CHECK(reach < 1.0f);
                ++measured;
            }
        }
        test::use_locale(ui.app(), "en");
    }
    CHECK(measured > 50);
}

namespace {

// The panel measured from its top to its bottom, half a panel at a time:
// ImGui skips the items of a child window outside its parent (a table that
// scrolls is one), so each table is measured where it is in view.
struct PanelReach {
    float items = 0.0f;  // the widest item past the row
    float cells = 0.0f;  // the worst table (table_overflow)
    std::string worst_table;
    std::set<ImGuiID> tables;
};

PanelReach measure_whole_panel(UiHarness& ui) {
    PanelReach reach;
    for (float y = 0.0f;; y += 0.5f * test::panel_window()->InnerRect.GetHeight()) {
        ImGui::SetScrollY(test::panel_window(), y);
        ui.frames(2);  // scrolled there, then the child windows now in view laid out
        const ImGuiWindow* panel = test::panel_window();
        REQUIRE(panel != nullptr);
        reach.items = std::max(reach.items, test::overflow(panel));
        for (const ImGuiTable* t : test::tables_in(panel)) {
            reach.tables.insert(t->ID);
            const float r = test::table_overflow(*t);
            if (r <= reach.cells) continue;
            reach.cells = r;
            reach.worst_table = t->InnerWindow != t->OuterWindow ? t->InnerWindow->Name : "a table without scrolling";
        }
        if (y >= panel->ScrollMax.y) break;
    }
    ImGui::SetScrollY(test::panel_window(), 0.0f);
    return reach;
}

std::size_t drawn_result_tables(ui::Demo& demo) {
    std::size_t n = 0;
    for (const ui::ResultTable& t : demo.tables()) n += t.columns.empty() && t.rows.empty() ? 0u : 1u;
    return n;
}

}  // namespace

// Everything the panel draws, with every section open: the demo's own texts,
// hints, plots and their values, the tables with their captions, headers and
// cells, the continuity table, the sections' headers and the view section's
// slider too. A table may scroll sideways inside the row where its words are
// too wide to wrap, but no cell is cut.
TEST_CASE("nothing the side panel draws runs past its edge, in every locale and at every lecture scale") {
    int measured = 0, tables = 0;
    for (const auto* info : ui::DemoRegistry::instance().list()) {
        UiHarness ui(info->id);  // 1280 x 800: the wide layout, the panel beside the canvas
        ui.frames(1);
        open_every_section(ui);
        for (const char* locale : {"en", "en-XA", "ko"}) {
            test::use_locale(ui.app(), locale);
            for (const float scale : {1.0f, 1.5f, 2.0f}) {
                ui.app().set_ui_scale(scale);
                ui.frames(3);  // the atlas with the locale's glyphs at this size, then the layout with them
                REQUIRE(test::panel_row_width() > 200.0f);
                const PanelReach reach = measure_whole_panel(ui);
                INFO(std::string(locale) << " " << info->id << " at scale " << scale << ": the panel's row is "
                                         << test::panel_row_width() << " px; the widest item reaches " << reach.items
                                         << " px past it; a table's cell or column " << reach.cells << " px past what "
                                         << "can be seen of it (" << reach.worst_table << ")");
                CHECK(reach.items < 1.0f);
                CHECK(reach.cells < 1.0f);
                // Every table of the demo was drawn and measured.
                CHECK(reach.tables.size() >= drawn_result_tables(ui.app().demo()));
                tables += static_cast<int>(reach.tables.size());
                ++measured;
            }
        }
        test::use_locale(ui.app(), "en");
    }
    CHECK(measured > 50);
    CHECK(tables > 50);
}

TEST_CASE("the measure sees a label too long for the panel; the panel's widgets wrap it and stay one clickable item") {
    UiHarness ui("catmull-rom");
    ui.frames(2);
    const float row = test::panel_row_width();
    REQUIRE(row > 200.0f);

    // ImGui's own widgets with a label longer than the row run past it, and
    // the measure sees that; the panel's widgets with the same label do not,
    // they take more lines instead.
    const std::string label = kLong + "  [i]##probe";
    struct Drawn {
        float reach = 0, height = 0, line = 0;
    };
    const auto probe = [&](auto draw) {
        ImGui::NewFrame();
        ImGui::SetNextWindowPos({0, 0});
        ImGui::SetNextWindowSize({row + 2 * ImGui::GetStyle().WindowPadding.x, 600});
        ImGui::Begin("##probe", nullptr, ImGuiWindowFlags_NoScrollbar);
        draw();
        const ImGuiWindow* w = ImGui::GetCurrentWindow();
        CHECK(w->WorkRect.GetWidth() == doctest::Approx(row).epsilon(0.01));
        const Drawn drawn{test::overflow(w), ImGui::GetItemRectSize().y, ImGui::GetFrameHeight()};
        ImGui::End();
        ImGui::Render();
        return drawn;
    };
    bool on = false;
    CHECK(probe([&] { ImGui::Checkbox(label.c_str(), &on); }).reach > 100.0f);
    CHECK(probe([&] { ImGui::RadioButton(label.c_str(), true); }).reach > 100.0f);
    CHECK(probe([&] { ImGui::Button(label.c_str()); }).reach > 100.0f);
    for (const Drawn& d : {probe([&] { ui::fitting_checkbox(label.c_str(), &on); }),
                           probe([&] { ui::fitting_radio(label.c_str(), true); }),
                           probe([&] { ui::fitting_button(label.c_str()); })}) {
        INFO("a wrapped widget reaches " << d.reach << " px past the row and is " << d.height << " px tall");
        CHECK(d.reach < 1.0f);
        CHECK(d.height > 1.8f * d.line);  // on two lines at least
    }
    // A label that fits is ImGui's own widget, on one line as before.
    const Drawn hull = probe([&] { ui::fitting_checkbox("Hull  [h]##hull", &on); });
    CHECK(hull.reach < 1.0f);
    CHECK(hull.height == doctest::Approx(hull.line));

    // In the panel: the checkbox "closed curve  [o]" with a long label is one
    // item with its id as before, clicked on its last line it toggles.
    ui::Control* closed = nullptr;
    for (ui::Control& c : ui.app().demo().controls())
        if (c.spec.name == "closed") closed = &c;
    REQUIRE(closed != nullptr);
    closed->spec.label = kLong;
    ui.frames(2);
    CHECK(controls_overflow(ui, test::demo_info("catmull-rom")) < 1.0f);
    ImGuiWindow* panel = test::panel_window();
    REQUIRE(panel != nullptr);
    const ImGuiID id = ImHashStr((ui::visible_label(closed->spec) + "##closed").c_str(), 0, ImHashStr("demo", 0, panel->ID));
    const float x = panel->WorkRect.Min.x + 0.5f * panel->WorkRect.GetWidth();
    float top = -1, bottom = -1;
    for (float y = panel->InnerRect.Min.y + 1; y < panel->InnerRect.Max.y; y += 2) {
        ui.move_to({x, y});
        if (GImGui->HoveredId == id) {
            if (top < 0) top = y;
            bottom = y;
        } else if (top >= 0) {
            break;
        }
    }
    REQUIRE_MESSAGE(top >= 0, "the wrapped checkbox is not found by its id");
    CHECK(bottom - top > 1.5f * ImGui::GetFontSize());  // hovered over more than one line
    const double before = closed->get();
    ui.click({x, bottom});
    CHECK(closed->get() != before);
}

