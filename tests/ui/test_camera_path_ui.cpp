// The camera-path demo: its presets load and draw; the orientation rules
// measure as the lecture says (Frenet flips on the S curve and is undefined
// on its straight part, rolls on the helix where the rotation-minimizing
// frame does not; componentwise Euler angles detour on the loop); keys drag
// in 3D; the declared controls and keys edit the state; bad documents are
// refused and the scene is kept; the panel says its vectors as the
// description does; the description, the announcements and the mirror say
// the keys in the state's own 3D coordinates.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "ui/accessibility_model.hpp"
#include "ui/demo.hpp"
#include "ui/description.hpp"
#include "cell_number.hpp"
#include "ui_harness.hpp"

using namespace splinelab::test;
using Json = splinelab::state::Json;

namespace {

// The "rules" table's cell (row = rule, column) as a number.
double rule_cell(splinelab::test::UiHarness& ui, std::size_t row, std::size_t column) {
    for (const auto& t : ui.app().demo().tables())
        if (t.id == "rules") return splinelab::test::cell_number(t.rows.at(row).at(column));
    FAIL("no rules table");
    return 0.0;
}
enum Rule : std::size_t { frenet, rmf, slerp, squad, euler };
enum Column : std::size_t { turn = 1, roll = 2, largest = 3, undefined = 4 };

UiHarness& with_preset(UiHarness& ui, std::size_t i) {
    const auto& presets = demo_info("camera-path").presets;
    REQUIRE(i < presets.size());
    REQUIRE(ui.set_state(scene_doc("camera-path", presets[i].fields)) == "");
    ui.frames(2);
    return ui;
}

glm::dvec3 key(const Json& s, std::size_t i) {
    const Json& p = s["points"][i];
    return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
}

}  // namespace

TEST_CASE("camera-path: registered after the keyframe demo, every preset loads and draws") {
    const auto list = splinelab::ui::DemoRegistry::instance().list();
    for (std::size_t i = 0; i + 1 < list.size(); ++i)
        if (list[i]->id == "animation") CHECK(list[i + 1]->id == "camera-path");
    UiHarness ui("camera-path");
    const auto& presets = demo_info("camera-path").presets;
    CHECK(presets.size() >= 5);
    for (std::size_t i = 0; i < presets.size(); ++i) {
        CAPTURE(presets[i].name);
        with_preset(ui, i);
        const Json s = ui.state();
        CHECK(s["orientations"].size() == s["points"].size());
        CHECK(ui.handles().size() == s["points"].size());
    }
}

TEST_CASE("camera-path: on the S curve Frenet is undefined on the straight run and flips; the RMF does neither") {
    UiHarness ui("camera-path");
    with_preset(ui, 0);
    CHECK(rule_cell(ui, frenet, undefined) > 40);  // three of seven segments are straight
    CHECK(rule_cell(ui, frenet, largest) > 150);   // half a turn in one step at the inflection
    CHECK(rule_cell(ui, rmf, undefined) == 0);
    CHECK(rule_cell(ui, rmf, largest) < 10);
    CHECK(rule_cell(ui, rmf, roll) < 1);
    // t = 0.1 is on the straight run: the canvas says the frame is undefined there.
    ui.app().set_control("t", 0.1);
    ui.frames(1);
    CHECK(ui.state()["t"] == 0.1);
}

TEST_CASE("camera-path: on the helix Frenet rolls about the view and the rotation-minimizing frame hardly does") {
    UiHarness ui("camera-path");
    with_preset(ui, 2);
    const double frenet_roll = rule_cell(ui, frenet, roll), rmf_roll = rule_cell(ui, rmf, roll);
    CAPTURE(frenet_roll);
    CAPTURE(rmf_roll);
    CHECK(frenet_roll > 30);
    CHECK(rmf_roll < 0.05 * frenet_roll);
}

