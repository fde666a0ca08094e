// Everything the mouse does to the points, done with the keyboard alone
// (WCAG 2.1.1): choose a point, move it (fine steps, snap), add and delete
// points, cycle through stacked points, step t, leave the canvas with
// Escape, hear the curve; and the announcements that follow each edit; in a
// 3D scene, the arrows and Page Up / Page Down move a point along world axes.
#include <cmath>
#include <cstdio>

#include <doctest/doctest.h>

#include "ui/announcer.hpp"
#include "ui/description.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using splinelab::test::point;
using splinelab::test::scene_doc;
using splinelab::test::UiHarness;

namespace {

std::size_t point_count(UiHarness& ui) { return ui.state()["points"].size(); }

bool near(glm::dvec3 a, glm::dvec3 b) { return glm::length(a - b) < 1e-9; }

}  // namespace

TEST_CASE("keyboard: ] selects a point, the arrows move it, Shift moves a tenth as far, undo restores") {
    for (const char* id : {"bezier", "lagrange", "catmull-rom", "bspline", "subdivision"}) {
        INFO(id);
        UiHarness ui(id);
        const glm::dvec2 p0 = point(ui.state(), 0);
        ui.type("]");
        CHECK(ui.app().selected_handle() == 0);
        CHECK(ui.app().take_announcement().find("P0") != std::string::npos);
        ui.key(ImGuiKey_RightArrow);
        const glm::dvec2 p1 = point(ui.state(), 0);
        const double step = p1.x - p0.x;
        CHECK(step > 0);
        CHECK(p1.y == doctest::Approx(p0.y));
        CHECK(ui.app().take_announcement().find("P0 moved to") != std::string::npos);
        ui.key(ImGuiKey_UpArrow, true);
        const glm::dvec2 p2 = point(ui.state(), 0);
        CHECK(p2.y - p1.y == doctest::Approx(step / 10));  // world y is up
        CHECK(p2.x == doctest::Approx(p1.x));
        ui.ctrl_key(ImGuiKey_Z);
        ui.ctrl_key(ImGuiKey_Z);
        CHECK(point(ui.state(), 0).x == doctest::Approx(p0.x));
        CHECK(point(ui.state(), 0).y == doctest::Approx(p0.y));
    }
}

TEST_CASE("keyboard: with snap to grid on, every step lands on the grid, fine steps too") {
    UiHarness ui("bezier");
    ui.type("]");
    const double x0 = point(ui.state(), 0).x;
    ui.key(ImGuiKey_RightArrow);
    const double cell = point(ui.state(), 0).x - x0;
    REQUIRE(cell > 0);
    ui.type("g");  // snap on
    for (bool fine : {true, false}) {
        ui.key(ImGuiKey_LeftArrow, fine);
        const glm::dvec2 p = point(ui.state(), 0);
        CHECK(std::abs(p.x / cell - std::round(p.x / cell)) < 1e-9);
        CHECK(std::abs(p.y / cell - std::round(p.y / cell)) < 1e-9);
    }
}

TEST_CASE("keyboard: arrows pan the view when no point is selected, Page Up zooms") {
    UiHarness ui("bezier");
    const auto state = ui.state();
    const glm::dvec2 before = ui.handles()[0];
    ui.key(ImGuiKey_RightArrow);
    CHECK(ui.handles()[0].x < before.x);  // the view moved right: the scene shifts left
    CHECK(ui.state() == state);
    const glm::dvec2 a = ui.handles()[0], b = ui.handles()[3];
    ui.key(ImGuiKey_PageUp);
    CHECK(glm::length(ui.handles()[3] - ui.handles()[0]) > 1.2 * glm::length(b - a));
}

