// The Hermite demo driven through the real ImGui layer: points and tangent
// handles, add and delete (with tangents), overlay shortcuts, the C1 joints
// the continuity inspector sees, degenerate scenes and the presets.
#include <cmath>

#include <doctest/doctest.h>

#include "state/scene_document.hpp"
#include "ui/demo.hpp"
#include "ui_harness.hpp"

using namespace splinelab::test;
using Json = splinelab::state::Json;

namespace {

glm::dvec2 tangent(const Json& s, std::size_t i) { return vec2(s["tangents"][i]); }

Json doc(Json fields) { return scene_doc("hermite", std::move(fields)); }

// Screen pixels per world unit, from two handles a known world distance apart.
double pixels_per_unit(UiHarness& ui) {
    const Json s = ui.state();
    const auto h = ui.handles();
    return glm::length(h[1] - h[0]) / glm::length(point(s, 1) - point(s, 0));
}

}  // namespace

TEST_CASE("hermite: the handles are the points, then the tangent handles at p + m/3") {
    UiHarness ui("hermite");
    const Json s = ui.state();
    REQUIRE(s["points"].size() == 3);
    REQUIRE(s["tangents"].size() == 3);
    const auto h = ui.handles();
    REQUIRE(h.size() == 6);
    const double ppu = pixels_per_unit(ui);
    for (std::size_t i = 0; i < 3; ++i) {
        const glm::dvec2 m = tangent(s, i) / 3.0;
        CHECK(h[3 + i].x - h[i].x == doctest::Approx(m.x * ppu).epsilon(1e-6));
        CHECK(h[3 + i].y - h[i].y == doctest::Approx(-m.y * ppu).epsilon(1e-6));  // y up
    }
}

TEST_CASE("hermite: dragging a tangent handle changes only that tangent, by 3x the handle's move") {
    UiHarness ui("hermite");
    const Json before = ui.state();
    const double ppu = pixels_per_unit(ui);
    const auto h = ui.handles();
    ui.drag(h[4], h[4] + glm::dvec2(30, 0));
    const Json s = ui.state();
    CHECK(tangent(s, 1).x == doctest::Approx(tangent(before, 1).x + 3.0 * 30.0 / ppu));
    CHECK(tangent(s, 1).y == doctest::Approx(tangent(before, 1).y));
    CHECK(s["points"] == before["points"]);
    for (std::size_t i : {0u, 2u}) CHECK(tangent(s, i) == tangent(before, i));

    // Dragging a point carries its handle along and keeps the tangent.
    ui.drag(h[0], h[0] + glm::dvec2(0, 40));
    const Json t = ui.state();
    CHECK(point(t, 0).y < point(s, 0).y - 0.05);
    CHECK(t["tangents"] == s["tangents"]);
    CHECK(glm::length(ui.handles()[3] - (h[3] + glm::dvec2(0, 40))) < 0.5);
}

TEST_CASE("hermite: double-click adds a point with a tangent; right-click deletes a point with its tangent") {
    UiHarness ui("hermite");
    const Json original = ui.state();
    ui.double_click(ui.empty_canvas_point());
    Json s = ui.state();
    REQUIRE(s["points"].size() == 4);
    REQUIRE(s["tangents"].size() == 4);
    CHECK(ui.handles().size() == 8);
    // The new point's tangent comes from its neighbours (one-sided at an end).
    std::size_t added = 4;
    for (std::size_t i = 0; i < 4; ++i) {
        bool known = false;
        for (std::size_t k = 0; k < 3; ++k) known = known || point(s, i) == point(original, k);
        if (!known) added = i;
    }
    REQUIRE(added < 4);
    const std::size_t a = added > 0 ? added - 1 : added, b = added + 1 < 4 ? added + 1 : added;
    const glm::dvec2 expected = (point(s, b) - point(s, a)) / double(b - a);
    CHECK(glm::length(tangent(s, added) - expected) < 1e-9);

    const Json before = ui.state();
    const auto h = ui.handles();
    ui.click(h[1], 1);
    s = ui.state();
    REQUIRE(s["points"].size() == 3);
    CHECK(s["tangents"].size() == 3);
    CHECK(point(s, 1) == point(before, 2));
    CHECK(tangent(s, 1) == tangent(before, 2));
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["points"].size() == 4);
}

TEST_CASE("hermite: right-clicking a tangent handle takes the tangent from the neighbours") {
    UiHarness ui("hermite", {1280, 800},
                 R"({"version":1,"demo":"hermite","points":[[-2,0],[0,1],[2,0]],"tangents":[[1,0],[0,-3],[1,0]]})");
    const auto h = ui.handles();
    ui.click(h[4], 1);
    const Json s = ui.state();
    CHECK(s["points"].size() == 3);
    CHECK(tangent(s, 1) == glm::dvec2(2.0, 0.0));  // (P2 - P0) / 2
    CHECK(tangent(s, 0) == glm::dvec2(1.0, 0.0));
}

