// The subdivision demo driven through the real ImGui layer: editing the
// control polygon, stepping levels (keys and animation), scheme state,
// overlays, the edge/vertex colouring, the limit curve, and the refusals.
#include <doctest/doctest.h>

#include <string>

#include "ui_harness.hpp"

using namespace splinelab::test;
using Json = splinelab::state::Json;

namespace {

std::string doc(const std::string& fields) { return R"({"version":1,"demo":"subdivision",)" + fields + "}"; }

// Light theme: series 0 (edge points) and series 2 (vertex points).
const std::string kEdgeFill = "fill=\"#d55e00\"";
const std::string kVertexFill = "fill=\"#009e73\"";

}  // namespace

TEST_CASE("subdivision: the default scene is closed Chaikin at level 3 and round-trips") {
    UiHarness ui("subdivision");
    const Json s = ui.state();
    CHECK(s["scheme"] == "chaikin");
    CHECK(s["levels"] == 3);
    CHECK(s["closed"] == true);
    CHECK(s["points"].size() == 6);
    CHECK(ui.set_state(s) == "");
    CHECK(ui.state() == s);
}

TEST_CASE("subdivision: drag moves one control point; add and delete change the polygon") {
    UiHarness ui("subdivision");
    const Json before = ui.state();
    auto h = ui.handles();
    REQUIRE(h.size() == 6);
    ui.drag(h[2], h[2] + glm::dvec2(-40, 30));
    Json s = ui.state();
    CHECK(point(s, 2).x < point(before, 2).x - 0.05);
    CHECK(point(s, 2).y < point(before, 2).y - 0.05);
    for (std::size_t i : {0u, 1u, 3u, 4u, 5u}) CHECK(point(s, i) == point(before, i));

    ui.double_click(ui.empty_canvas_point());
    CHECK(ui.state()["points"].size() == 7);
    h = ui.handles();
    ui.click(h[0], 1);
    CHECK(ui.state()["points"].size() == 6);
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["points"].size() == 7);
}

TEST_CASE("subdivision: ',' and '.' step the level within 0..8, 's' steps through them over time") {
    UiHarness ui("subdivision");
    ui.type(".");
    CHECK(ui.state()["levels"] == 4);
    ui.type(",,,,,,");
    CHECK(ui.state()["levels"] == 0);
    ui.type("..........");
    CHECK(ui.state()["levels"] == 8);
    ui.type(",,,,,,,,");
    REQUIRE(ui.state()["levels"] == 0);
    ui.type("s");
    ui.frames(60);  // one second at 60 fps: one step of 0.9 s
    CHECK(ui.state()["levels"] == 1);
    ui.frames(54);
    CHECK(ui.state()["levels"] == 2);
    ui.type("s");  // stop
    ui.frames(120);
    CHECK(ui.state()["levels"] == 2);
}

TEST_CASE("subdivision: overlay shortcuts toggle the state's overlays") {
    UiHarness ui("subdivision");
    for (const char* key : {"polygon", "levels", "points", "limit", "legend"}) CHECK(ui.state()["overlays"][key] == true);
    ui.type("p");
    CHECK(ui.state()["overlays"]["polygon"] == false);
    ui.type("l");
    CHECK(ui.state()["overlays"]["levels"] == false);
    ui.type("e");
    CHECK(ui.state()["overlays"]["points"] == false);
    ui.type("c");
    CHECK(ui.state()["overlays"]["limit"] == false);
    ui.type("e");
    CHECK(ui.state()["overlays"]["points"] == true);
    ui.type("k");
    CHECK(ui.state()["overlays"]["legend"] == false);
}

TEST_CASE("subdivision: scheme, degree, tension and open/closed live in the state") {
    UiHarness ui("subdivision");
    CHECK(ui.set_state(Json::parse(doc(R"("points":[[0,0],[1,2],[3,2],[4,0]],"scheme":"four-point","tension":0.1,)"
                                       R"("levels":5,"closed":false)"))) == "");
    Json s = ui.state();
    CHECK(s["scheme"] == "four-point");
    CHECK(s["tension"] == doctest::Approx(0.1));
    CHECK(s["levels"] == 5);
    CHECK(s["closed"] == false);
    CHECK_FALSE(s.contains("degree"));
    CHECK(ui.set_state(Json::parse(doc(R"("points":[[0,0],[1,2],[3,2],[4,0],[5,1],[6,0]],)"
                                       R"("scheme":"lane-riesenfeld","degree":5,"levels":2)"))) == "");
    s = ui.state();
    CHECK(s["degree"] == 5);
    CHECK(s["closed"] == true);  // the parser's default
    CHECK_FALSE(s.contains("tension"));
}

TEST_CASE("subdivision: the newest level's edge and vertex points are coloured apart") {
    // Closed cubic B-spline rule on a square, level 1: 4 edge points, 4 vertex
    // points (+1 of each in the legend).
    UiHarness ui("subdivision", {1280, 800},
                 doc(R"("points":[[-2,-2],[-2,2],[2,2],[2,-2]],"scheme":"cubic-bspline","levels":1,"closed":true)"));
    std::string svg = ui.export_svg();
    CHECK(count_of(svg, kEdgeFill) == 4 + 1);
    CHECK(count_of(svg, kVertexFill) == 4 + 1);
    CHECK(svg.find(">edge point (new)<") != std::string::npos);
    CHECK(svg.find(">vertex point") != std::string::npos);
    CHECK(svg.find(">limit curve<") != std::string::npos);  // exact: a uniform cubic B-spline
    // Chaikin is dual: every new point is cut from an edge.
    ui.set_state(Json::parse(doc(R"("points":[[-2,-2],[-2,2],[2,2],[2,-2]],"scheme":"chaikin","levels":1)")));
    svg = ui.export_svg();
    CHECK(count_of(svg, kEdgeFill) == 8 + 1);
    CHECK(count_of(svg, kVertexFill) == 0 + 1);
    // Switching the points overlay off removes them.
    ui.type("e");
    svg = ui.export_svg();
    CHECK(count_of(svg, kEdgeFill) == 0);
}

