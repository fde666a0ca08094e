// The NURBS demo driven through the real ImGui layer: the exact circle and
// its measured error, Shift+drag weights, add and delete keeping weights and
// knots in step, overlays, bad and degenerate states, presets.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>

#include "state/scene_document.hpp"
#include "ui/demo.hpp"
#include "cell_number.hpp"
#include "ui_harness.hpp"

using namespace splinelab::test;
using Json = splinelab::state::Json;

namespace {

Json doc(Json fields) { return scene_doc("nurbs", std::move(fields)); }

// The number the canvas prints after "max radial error ".
double drawn_error(const std::string& svg) {
    const std::string key = "max radial error ";
    const auto at = svg.find(key);
    if (at == std::string::npos) return -1.0;
    return splinelab::test::cell_number(svg.substr(at + key.size(), 16));
}

}  // namespace

TEST_CASE("nurbs: the default 9-point circle is exact to rounding error") {
    UiHarness ui("nurbs");
    const Json s = ui.state();
    REQUIRE(s["points"].size() == 9);
    REQUIRE(s["weights"].size() == 9);
    CHECK(s["degree"] == 2);
    CHECK(std::abs(s["weights"][1].get<double>() - std::sqrt(0.5)) < 1e-12);
    CHECK(s["weights"][2] == 1.0);
    CHECK(s["reference"]["axis_u"][0] == 2.0);
    const double e = drawn_error(ui.export_svg());
    CHECK(e >= 0.0);
    CHECK(e < 1e-12);
}

TEST_CASE("nurbs: moving a point of the circle makes the error visible") {
    UiHarness ui("nurbs");
    const auto h = ui.handles();
    ui.drag(h[1], h[1] + glm::dvec2(40, -40));
    CHECK(drawn_error(ui.export_svg()) > 1e-3);
}

TEST_CASE("nurbs: Shift+drag changes the weight, not the position") {
    UiHarness ui("nurbs");
    const Json before = ui.state();
    const auto h = ui.handles();
    ImGui::GetIO().KeyShift = true;
    ui.drag(h[1], h[1] + glm::dvec2(0, -60));  // up: heavier
    ImGui::GetIO().KeyShift = false;
    ui.frames(1);
    const Json after = ui.state();
    CHECK(point(after, 1) == point(before, 1));
    CHECK(after["weights"][1].get<double>() > before["weights"][1].get<double>() * 1.3);
    for (std::size_t i : {0u, 2u, 3u}) CHECK(after["weights"][i] == before["weights"][i]);
    // Down: lighter.
    ImGui::GetIO().KeyShift = true;
    ui.drag(h[3], h[3] + glm::dvec2(0, 60));
    ImGui::GetIO().KeyShift = false;
    ui.frames(1);
    CHECK(ui.state()["weights"][3].get<double>() < before["weights"][3].get<double>() * 0.7);
    // A plain drag moves the point and keeps the weight.
    ui.drag(h[5], h[5] + glm::dvec2(30, 0));
    CHECK(point(ui.state(), 5).x > point(before, 5).x);
    CHECK(ui.state()["weights"][5] == before["weights"][5]);
}

TEST_CASE("nurbs: add and delete keep one weight per point and valid knots") {
    UiHarness ui("nurbs");
    ui.double_click(ui.empty_canvas_point());
    Json s = ui.state();
    REQUIRE(s["points"].size() == 10);
    CHECK(s["weights"].size() == 10);
    REQUIRE(s["knots"].is_array());
    CHECK(s["knots"].size() == 10 + 2 + 1);
    ui.click(ui.handles()[4], 1);
    ui.click(ui.handles()[4], 1);
    s = ui.state();
    CHECK(s["points"].size() == 8);
    CHECK(s["weights"].size() == 8);
    CHECK(s["knots"].size() == 8 + 2 + 1);
    CHECK(ui.set_state(s) == "");  // what undo does
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["weights"].size() == 9);
}

TEST_CASE("nurbs: overlay shortcuts toggle the state's overlays") {
    UiHarness ui("nurbs");
    CHECK(ui.state()["overlays"]["reference"] == true);
    ui.type("r");
    CHECK(ui.state()["overlays"]["reference"] == false);
    CHECK(drawn_error(ui.export_svg()) < 0);  // no comparison drawn
    ui.type("u");
    CHECK(ui.state()["overlays"]["unweighted"] == true);
    ui.type("w");
    CHECK(ui.state()["overlays"]["weights"] == false);
    CHECK(ui.export_svg().find("w=") == std::string::npos);
}

TEST_CASE("nurbs: bad states are refused with the field named, degenerate ones keep running") {
    UiHarness ui("nurbs");
    const Json before = ui.state();
    const Json pts = {{0, 0}, {1, 1}, {2, 0}};
    CHECK(ui.set_state(doc({{"points", pts}, {"weights", {1, 0, 1}}})).find("\"weights\"[1]") == 0);
    CHECK(ui.set_state(doc({{"points", pts}, {"weights", {1, 1}}})).find("\"weights\" must have one entry per point") ==
          0);
    CHECK(ui.set_state(doc({{"points", pts}, {"closed", true}})).find("\"closed\"") == 0);
    CHECK(ui.set_state(doc({{"points", pts}, {"reference", {{"center", {0, 0}}, {"axis_u", {1, 0}}, {"axis_v", {2, 0}}}}}))
              .find("\"reference\" axes") == 0);
    CHECK(ui.set_state(doc({{"points", pts}, {"reference", {{"center", {0, 0}}, {"axis_u", {1, 0}}}}}))
              .find("missing field \"reference\".\"axis_v\"") == 0);
    CHECK(ui.state() == before);

    REQUIRE(ui.set_state(doc({{"points", {{0, 0}, {1, 1}}}, {"degree", 2}})) == "");
    ui.frames(3);
    const std::string svg = ui.export_svg();
    CHECK(svg.find("<circle") != std::string::npos);
    CHECK(svg.find("nan") == std::string::npos);
}

TEST_CASE("nurbs: weights above 100 load as the state reader accepts them; the weight control edits one") {
    UiHarness ui("nurbs");
    const Json pts = {{-2, 0}, {0, 2}, {2, 0}};
    REQUIRE(ui.set_state(doc({{"points", pts}, {"weights", {1, 250, 1}}, {"degree", 2}})) == "");
    ui.frames(2);
    CHECK(ui.state()["weights"][1] == 250.0);
    CHECK(ui.export_svg().find("nan") == std::string::npos);
    CHECK_FALSE(ui.app().set_control("weight", 2.0).ok());  // no point selected
    ui.click(ui.handles()[1]);
    REQUIRE(ui.app().set_control("weight", 0.5).ok());
    CHECK(ui.state()["weights"][1] == 0.5);
    CHECK(ui.set_state(ui.state()) == "");
}

TEST_CASE("nurbs: every preset loads; the conic presets are exact") {
    const auto presets = demo_info("nurbs").presets;
    CHECK(presets.size() >= 6);
    UiHarness ui("nurbs");
    int conics = 0;
    for (const auto& p : presets) {
        CAPTURE(p.name);
        REQUIRE(ui.app().set_state_json(splinelab::state::make_scene_document("nurbs", p.fields).dump()).error() == "");
        ui.frames(2);
        if (p.fields.contains("reference")) {
            ++conics;
            const double e = drawn_error(ui.export_svg());
            CHECK(e >= 0.0);
            CHECK(e < 1e-12);
        }
    }
    CHECK(conics == 4);
}
