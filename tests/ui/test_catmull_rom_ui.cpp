// The Catmull-Rom / cardinal demo through the real ImGui layer: editing,
// overlays, options in the state, the uniform loop against centripetal
// spacing, degenerate input, presets and the continuity of the joints.
#include <doctest/doctest.h>

#include "state/curve_scene.hpp"
#include "ui/demo.hpp"
#include "ui/demos/interpolating_spline.hpp"
#include "ui_harness.hpp"

using namespace splinelab::test;
using Json = splinelab::state::Json;

namespace {

Json doc(Json fields) { return scene_doc("catmull-rom", std::move(fields)); }

const Json kTight = {{0, 0}, {1, 1}, {1.1, 1}, {2, 0}};

}  // namespace

TEST_CASE("catmull-rom: default scene is Catmull-Rom (s = 1/2), uniform, reflected ends, open") {
    UiHarness ui("catmull-rom");
    const Json s = ui.state();
    CHECK(s["demo"] == "catmull-rom");
    CHECK(s["tension"] == 0.5);
    CHECK(s["alpha"] == 0.0);
    CHECK(s["end"] == "reflect");
    CHECK(s["tangent_rule"] == "chord-difference");
    CHECK(s["closed"] == false);
    CHECK(s["points"].size() == 6);
    CHECK(ui.handles().size() == 6);
}

TEST_CASE("catmull-rom: drag moves one point; double-click adds, right-click deletes") {
    UiHarness ui("catmull-rom");
    const Json before = ui.state();
    auto h = ui.handles();
    ui.drag(h[2], h[2] + glm::dvec2(0, -50));
    Json s = ui.state();
    CHECK(point(s, 2).y > point(before, 2).y + 0.1);  // up on screen is up in the world
    for (std::size_t i : {0u, 1u, 3u, 4u, 5u}) CHECK(point(s, i) == point(before, i));

    ui.double_click(ui.empty_canvas_point());
    CHECK(ui.state()["points"].size() == 7);
    h = ui.handles();
    ui.click(h[0], 1);
    s = ui.state();
    CHECK(s["points"].size() == 6);
    CHECK(point(s, 0) == point(before, 1));  // the old P1 is the new P0
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["points"].size() == 7);
}

TEST_CASE("catmull-rom: overlay shortcuts switch the overlays in the state") {
    UiHarness ui("catmull-rom");
    Json o = ui.state()["overlays"];
    CHECK(o["polygon"] == true);
    CHECK(o["tangents"] == true);
    CHECK(o["phantoms"] == true);
    CHECK(o["bezier"] == false);
    CHECK(o["loops"] == true);
    ui.type("tezpl");
    o = ui.state()["overlays"];
    CHECK(o["tangents"] == false);
    CHECK(o["phantoms"] == false);
    CHECK(o["bezier"] == true);
    CHECK(o["polygon"] == false);
    CHECK(o["loops"] == false);
}

TEST_CASE("catmull-rom: the Bezier overlay draws the two inner control points of every segment") {
    UiHarness ui("catmull-rom");
    ui.type("tep");  // leave only the curve, the points and (next) the Bezier points
    const std::size_t without = count_of(ui.export_svg(), "<circle");
    CHECK(without == 6);  // the six data points
    ui.type("z");
    // Reflected ends: six points, five segments, two inner Bezier points each.
    CHECK(count_of(ui.export_svg(), "<circle") == 6 + 2 * 5);
}

TEST_CASE("catmull-rom: phantom points are drawn for reflect and duplicate, not for tangent guides") {
    UiHarness ui("catmull-rom");
    ui.type("t");  // tangents off, so only points and phantoms are circles
    std::string svg = ui.export_svg();
    CHECK(count_of(svg, "<circle") == 6 + 2);
    CHECK(svg.find("P₋₁") != std::string::npos);
    Json s = ui.state();
    s["end"] = "duplicate";
    REQUIRE(ui.set_state(s) == "");
    svg = ui.export_svg();
    CHECK(count_of(svg, "<circle") == 6 + 2);
    CHECK(svg.find("P₋₁ = P0") != std::string::npos);
    s["end"] = "tangent-guides";
    REQUIRE(ui.set_state(s) == "");
    svg = ui.export_svg();
    CHECK(count_of(svg, "<circle") == 6);
    CHECK(svg.find("P₋₁") == std::string::npos);
}

