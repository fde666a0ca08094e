// After each edit a short announcement (WCAG 4.1.3, status messages), for the declared
// controls too: a change through the ImGui panel, the control's key or the
// mirror says the control's new value, with the points and joints it
// changed, and a slider dragged in the panel speaks at most about twice a
// second, then once with its final value.
#include <optional>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <imgui_internal.h>

#include "ui/announcer.hpp"
#include "ui/description.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using splinelab::test::UiHarness;

namespace {

// Where the panel draws the control whose widget label is `label` (as
// draw_control makes it: "label  [k]##name"): found by hovering down the
// panel until ImGui reports that widget's id under the mouse.
std::optional<glm::dvec2> panel_widget(UiHarness& ui, const std::string& label, double x) {
    ImGuiWindow* panel = nullptr;
    for (ImGuiWindow* w : GImGui->Windows)
        if (std::string(w->Name).find("##splinelab/##panel") == 0) panel = w;
    if (!panel) return std::nullopt;
    const ImGuiID id = ImHashStr(label.c_str(), 0, ImHashStr("demo", 0, panel->ID));
    for (double y = panel->Pos.y; y < panel->Pos.y + panel->Size.y; y += 4) {
        ui.move_to({x, y});
        if (GImGui->HoveredId == id) return glm::dvec2(x, y);
    }
    return std::nullopt;
}

// A declaration with a fixed value, as a demo's binding would give it.
ui::Control control(const char* label, ui::ControlKind kind, double value, double step = 0.0,
                    std::vector<std::string> choices = {}) {
    ui::Control c;
    c.spec.name = label;
    c.spec.label = label;
    c.spec.kind = kind;
    c.spec.min = -1;
    c.spec.max = 7;
    c.spec.step = step;
    c.spec.choices = std::move(choices);
    c.get = [value] { return value; };
    return c;
}

}  // namespace

TEST_CASE("control_change_sentence: from the declaration and the value now") {
    using K = ui::ControlKind;
    CHECK(ui::control_change_sentence(control("degree p", K::integer, 3), false) == "Degree p set to 3.");
    CHECK(ui::control_change_sentence(control("closed curve", K::checkbox, 1), false) == "Closed curve on.");
    CHECK(ui::control_change_sentence(control("closed curve", K::checkbox, 0), false) == "Closed curve off.");
    CHECK(ui::control_change_sentence(control("knots", K::choice, 1, 0, {"uniform", "open uniform", "custom"}), false) ==
          "Knots: open uniform.");
    CHECK(ui::control_change_sentence(control("t", K::slider, 0.4251, 0.001), true) == "t = 0.425.");
    CHECK(ui::control_change_sentence(control("tension s", K::slider, -0.2, 0.01), false) ==
          "Tension s set to \u22120.20.");
    CHECK(ui::control_change_sentence(control("Elevate degree", K::button, 0), false) == "Elevate degree.");
}

TEST_CASE("a control changed through the mirror or its key is announced, with the joints it changed") {
    UiHarness ui("bspline");
    ui.app().take_announcement();
    REQUIRE(ui.app().set_control("degree", 2).ok());
    // 7 points on open-uniform knots: degree 2 has n - p = 5 pieces, 4 joints (cubic: 3).
    const std::string said = ui.app().take_announcement();
    CHECK(said == "Degree p set to 2. The curve now has 4 joints.");
    UiHarness cr("catmull-rom");
    cr.app().take_announcement();
    cr.type("o");  // the "closed curve" key
    CHECK(cr.app().take_announcement().find("Closed curve on.") == 0);
    cr.type("o");
    CHECK(cr.app().take_announcement().find("Closed curve off.") == 0);
}

TEST_CASE("a button that adds a point says the new count") {
    UiHarness ui("bezier");
    const std::size_t n = ui.app().handle_infos().size();
    ui.app().take_announcement();
    REQUIRE(ui.app().set_control("elevate", 1).ok());
    const std::string said = ui.app().take_announcement();
    CHECK(said.find("Elevate degree.") == 0);
    CHECK(said.find("Now " + ui::counted(n + 1, "point") + ".") != std::string::npos);
}

TEST_CASE("the panel: a checkbox click is announced; a dragged slider at most twice a second, then its final value") {
    UiHarness ui("catmull-rom");
    ui.frames(2);
    const auto closed = panel_widget(ui, "closed curve  [o]##closed", 40);
    REQUIRE(closed);
    ui.app().take_announcement();
    ui.click(*closed);
    const auto said = ui.announcements(2);
    REQUIRE(said.size() == 1);
    CHECK(said[0].find("Closed curve on.") == 0);

    // The tension slider, dragged for a second at 60 frames a second.
    std::optional<glm::dvec2> slider;
    for (double x : {60.0, 120.0, 180.0})
        if ((slider = panel_widget(ui, "tension s##tension", x))) break;
    REQUIRE(slider);
    ui.app().take_announcement();
    ui.move_to(*slider);
    ui.press();
    std::vector<std::string> during;
    for (int i = 1; i <= 60; ++i) {
        ui.move_to(*slider + glm::dvec2(i % 2 ? 1.0 * i : -1.0 * i, 0));
        if (std::string a = ui.app().take_announcement(); !a.empty()) during.push_back(a);
    }
    CHECK(during.size() >= 1);
    CHECK(during.size() <= 3);
    for (const auto& a : during) CHECK(a.find("Tension s set to ") == 0);
    ui.release();
    const auto after = ui.announcements(3);
    CHECK(after.size() <= 1);
    // The last word, whether the interval let it through during the drag or after it, is the final value.
    during.insert(during.end(), after.begin(), after.end());
    const std::string tension = ui::spoken_number(ui.state()["tension"].get<double>());
    CHECK(during.back() == "Tension s set to " + tension + ".");
}

TEST_CASE("a demo's own key command says the controls it changed, and a canvas notice is said once") {
    // The knot editor's keys are the B-spline demo's commands: "." moves the
    // selected knot, and the "value of tᵢ" control it changed is what is said.
    UiHarness ui("bspline");  // open uniform: t4 = 0.25
    ui.type("}}}}}");
    ui.announcements(40);
    ui.type(".");
    const auto said = ui.announcements(3);
    REQUIRE(said.size() == 1);
    CHECK(said[0].find("set to 0.26.") != std::string::npos);

    // One Hermite point draws the "needs two end points" notice every frame;
    // it is announced when it appears, not again while it stays.
    UiHarness hermite("hermite");
    REQUIRE(hermite.set_state(test::scene_doc("hermite", {{"points", {{0, 0}}}, {"tangents", {{1, 0}}}})) == "");
    const auto notices = hermite.announcements(5);
    int heard = 0;
    for (const auto& a : notices) heard += a.find("two end points") != std::string::npos;
    CHECK(heard == 1);
    CHECK(hermite.announcements(5).empty());
}

TEST_CASE("a key command's words and a point's move in one poll of the page are both said, in order") {
    // The page reads the announcements four times a second; a knot key and a
    // point moved from the mirror within one poll must both reach it.
    UiHarness ui("bspline");
    ui.type("}}}}}");
    ui.announcements(40);
    ui.type(".");
    REQUIRE(ui.app().move_handle(0, {0.5, 0.5}));
    ui.frames(2);
    const std::string said = ui.app().take_announcement();
    const auto knot = said.find("set to 0.26.");
    const auto moved = said.find("P0 moved to");
    CHECK(knot != std::string::npos);
    CHECK(moved != std::string::npos);
    CHECK(knot < moved);
}
