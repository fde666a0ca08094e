// The locks of an open exercise hold on every route into the scene: the
// mouse, the keyboard, the mirror, a control, undo and a host's document.
// Each refusal leaves the scene as it was, shows a notice naming what is
// fixed and is said to a screen reader.
#include <doctest/doctest.h>

#include "exercise_fixture.hpp"
#include "ui/accessibility_model.hpp"

using namespace splinelab;
using namespace splinelab::test;
using Json = state::Json;

namespace {

bool heard(const std::vector<std::string>& said, const std::string& what) {
    for (const std::string& s : said)
        if (s.find(what) != std::string::npos) return true;
    return false;
}

void open(UiHarness& ui, const std::string& exercise = tangent_exercise().dump()) {
    REQUIRE(ui.app().open_exercise(exercise, 0));
    ui.frames(2);
    ui.app().take_announcement();
}

}  // namespace

TEST_CASE("locks: a mouse drag of a locked point leaves it where it was and says why") {
    UiHarness ui("bezier");
    open(ui);
    const Json before = ui.state();
    const glm::dvec2 p0 = ui.handles()[0];
    ui.move_to(p0);
    ui.press();
    std::vector<std::string> said;
    for (int k = 1; k <= 6; ++k) {
        ui.move_to(p0 + glm::dvec2(10.0 * k, -8.0 * k));
        said.push_back(ui.app().take_announcement());
    }
    ui.release();
    said.push_back(ui.app().take_announcement());
    ui.frames(2);
    CHECK(ui.state() == before);
    CHECK(glm::length(ui.handles()[0] - p0) < 0.5);
    CHECK(ui.app().visible_notice() == "P0 is fixed in this exercise.");
    CHECK(heard(said, "P0 is fixed in this exercise."));
    CHECK_FALSE(heard(said, "Drag cancelled"));
    CHECK_FALSE(ui.app().undo());  // the refused drag left no step to undo

    // The editable point still drags.
    ui.drag(ui.handles()[1], ui.handles()[1] + glm::dvec2(30, 0));
    CHECK(point(ui.state(), 1).x > 2.05);
}

TEST_CASE("locks: the keyboard's arrows, Delete and Insert are refused on a locked scene") {
    UiHarness ui("bezier");
    open(ui);
    const Json before = ui.state();
    ui.type("]");  // P0
    REQUIRE(ui.app().selected_handle() == 0);
    ui.app().take_announcement();
    ui.key(ImGuiKey_RightArrow);
    CHECK(ui.state() == before);
    CHECK(ui.app().take_announcement() == "P0 is fixed in this exercise.");
    CHECK(ui.app().selected_handle() == 0);  // still on P0, for the next key
    ui.key(ImGuiKey_Delete);
    ui.frames(1);
    CHECK(ui.state() == before);
    ui.key(ImGuiKey_Insert);
    ui.frames(1);
    CHECK(ui.state()["points"].size() == 4);
    CHECK(ui.app().visible_notice().find("fixed in this exercise") != std::string::npos);
}

TEST_CASE("locks: the mirror's move and nudge of a locked point change nothing") {
    UiHarness ui("bezier");
    open(ui);
    const Json before = ui.state();
    ui::run_accessibility_command(ui.app(), R"({"cmd": "move", "index": 3, "x": 9, "y": 9})");
    ui.frames(2);
    CHECK(ui.state() == before);
    CHECK(ui.app().visible_notice() == "P3 is fixed in this exercise.");
    ui::run_accessibility_command(ui.app(), R"({"cmd": "nudge", "index": 2, "dx": 1, "dy": 0})");
    ui.frames(2);
    CHECK(ui.state() == before);
    CHECK(ui.app().visible_notice() == "P2 is fixed in this exercise.");
}

TEST_CASE("locks: a host's set-state that moves a locked point is refused; one that moves P1 is taken") {
    UiHarness ui("bezier");
    open(ui);
    const Json before = ui.state();
    Json moved = before;
    moved["points"][0] = Json::array({0.5, 0.5});
    const std::string error = ui.set_state(moved);
    CHECK(error.find("P0 is fixed in this exercise") != std::string::npos);
    ui.frames(1);
    CHECK(ui.state() == before);
    Json other_demo = scene_doc("lagrange", Json::parse(R"({"points": [[0, 0], [1, 1]]})"));
    CHECK(ui.set_state(other_demo) != "");
    CHECK(ui.app().demo_id() == "bezier");
    Json allowed = before;
    allowed["points"][1] = Json::array({1, 2});
    CHECK(ui.set_state(allowed) == "");
    ui.frames(1);
    CHECK(point(ui.state(), 1) == glm::dvec2(1, 2));
    CHECK(exercise_of(ui)["goals"][0]["live_pass"] == true);
}

TEST_CASE("locks: a control that changes a locked field is refused through set_control and the panel's key") {
    UiHarness ui("bezier");
    open(ui);
    const Json before = ui.state();
    // 'e' elevates the degree: it moves every control point and adds one.
    ui.type("e");
    ui.frames(1);
    CHECK(ui.state()["points"] == before["points"]);
    CHECK(ui.app().visible_notice().find("fixed in this exercise") != std::string::npos);
    // t only presents the scene: never locked.
    CHECK(ui.app().set_control("t", 0.25));
    CHECK(ui.state()["t"] == 0.25);
}

TEST_CASE("locks: undo and redo move only between scenes the locks allowed") {
    UiHarness ui("bezier");
    open(ui);
    REQUIRE(ui.app().move_handle(1, {1, 1}));
    ui.frames(2);
    REQUIRE(ui.app().move_handle(0, {3, 3}));  // refused
    ui.frames(2);
    CHECK(point(ui.state(), 0) == glm::dvec2(0, 0));
    CHECK(ui.app().undo());
    CHECK(point(ui.state(), 1) == glm::dvec2(2, -1));
    CHECK_FALSE(ui.app().undo());
    CHECK(ui.app().redo());
    CHECK(point(ui.state(), 1) == glm::dvec2(1, 1));
    CHECK(point(ui.state(), 0) == glm::dvec2(0, 0));
}

TEST_CASE("locks: closing the exercise frees the scene") {
    UiHarness ui("bezier");
    open(ui);
    ui.app().close_exercise();
    REQUIRE(ui.app().move_handle(0, {3, 3}));
    ui.frames(2);
    CHECK(point(ui.state(), 0) == glm::dvec2(3, 3));
    CHECK_FALSE(ui.app().has_exercise());
}