TEST_CASE("keyboard: Insert adds a point after the selected one, Delete removes it, where the demo allows") {
    for (const char* id : {"bezier", "hermite", "catmull-rom", "nurbs"}) {
        INFO(id);
        UiHarness ui(id);
        const std::size_t n = point_count(ui);
        ui.type("]");
        ui.key(ImGuiKey_Insert);
        CHECK(point_count(ui) == n + 1);
        CHECK(ui.app().take_announcement().find("Added P1") != std::string::npos);
        CHECK(ui.app().selected_handle() == 1);
        const glm::dvec2 added = point(ui.state(), 1);
        const glm::dvec2 mid = 0.5 * (point(ui.state(), 0) + point(ui.state(), 2));
        CHECK(glm::length(added - mid) < 1e-9);  // on the edge to the next point
        ui.key(ImGuiKey_Delete);
        CHECK(point_count(ui) == n);
        CHECK(ui.app().take_announcement().find("Deleted") != std::string::npos);
    }
}

TEST_CASE("keyboard: deleting stops at the demo's minimum and says so") {
    UiHarness ui("catmull-rom");
    REQUIRE(ui.set_state(scene_doc("catmull-rom", {{"points", {{0, 0}, {1, 1}}}})) == "");
    ui.type("]");
    ui.key(ImGuiKey_Delete);
    CHECK(point_count(ui) == 2);
    CHECK(ui.app().take_announcement().find("cannot be deleted") != std::string::npos);
}

TEST_CASE("keyboard: \\ cycles through points that lie on top of each other") {
    UiHarness ui("bezier");
    REQUIRE(ui.set_state(scene_doc("bezier", {{"points", {{0, 0}, {2, 2}, {2, 2}, {4, 0}}}})) == "");
    ui.frames(2);
    REQUIRE(ui.app().select_handle(1));
    ui.type("\\");
    CHECK(ui.app().selected_handle() == 2);
    ui.type("\\");
    CHECK(ui.app().selected_handle() == 1);
    ui.key(ImGuiKey_DownArrow);  // the selected one moves, its twin stays
    CHECK(point(ui.state(), 1).y < 2);
    CHECK(point(ui.state(), 2).y == 2);
}

TEST_CASE("keyboard: < and > step the curve parameter where the demo declares one") {
    UiHarness ui("hermite");
    const double t = ui.state()["t"];
    ui.type(">");
    CHECK(double(ui.state()["t"]) == doctest::Approx(t + 0.01));
    ui.type("<<");
    CHECK(double(ui.state()["t"]) == doctest::Approx(t - 0.01));
    CHECK(ui.app().take_announcement() == "t = " + std::to_string(t - 0.01).substr(0, 4) + ".");
}

TEST_CASE("keyboard: Escape closes the help first, then asks the platform to release the focus") {
    UiHarness ui("bezier");
    ui.type("?");
    ui.key(ImGuiKey_Escape);
    CHECK_FALSE(ui.app().take_requests().release_focus);
    ui.key(ImGuiKey_Escape);
    CHECK(ui.app().take_requests().release_focus);
}

TEST_CASE("keyboard: Escape during a mouse drag puts the point back and does not release the focus") {
    UiHarness ui("bezier");
    const auto before = ui.state();
    const glm::dvec2 h = ui.handles()[1];
    ui.move_to(h);
    ui.press();
    for (int i = 1; i <= 5; ++i) ui.move_to(h + glm::dvec2(12.0 * i, 6.0 * i));
    REQUIRE(ui.state() != before);
    ui.key(ImGuiKey_Escape);
    CHECK(ui.state() == before);
    CHECK_FALSE(ui.app().take_requests().release_focus);
    ui.move_to(h + glm::dvec2(90, 40));  // the held button no longer drags
    ui.release();
    CHECK(ui.state() == before);
}