TEST_CASE("subdivision: a limit without closed form says so and draws an approximation") {
    UiHarness ui("subdivision", {1280, 800},
                 doc(R"("points":[[-2,-2],[-2,2],[2,2],[2,-2]],"scheme":"four-point","levels":2)"));
    const std::string svg = ui.export_svg();
    CHECK(svg.find(">limit (approximated)<") != std::string::npos);
    CHECK(svg.find(">limit curve<") == std::string::npos);
}

TEST_CASE("subdivision: too few points and too many points give notices, not crashes") {
    UiHarness ui("subdivision");
    // A closed polygon needs 3 points: the state loads, the demo keeps running
    // and shows no levels (no legend).
    CHECK(ui.set_state(Json::parse(doc(R"("points":[[0,0],[1,1]],"closed":true)"))) == "");
    ui.frames(3);
    std::string svg = ui.export_svg();
    CHECK(svg.find(">level ") == std::string::npos);
    CHECK(count_of(svg, "<circle") == 2);  // just the control points
    // Open, the same two points are enough.
    ui.set_state(Json::parse(doc(R"("points":[[0,0],[1,1]],"closed":false,"levels":2)")));
    svg = ui.export_svg();
    CHECK(svg.find(">level 2<") != std::string::npos);

    // 1000 points at level 8 would need 1000 (2^9 - 1) points: the guard stops
    // at level 6 (127000 in all, under the 200000 drawn).
    Json big = Json::parse(doc(R"("scheme":"chaikin","levels":8,"closed":true)"));
    big["points"] = Json::array();
    for (int i = 0; i < 1000; ++i) big["points"].push_back({std::cos(i * 0.00628318), std::sin(i * 0.00628318)});
    CHECK(ui.set_state(big) == "");
    svg = ui.export_svg();
    CHECK(svg.find(">level 6<") != std::string::npos);
    CHECK(ui.state()["levels"] == 8);  // the request is kept; only the drawing is limited
}

TEST_CASE("subdivision: bad documents are refused and change nothing") {
    UiHarness ui("subdivision");
    const Json before = ui.state();
    CHECK(ui.set_state(Json::parse(doc(R"("points":[],"scheme":"chaikin")"))) == "\"points\" must hold at least 1 point");
    CHECK(ui.set_state(Json::parse(doc(R"("points":[[0,0]],"scheme":"loop")"))).find("\"scheme\" must be one of") == 0);
    CHECK(ui.set_state(Json::parse(doc(R"("points":[[0,0]],"levels":9)"))).find("levels") != std::string::npos);
    CHECK(ui.set_state(Json::parse(doc(R"("points":[[0,0]],"tension":0.2)"))).find("tension") != std::string::npos);
    CHECK(ui.set_state(Json::parse(doc(R"("points":[[0,0]],"degre":3)"))) == "unknown field \"degre\"");
    CHECK(ui.state() == before);
}

TEST_CASE("subdivision: every preset loads, through the App as the menu does") {
    UiHarness ui("subdivision");
    const auto presets = demo_info("subdivision").presets;
    REQUIRE(presets.size() >= 5);
    for (const auto& p : presets) {
        const Json d = scene_doc("subdivision", p.fields);
        CHECK_MESSAGE(ui.set_state(d) == "", p.name);
        ui.frames(2);
        const Json state = ui.state();
        for (auto it = p.fields.begin(); it != p.fields.end(); ++it) {
            const std::string key = it.key();
            CHECK_MESSAGE(state[key] == it.value(), p.name << ": " << key);
        }
    }
}

TEST_CASE("subdivision: declared controls: level buttons, scheme-dependent degree and tension, closed") {
    UiHarness ui("subdivision");
    REQUIRE(ui.app().set_control("level_deeper", 1).ok());
    CHECK(ui.state()["levels"] == 4);
    REQUIRE(ui.app().set_control("level_back", 1).ok());
    CHECK(ui.state()["levels"] == 3);
    // Degree belongs to Lane-Riesenfeld, tension to the four-point scheme.
    CHECK_FALSE(ui.app().set_control("degree", 4).ok());
    CHECK_FALSE(ui.app().set_control("tension", 0.1).ok());
    REQUIRE(ui.app().set_control("scheme", 3).ok());  // Lane-Riesenfeld starts at degree 3
    CHECK(ui.state()["scheme"] == "lane-riesenfeld");
    CHECK(ui.state()["degree"] == 3);
    REQUIRE(ui.app().set_control("degree", 5).ok());
    CHECK(ui.state()["degree"] == 5);
    REQUIRE(ui.app().set_control("scheme", 2).ok());
    CHECK_FALSE(ui.state().contains("degree"));
    REQUIRE(ui.app().set_control("tension", 0.1).ok());
    CHECK(ui.state()["tension"] == doctest::Approx(0.1));
    REQUIRE(ui.app().set_control("tension_classic", 1).ok());
    CHECK(ui.state()["tension"] == 0.0625);
    REQUIRE(ui.app().set_control("closed", 0).ok());
    CHECK(ui.state()["closed"] == false);
    // At the deepest level the deeper button is greyed out, and '.' does nothing.
    for (int i = 0; i < 10; ++i) ui.type(".");
    CHECK(ui.state()["levels"] == 8);
    CHECK_FALSE(ui.app().set_control("level_deeper", 1).ok());
}