TEST_CASE("camera-path: on the loop the Euler angles turn much further than slerp, which squad smooths") {
    UiHarness ui("camera-path");
    with_preset(ui, 5);
    CHECK(ui.state()["orientation"] == "euler");
    CHECK(rule_cell(ui, euler, turn) > 1.3 * rule_cell(ui, slerp, turn));
    CHECK(rule_cell(ui, squad, undefined) == 0);
}

TEST_CASE("camera-path: controls and keys edit the state; play advances the flight") {
    UiHarness ui("camera-path");
    const std::vector<std::string> names = {"frenet", "rotation-minimizing", "slerp", "squad", "euler"};
    for (std::size_t m = 0; m < names.size(); ++m) {
        REQUIRE(ui.app().set_control("orientation", double(m)).error() == "");
        ui.frames(1);
        CHECK(ui.state()["orientation"] == names[m]);
    }
    ui.type("o");  // the next rule, wrapping round
    CHECK(ui.state()["orientation"] == "frenet");
    ui.type("m");
    CHECK(ui.state()["timing"] == "ease");
    const std::size_t n = ui.state()["points"].size();
    ui.type("n");
    CHECK(ui.state()["points"].size() == n + 1);
    CHECK(ui.state()["orientations"].size() == n + 1);
    ui.type("x");
    ui.type("x");
    CHECK(ui.state()["points"].size() == n - 1);
    CHECK(ui.state()["overlays"]["inset"] == true);
    ui.type("i");
    CHECK(ui.state()["overlays"]["inset"] == false);
    const double t0 = ui.state()["t"].get<double>();
    REQUIRE(ui.app().set_control("play", 1).error() == "");
    ui.frames(30);
    CHECK(ui.state()["t"].get<double>() != t0);
}

TEST_CASE("camera-path: a dragged key moves in 3D; orbiting moves the view, not the keys") {
    UiHarness ui("camera-path");
    const Json before = ui.state();
    const auto h = ui.handles();
    ui.drag(h[4], h[4] + glm::dvec2(40, -30));
    const Json after = ui.state();
    CHECK(glm::length(key(after, 4) - key(before, 4)) > 0.1);
    for (std::size_t i = 0; i < h.size(); ++i)
        if (i != 4) CHECK(key(after, i) == key(before, i));
    CHECK(glm::length(ui.handles()[4] - (h[4] + glm::dvec2(40, -30))) < 0.5);
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state() == before);
    const glm::dvec2 from = ui.empty_canvas_point(50.0);
    ui.drag(from, from + glm::dvec2(60, 0));
    CHECK(ui.state()["points"] == before["points"]);
    CHECK(glm::length(ui.handles()[0] - h[0]) > 5.0);
}

TEST_CASE("camera-path: bad documents are refused with a message naming the field, and the scene is kept") {
    UiHarness ui("camera-path");
    const Json before = ui.state();
    Json doc = before;
    doc["orientations"].erase(0);
    CHECK(ui.set_state(doc).find("\"orientations\" must have one [yaw, pitch, roll] per point") != std::string::npos);
    doc = before;
    doc["orientation"] = "banking";
    CHECK(ui.set_state(doc).find("\"orientation\" must be one of") != std::string::npos);
    doc = before;
    doc["t"] = 1.5;
    CHECK(ui.set_state(doc).find("\"t\"") != std::string::npos);
    doc = before;
    doc["orientations"][1] = {0, 400, 0};
    CHECK(ui.set_state(doc).find("outside the limit of 360") != std::string::npos);
    doc = before;
    doc["points"] = {{0, 0, 0}};
    CHECK(ui.set_state(doc).find("at least 2 keys") != std::string::npos);
    doc = before;
    doc["points"] = {{0, 0}, {1, 1}};
    CHECK(ui.set_state(doc) != "");
    CHECK(ui.state() == before);
    // Coincident keys load; the camera stays put and the canvas says so.
    doc = scene_doc("camera-path", {{"points", {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}}});
    CHECK(ui.set_state(doc) == "");
    ui.frames(2);
    CHECK(ui.state()["orientations"].size() == 3);
}