TEST_CASE("the mirror's edit API: checked now, applied through the editor in the next frame, one undo step") {
    UiHarness ui("hermite");
    CHECK(ui.app().move_handle(0, {std::nan(""), 0}).code() == ErrorCode::not_finite);
    CHECK(ui.app().move_handle(0, {2e6, 0}).code() == ErrorCode::out_of_range);
    CHECK(ui.app().move_handle(99, {0, 0}).code() == ErrorCode::out_of_range);
    CHECK(ui.app().delete_handle(99).code() == ErrorCode::out_of_range);
    const auto infos = ui.app().handle_infos();
    REQUIRE(infos.size() == 6);  // 3 points and their 3 tangent handles
    CHECK(infos[0].name == "P0");
    CHECK(infos[0].role == "control point");
    CHECK(infos[4].name == "m1");
    CHECK(infos[4].role == "tangent handle");
    // A tangent handle moved by the API changes the tangent, as a drag would.
    const glm::dvec2 m1 = splinelab::test::vec2(ui.state()["tangents"][1]);
    REQUIRE(ui.app().move_handle(4, infos[1].world + glm::dvec2(1, 1)).ok());
    ui.frames(1);
    CHECK(splinelab::test::vec2(ui.state()["tangents"][1]).x == doctest::Approx(3.0));
    CHECK(splinelab::test::vec2(ui.state()["tangents"][1]) != m1);
    CHECK(ui.app().take_announcement().find("m1 moved to (") != std::string::npos);
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(splinelab::test::vec2(ui.state()["tangents"][1]) == m1);
}

TEST_CASE("announcements name the joint whose continuity an edit changed") {
    UiHarness ui("bezier");
    REQUIRE(ui.app().set_control("mode", 1).ok());  // the spline path: its 4th joint type is a corner at P9
    ui.frames(2);
    // The shape's sentence, not yet taken by a poll, is not lost to the move
    // that follows: both are said, in order.
    const auto h = ui.app().handle_infos();
    REQUIRE(h.size() == 13);
    // P10 mirrored through P9 from P8 makes the corner's tangents equal: C1.
    REQUIRE(ui.app().move_handle(10, 2.0 * h[9].world - h[8].world).ok());
    ui.frames(1);
    const std::string said = ui.app().take_announcement();
    CHECK(said.find("Shape") == 0);
    CHECK(said.find("P10 moved to (2.40, 2.40).") != std::string::npos);
    CHECK(said.find("Joint 3 is now C1") != std::string::npos);
    // A second move of the same point replaces the first one not yet taken.
    REQUIRE(ui.app().move_handle(10, h[10].world).ok());
    ui.frames(1);
    REQUIRE(ui.app().move_handle(10, 2.0 * h[9].world - h[8].world).ok());
    ui.frames(1);
    const std::string again = ui.app().take_announcement();
    CHECK(again.find("P10 moved to (2.40, 2.40).") == 0);
    CHECK(again.find("P10 moved to", 1) == std::string::npos);
}

TEST_CASE("announcements while dragging: at most about two a second, and one when the drag ends") {
    UiHarness ui("lagrange");
    const glm::dvec2 h = ui.handles()[1];
    ui.move_to(h);
    ui.press();
    std::vector<std::string> said;
    for (int i = 1; i <= 60; ++i) {  // one second at 60 frames a second
        ui.move_to(h + glm::dvec2(i, 0.5 * i));
        if (std::string a = ui.app().take_announcement(); !a.empty()) said.push_back(a);
    }
    CHECK(said.size() >= 1);
    CHECK(said.size() <= 3);
    ui.release();
    const auto after = ui.announcements(2);
    REQUIRE(after.size() == 1);
    CHECK(after[0].find("P1 moved to") == 0);
}

TEST_CASE("joint_change_sentence: changed classes by joint number, or the new count") {
    CHECK(ui::joint_change_sentence({"C2", "C0"}, {"C2", "C1"}) == "Joint 2 is now C1.");
    CHECK(ui::joint_change_sentence({"C2"}, {"C2", "C2"}) == "The curve now has 2 joints.");
    CHECK(ui::joint_change_sentence({"C1"}, {"C1"}).empty());
}

TEST_CASE("y plays the curve: a stereo clip for the platform") {
    UiHarness ui("catmull-rom");
    ui.type("y");
    const ui::PlatformRequests r = ui.app().take_requests();
    CHECK(r.audio.sample_rate > 0);
    CHECK(r.audio.stereo.size() > 1000);
    CHECK(r.audio.stereo.size() % 2 == 0);
}