TEST_CASE("catmull-rom: uniform spacing ties a loop into the short segment; centripetal does not") {
    UiHarness ui("catmull-rom", {1280, 800},
                 doc({{"points", kTight}, {"alpha", 0.0}, {"tangent_rule", "barry-goldman"}}).dump());
    CHECK(count_of(ui.export_svg(), ">loop<") == 1);
    for (double alpha : {0.5, 1.0}) {
        for (const char* rule : {"barry-goldman", "chord-difference"}) {
            CAPTURE(alpha);
            CAPTURE(rule);
            REQUIRE(ui.set_state(doc({{"points", kTight}, {"alpha", alpha}, {"tangent_rule", rule}})) == "");
            CHECK(count_of(ui.export_svg(), ">loop<") == 0);
        }
    }
    // The loop marks are an overlay.
    REQUIRE(ui.set_state(doc({{"points", kTight}, {"alpha", 0.0}})) == "");
    ui.type("l");
    CHECK(count_of(ui.export_svg(), ">loop<") == 0);
}

TEST_CASE("catmull-rom: tension, alpha, tangent rule and closed round-trip through the state") {
    UiHarness ui("catmull-rom");
    Json s = ui.state();
    s["tension"] = 0.2;
    s["alpha"] = 0.3;
    s["tangent_rule"] = "barry-goldman";
    s["closed"] = true;
    REQUIRE(ui.set_state(s) == "");
    const Json back = ui.state();
    CHECK(back["tension"] == 0.2);
    CHECK(back["alpha"] == 0.3);
    CHECK(back["tangent_rule"] == "barry-goldman");
    CHECK(back["closed"] == true);
    CHECK(ui.set_state(doc({{"points", kTight}, {"alpha", 2.0}})).find("alpha") != std::string::npos);
    CHECK(ui.set_state(doc({{"points", kTight}, {"end", "mirror"}})).find("\"end\" must be one of") == 0);
    CHECK(ui.set_state(doc({{"points", kTight}, {"tensoin", 1}})) == "unknown field \"tensoin\"");
    CHECK(ui.state() == back);
}

TEST_CASE("catmull-rom: degenerate input shows a notice and keeps running") {
    // Tangent guides need four points; closed needs three; coincident points
    // with alpha > 0 give a zero knot interval.
    for (const Json& fields :
         {Json{{"points", {{0, 0}, {1, 1}, {2, 0}}}, {"end", "tangent-guides"}},
          Json{{"points", {{0, 0}, {1, 1}}}, {"closed", true}},
          Json{{"points", {{0, 0}, {1, 1}, {1, 1}, {2, 0}}}, {"alpha", 0.5}}}) {
        CAPTURE(fields.dump());
        UiHarness ui("catmull-rom", {1280, 800}, doc(fields).dump());
        CHECK(ui.state()["points"] == fields["points"]);
        const std::string svg = ui.export_svg();
        CHECK(svg.find("<polyline") != std::string::npos);  // the dashed polygon is still drawn
        auto h = ui.handles();
        ui.drag(h[0], h[0] + glm::dvec2(20, 20));
        ui.frames(2);
        CHECK(point(ui.state(), 0) != glm::dvec2(0, 0));
        auto demo = make_demo("catmull-rom");
        REQUIRE(load(*demo, fields) == "");
        CHECK(!demo->inspected_curve().has_value());
    }
}