TEST_CASE("camera-path: the panel's forward and up are the description's, with real minus signs") {
    UiHarness ui("camera-path");
    // The description: "... It looks towards (0.96, −0.26, 0.00) with up (0.00, 0.00, −1.00)."
    const std::string said = ui.app().describe();
    const std::size_t towards = said.find("looks towards "), with_up = said.find(" with up ", towards);
    REQUIRE(towards != std::string::npos);
    REQUIRE(with_up != std::string::npos);
    const std::string forward = said.substr(towards + 14, with_up - towards - 14);
    const std::string up = said.substr(with_up + 9, said.find(')', with_up) + 1 - with_up - 9);
    CHECK(forward.find("\u2212") != std::string::npos);  // the default scene has a negative component
    const std::string panel = ui.demo_panel_text();
    CAPTURE(panel);
    CHECK(panel.find("forward " + forward) != std::string::npos);
    CHECK(panel.find("up " + up) != std::string::npos);
    CHECK(panel.find("-0.") == std::string::npos);
    CHECK(panel.find("-1.") == std::string::npos);
}

TEST_CASE("camera-path: the description, the announcements and the mirror say the keys in the state's coordinates") {
    UiHarness ui("camera-path");
    const Json keys = {{-5, -2, 0.5}, {-3, -2, 0.5}, {0, 1, 1.25}, {4, 2, -0.75}};
    REQUIRE(ui.set_state(scene_doc("camera-path", {{"points", keys}})) == "");
    ui.frames(2);
    // The state's numbers, not the projections the mouse picks.
    const std::string said = ui.app().describe();
    CAPTURE(said);
    CHECK(said.find("4 camera keys, from K0 (\u22125.00, \u22122.00, 0.50) to K3 (4.00, 2.00, \u22120.75).") !=
          std::string::npos);
    const glm::dvec2 projected = ui.app().handle_infos()[0].world;
    CHECK(said.find(splinelab::ui::spoken_point(projected)) == std::string::npos);
    ui.app().take_announcement();
    ui.type("]");
    CHECK(ui.app().take_announcement() == "K0, camera key, at (\u22125.00, \u22122.00, 0.50). 1 of 4.");

    const Json mirror = Json::parse(splinelab::ui::accessibility_json(ui.app()));
    CHECK(mirror["dimensions"] == 3);
    CHECK(mirror["points"][3]["x"] == 4.0);
    CHECK(mirror["points"][3]["y"] == 2.0);
    CHECK(mirror["points"][3]["z"] == -0.75);
    CHECK(mirror["points"][3]["value"] == "x 4.00, y 2.00, z \u22120.75");

    // A move from the mirror: text with either minus sign, z required.
    const auto command = [&](const Json& c) { return splinelab::ui::run_accessibility_command(ui.app(), c.dump()); };
    CHECK(command({{"cmd", "move"}, {"index", 2}, {"x", "\u22121.5"}, {"y", "-2.25"}, {"z", 3}}) == "");
    ui.frames(1);
    CHECK(key(ui.state(), 2) == glm::dvec3(-1.5, -2.25, 3.0));
    CHECK(ui.app().take_announcement().rfind("K2 moved to (\u22121.50, \u22122.25, 3.00).", 0) == 0);
    CHECK(command({{"cmd", "move"}, {"index", 2}, {"x", 1}, {"y", 1}}).find("finite") != std::string::npos);
    CHECK(command({{"cmd", "nudge"}, {"index", 2}, {"dx", 0}, {"dy", 0}, {"dz", -1}}) == "");
    ui.frames(1);
    CHECK(key(ui.state(), 2).z == doctest::Approx(2.9));
    CHECK(key(ui.state(), 2).x == -1.5);
    ui.ctrl_key(ImGuiKey_Z);
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(key(ui.state(), 2) == glm::dvec3(0, 1, 1.25));
}