TEST_CASE("hermite: overlay shortcuts toggle the overlays; hidden tangents are not draggable") {
    UiHarness ui("hermite");
    Json o = ui.state()["overlays"];
    CHECK(o["tangents"] == true);
    CHECK(o["point"] == true);
    CHECK(o["segments"] == false);
    CHECK(o["bezier"] == false);
    ui.type("a");
    CHECK(ui.state()["overlays"]["tangents"] == false);
    CHECK(ui.handles().size() == 3);
    ui.type("tsc");
    o = ui.state()["overlays"];
    CHECK(o["point"] == false);
    CHECK(o["segments"] == true);
    CHECK(o["bezier"] == true);
    // The Bezier control points: two inner points per segment, and nothing else
    // besides the three knots (p(t) and the tangent handles are off).
    CHECK(count_of(ui.export_svg(), "<circle") == 3 + 2 * 2);
}

TEST_CASE("hermite: the inspected curve has C1 joints, even with a zero tangent") {
    const auto demo = make_demo("hermite");
    REQUIRE(load(*demo, Json{{"points", {{-3, 0}, {0, 2}, {3, 0}, {4, 1}}},
                                  {"tangents", {{2, 3}, {0, 0}, {2, -3}, {1, 1}}}}) == "");
    const auto curve = demo->inspected_curve();
    REQUIRE(curve);
    const auto joints = curve->joints();
    REQUIRE(joints.size() == 2);
    for (const auto& j : joints) {
        CHECK(j.continuity.c0);
        CHECK(j.continuity.c1);
    }
    CHECK(curve->position(1.0) == glm::dvec2(0, 2));
    // One segment has no joints to inspect.
    REQUIRE(load(*demo, Json{{"points", {{0, 0}, {1, 0}}}, {"tangents", {{1, 0}, {1, 0}}}}) == "");
    CHECK_FALSE(demo->inspected_curve());
}

TEST_CASE("hermite: degenerate scenes keep running, bad states are refused") {
    UiHarness ui("hermite");
    for (int k = 0; k < 4; ++k) ui.click(ui.handles()[0], 1);
    Json s = ui.state();
    CHECK(s["points"].size() == 1);
    CHECK(s["tangents"].size() == 1);
    ui.frames(2);
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["points"].size() == 2);
    // Coincident points and zero tangents: a curve of one point, drawn finitely.
    REQUIRE(ui.set_state(doc({{"points", {{1, 1}, {1, 1}}}, {"tangents", {{0, 0}, {0, 0}}}})) == "");
    ui.frames(2);

    const Json before = ui.state();
    CHECK(ui.set_state(doc({{"points", {{0, 0}, {1, 0}}}, {"tangents", {{1, 0}}}})).find("\"tangents\"") == 0);
    CHECK(ui.set_state(doc({{"points", {{0, 0}, {1, 0}}}, {"tangents", {{1, 0}, {1, 0}}}, {"params", {1, 0}}}))
              .find("parameters must be strictly increasing") == 0);
    CHECK(ui.set_state(doc({{"points", Json::array()}, {"tangents", Json::array()}})).find("\"points\"") == 0);
    CHECK(ui.state() == before);
    // A parameter past the curve's end loads at the end, with a notice.
    REQUIRE(ui.set_state(doc({{"points", {{0, 0}, {1, 0}}}, {"tangents", {{1, 0}, {1, 0}}}, {"t", 2}})) == "");
    CHECK(ui.state()["t"] == 1.0);
    CHECK(ui.app().visible_notice().find("t = 2.00 lies outside") == 0);
}

TEST_CASE("hermite: explicit parameters survive adding and deleting points") {
    UiHarness ui("hermite", {1280, 800},
                 R"({"version":1,"demo":"hermite","points":[[-2,0],[0,1],[2,0]],"tangents":[[1,0],[1,0],[1,0]],)"
                 R"("params":[0,2,3]})");
    ui.double_click(ui.empty_canvas_point());
    const Json s = ui.state();
    REQUIRE(s["params"].size() == 4);
    for (std::size_t i = 1; i < 4; ++i) CHECK(s["params"][i].get<double>() > s["params"][i - 1].get<double>());
    ui.click(ui.handles()[0], 1);
    CHECK(ui.state()["params"].size() == 3);
}

TEST_CASE("hermite: every preset loads") {
    UiHarness ui("hermite");
    const auto demo = make_demo("hermite");
    const auto presets = demo_info("hermite").presets;
    CHECK(presets.size() >= 4);
    for (const auto& p : presets) {
        INFO(p.name);
        CHECK(ui.set_state(splinelab::state::make_scene_document("hermite", p.fields)) == "");
        CHECK(ui.state()["tangents"].size() == ui.state()["points"].size());
    }
}