TEST_CASE("every demo describes its scene from the state, and the description follows an edit") {
    for (const auto* info : ui::DemoRegistry::instance().list()) {
        INFO(info->id);
        UiHarness ui(info->id);
        const std::string before = ui.app().describe();
        CHECK(before.find(info->title) == 0);
        const auto h = ui.app().handle_infos();
        if (h.empty()) continue;
        CHECK(before.find(h[0].name) != std::string::npos);
        REQUIRE(ui.app().move_handle(0, h[0].world + glm::dvec2(0.5, 0.25)).ok());
        ui.frames(40);  // the description is rebuilt at least twice a second
        CHECK(ui.app().describe() != before);
    }
}

TEST_CASE("the Bezier description: degree, ends, hull, and the point at t by the Bernstein form") {
    UiHarness ui("bezier");
    const auto s = ui.state();
    const double t = s["t"];
    glm::dvec2 p(0.0);
    const double b[4] = {std::pow(1 - t, 3), 3 * std::pow(1 - t, 2) * t, 3 * (1 - t) * t * t, t * t * t};
    for (std::size_t i = 0; i < 4; ++i) p += b[i] * point(s, i);
    const auto spoken = [](double v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.2f", std::abs(v));
        return (v < 0 ? std::string("\u2212") : std::string()) + buf;
    };
    const std::string text = ui.app().describe();
    INFO(text);
    CHECK(text.find("4 control points, from P0") != std::string::npos);
    CHECK(text.find("Cubic Bezier curve: it leaves P0 towards P1 and arrives at P3 from P2.") != std::string::npos);
    CHECK(text.find("convex hull of its control points, a polygon with 4 corners") != std::string::npos);
    CHECK(text.find("At t = 0.40 the point is (" + spoken(p.x) + ", " + spoken(p.y) + ").") != std::string::npos);
}

TEST_CASE("keyboard in a 3D scene: the arrows move the point along the ground axes nearest the view, Page Up along z") {
    // The first point of each scene in the state's coordinates, and the
    // control that turns the view about z.
    const auto first = [](UiHarness& ui, const std::string& id) {
        const state::Json s = ui.state();
        const state::Json& p = id == "surface" ? s["net"][0][0] : s["points"][0];
        return glm::dvec3(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    };
    for (const std::string id : {"camera-path", "surface"}) {
        INFO(id);
        UiHarness ui(id);
        const std::string yaw = id == "surface" ? "yaw" : "view_yaw";
        // The eye at yaw -60 looks along (-cos 60°, sin 60°): ahead is nearest +y, right nearest +x.
        REQUIRE(ui.app().set_control(yaw, -60).ok());
        ui.type("]");
        const glm::dvec3 p0 = first(ui, id);
        ui.key(ImGuiKey_RightArrow);
        CHECK(near(first(ui, id) - p0, {0.1, 0, 0}));
        ui.app().take_announcement();
        ui.key(ImGuiKey_UpArrow);
        const glm::dvec3 p1 = first(ui, id);
        CHECK(near(p1 - p0, {0.1, 0.1, 0}));
        // Said in the scene's coordinates, as the state has them.
        CHECK(ui.app().take_announcement().rfind(" moved to " + ui::spoken_point(p1) + ".") != std::string::npos);
        ui.key(ImGuiKey_PageUp);
        CHECK(near(first(ui, id) - p1, {0, 0, 0.1}));
        ui.key(ImGuiKey_PageDown, true);  // Shift: a tenth
        CHECK(near(first(ui, id) - p1, {0, 0, 0.09}));
        // From yaw 30 the eye looks along (-cos 30°, -sin 30°): ahead is -x, right +y.
        REQUIRE(ui.app().set_control(yaw, 30).ok());
        const glm::dvec3 p2 = first(ui, id);
        ui.key(ImGuiKey_RightArrow);
        CHECK(near(first(ui, id) - p2, {0, 0.1, 0}));
        ui.key(ImGuiKey_UpArrow, true);
        CHECK(near(first(ui, id) - p2, {-0.01, 0.1, 0}));
        for (int k = 0; k < 8; ++k) ui.ctrl_key(ImGuiKey_Z);
        CHECK(first(ui, id) == p0);
    }
}