TEST_CASE("catmull-rom: every preset loads, and the joints are C1 but not C2") {
    auto demo = make_demo("catmull-rom");
    const auto presets = demo_info("catmull-rom").presets;
    CHECK(presets.size() >= 5);
    UiHarness ui("catmull-rom");
    for (const auto& p : presets) {
        CAPTURE(p.name);
        CHECK(ui.set_state(doc(p.fields)) == "");
        CHECK(load(*demo, p.fields) == "");
        const auto curve = demo->inspected_curve();
        REQUIRE(curve.has_value());
        bool any_c2_break = false;
        for (const auto& j : curve->joints()) {
            CHECK(j.continuity.c1);
            any_c2_break = any_c2_break || !j.continuity.c2;
        }
        CHECK(any_c2_break);
    }
}

TEST_CASE("catmull-rom: centripetal spacing needs the Barry-Goldman tangent for its no-loop guarantee") {
    auto demo = make_demo("catmull-rom");
    Json fields;
    for (const auto& p : demo_info("catmull-rom").presets)
        if (p.name.find("still loops") != std::string::npos) fields = p.fields;
    REQUIRE(fields.is_object());
    CHECK(fields["alpha"] == 0.5);
    CHECK(fields["tangent_rule"] == "chord-difference");
    UiHarness ui("catmull-rom", {1280, 800}, doc(fields).dump());
    CHECK(count_of(ui.export_svg(), ">loop<") == 1);
    fields["tangent_rule"] = "barry-goldman";
    REQUIRE(ui.set_state(doc(fields)) == "");
    CHECK(count_of(ui.export_svg(), ">loop<") == 0);
    fields["alpha"] = 0.0;  // uniform spacing happens not to loop here either
    REQUIRE(ui.set_state(doc(fields)) == "");
    CHECK(count_of(ui.export_svg(), ">loop<") == 0);
}

TEST_CASE("catmull-rom: declared controls and their keys edit the scene; the ends are off while closed") {
    UiHarness ui("catmull-rom");
    ui.type("k");  // knot spacing: uniform -> centripetal
    CHECK(ui.state()["alpha"] == 0.5);
    ui.type("r");  // tangent rule: chord difference -> Barry-Goldman
    CHECK(ui.state()["tangent_rule"] == "barry-goldman");
    ui.type("n");  // ends: reflect -> tangent guides (the menu wraps)
    CHECK(ui.state()["end"] == "tangent-guides");
    REQUIRE(ui.app().set_control("tension", 1.2).ok());
    CHECK(ui.state()["tension"] == doctest::Approx(1.2));
    REQUIRE(ui.app().set_control("catmull-rom", 1).ok());
    CHECK(ui.state()["tension"] == 0.5);
    REQUIRE(ui.app().set_control("alpha", 0.3).ok());
    CHECK(ui.state()["alpha"] == doctest::Approx(0.3));
    ui.type("o");
    CHECK(ui.state()["closed"] == true);
    CHECK(ui.app().set_control("end", 1).code() == splinelab::ErrorCode::invalid);  // greyed out while closed
    ui.type("n");
    CHECK(ui.state()["end"] == "tangent-guides");
}

TEST_CASE("catmull-rom: coincident points fail with the coincident code, through the state layer too") {
    const Json fields = {{"points", {{0, 0}, {1, 1}, {1, 1}, {2, 0}}}, {"alpha", 0.5}};
    auto scene = splinelab::state::parse_curve_scene<glm::dvec2>({"catmull-rom", fields});
    REQUIRE(scene);
    const auto built = splinelab::state::build_curve<glm::dvec2>(scene.value());
    REQUIRE_FALSE(built);
    CHECK(built.code() == splinelab::ErrorCode::coincident_points);
    // The notice is chosen by the code, not by the words of the message.
    const auto e = splinelab::make_error(splinelab::ErrorCode::coincident_points, "unrelated words");
    CHECK(splinelab::ui::no_curve_notice(e, "coincident!", "curve") == "coincident!");
    CHECK(splinelab::ui::no_curve_notice(splinelab::make_error("points coincide"), "coincident!", "curve") ==
          "This configuration has no curve: points coincide.");
}
