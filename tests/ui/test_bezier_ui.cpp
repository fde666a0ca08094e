// The Bezier demo driven through the real ImGui layer: drag, add, delete,
// overlay shortcuts, undo/redo, stacked-point cycling, bad state, SVG export.
#include <doctest/doctest.h>

#include "ui_harness.hpp"

using splinelab::test::UiHarness;
using Json = splinelab::state::Json;

namespace {
glm::dvec2 point(const Json& s, std::size_t i) { return {s["points"][i][0].get<double>(), s["points"][i][1].get<double>()}; }
}  // namespace

TEST_CASE("bezier: drag moves exactly the grabbed point, in world units (y up)") {
    UiHarness ui("bezier");
    const Json before = ui.state();
    const auto h = ui.handles();
    REQUIRE(h.size() == 4);
    ui.drag(h[1], h[1] + glm::dvec2(60, 40));
    const Json after = ui.state();
    const glm::dvec2 d = point(after, 1) - point(before, 1);
    CHECK(d.x > 0.05);
    CHECK(d.y < -0.05);  // screen down is world down
    CHECK(std::abs(d.x / d.y + 1.5) < 1e-6);  // the same 60:40 ratio, mirrored
    for (std::size_t i : {0u, 2u, 3u}) CHECK(point(after, i) == point(before, i));
    CHECK(glm::length(ui.handles()[1] - (h[1] + glm::dvec2(60, 40))) < 0.5);
}

TEST_CASE("bezier: double-click adds a point, right-click deletes one, and both undo") {
    UiHarness ui("bezier");
    ui.double_click(ui.empty_canvas_point());
    CHECK(ui.state()["points"].size() == 5);
    const auto h = ui.handles();
    ui.click(h[2], 1);
    CHECK(ui.state()["points"].size() == 4);
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["points"].size() == 5);
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["points"].size() == 4);
    ui.ctrl_key(ImGuiKey_Z, true);  // redo
    CHECK(ui.state()["points"].size() == 5);
}

TEST_CASE("bezier: overlay shortcuts toggle the state's overlays, and a drag is one undo step") {
    UiHarness ui("bezier");
    CHECK(ui.state()["overlays"]["hull"] == true);
    ui.type("h");
    CHECK(ui.state()["overlays"]["hull"] == false);
    const Json before_drag = ui.state();
    const auto h = ui.handles();
    ui.drag(h[0], h[0] + glm::dvec2(30, 0), 10);
    CHECK(point(ui.state(), 0) != point(before_drag, 0));
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state() == before_drag);
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["overlays"]["hull"] == true);
}

TEST_CASE("bezier: clicking again on stacked points cycles to the one underneath") {
    UiHarness ui("bezier", {1280, 800},
                 R"({"version":1,"demo":"bezier","points":[[0,0],[1,1],[1,1],[2,0]]})");
    const auto h = ui.handles();
    REQUIRE(glm::length(h[1] - h[2]) < 1e-9);
    ui.click(h[1]);          // takes the nearest (the first of the two)
    ui.drag(h[1], h[1] + glm::dvec2(0, -50));  // clicking the same spot again takes the other one
    const Json s = ui.state();
    const bool one_moved = (point(s, 1) == glm::dvec2(1, 1)) != (point(s, 2) == glm::dvec2(1, 1));
    CHECK(one_moved);
    CHECK(point(s, 2) != glm::dvec2(1, 1));  // the second click went to the point underneath
}

TEST_CASE("bezier: a bad state is refused with a message and changes nothing") {
    UiHarness ui("bezier");
    const Json before = ui.state();
    CHECK(ui.set_state(Json{{"version", 1}, {"demo", "bezier"}, {"points", Json::array()}}) ==
          "need at least 1 control points, got 0");
    CHECK(ui.set_state(Json{{"version", 1}, {"demo", "bezier"}, {"points", {{0, 0}}}, {"tension", 1}}) ==
          "unknown field \"tension\"");
    CHECK(ui.set_state(Json{{"version", 2}, {"demo", "bezier"}}).find("unsupported state version 2") == 0);
    CHECK(ui.set_state(Json{{"version", 1}, {"demo", "bezier"}, {"points", {{0, 0}}}, {"overlays", {{"hull", 3}}}}) ==
          "overlay \"hull\" must be true or false");
    CHECK(ui.state() == before);
}

TEST_CASE("bezier: exporting SVG records the figure that is drawn") {
    UiHarness ui("bezier");
    ui.app().take_requests();
    ui.app().export_svg();
    ui.frames(1);
    const auto requests = ui.app().take_requests();
    REQUIRE(requests.files.size() == 1);
    const auto& svg = requests.files[0];
    CHECK(svg.filename == "splinelab-bezier.svg");
    CHECK(svg.bytes.find("<svg xmlns=\"http://www.w3.org/2000/svg\"") != std::string::npos);
    const auto count = [&](const std::string& what) {
        std::size_t n = 0;
        for (auto at = svg.bytes.find(what); at != std::string::npos; at = svg.bytes.find(what, at + 1)) ++n;
        return n;
    };
    // 4 control points + the de Casteljau points of a cubic (3 + 2 + 1) + p(t).
    CHECK(count("<circle") == 4 + 6 + 1);
    CHECK(count("<text") >= 5);  // P0..P3 and p(t)
    CHECK(count("<polyline") >= 4);  // curve, dashed polygon, two construction levels
    // Turning the construction off removes its points from the next figure.
    ui.type("c");
    ui.app().export_svg();
    ui.frames(1);
    const auto again = ui.app().take_requests();
    REQUIRE(again.files.size() == 1);
    std::size_t circles = 0;
    for (auto at = again.files[0].bytes.find("<circle"); at != std::string::npos;
         at = again.files[0].bytes.find("<circle", at + 1))
        ++circles;
    CHECK(circles == 4 + 1);
}
