// The natural cubic demo, registered as "natural-cubic" and
// "natural-cubic-closed", through the real ImGui layer: editing, the clamped
// tangent handles, boundary and parameterisation in the state, the locality
// shading during a drag, degenerate input, presets and C2 joints.
#include <doctest/doctest.h>

#include "state/curve_scene.hpp"
#include "ui/demo.hpp"
#include "ui_harness.hpp"

using namespace splinelab::test;
using Json = splinelab::state::Json;

namespace {

const char* const kIds[] = {"natural-cubic", "natural-cubic-closed"};

}  // namespace

TEST_CASE("natural-cubic: the two ids start open/natural and closed") {
    UiHarness open("natural-cubic");
    CHECK(open.state()["boundary"] == "natural");
    CHECK(open.state()["parameterization"] == "uniform");
    CHECK(!open.state().contains("end_tangents"));
    UiHarness closed("natural-cubic-closed");
    CHECK(closed.state()["demo"] == "natural-cubic-closed");
    CHECK(closed.state()["boundary"] == "closed");
    // A closed document may leave "boundary" out; an open one may close.
    CHECK(closed.set_state(scene_doc("natural-cubic-closed", {{"points", {{0, 0}, {1, 0}, {0, 1}}}})) == "");
    CHECK(closed.state()["boundary"] == "closed");
    CHECK(open.set_state(scene_doc("natural-cubic", {{"points", {{0, 0}, {1, 0}, {0, 1}}}, {"boundary", "closed"}})) == "");
    CHECK(open.state()["boundary"] == "closed");
}

TEST_CASE("natural-cubic: drag, add and delete, for both ids") {
    for (const char* id : kIds) {
        CAPTURE(id);
        UiHarness ui(id);
        const Json before = ui.state();
        const std::size_t n = before["points"].size();
        auto h = ui.handles();
        REQUIRE(h.size() == n);
        ui.drag(h[1], h[1] + glm::dvec2(40, 0));
        Json s = ui.state();
        CHECK(point(s, 1).x > point(before, 1).x + 0.1);
        for (std::size_t i = 0; i < n; ++i)
            if (i != 1) CHECK(point(s, i) == point(before, i));
        ui.double_click(ui.empty_canvas_point());
        CHECK(ui.state()["points"].size() == n + 1);
        h = ui.handles();
        ui.click(h[3], 1);
        CHECK(ui.state()["points"].size() == n);
        ui.ctrl_key(ImGuiKey_Z);
        CHECK(ui.state()["points"].size() == n + 1);
    }
}

TEST_CASE("natural-cubic: a drag changes every segment (no local control), and the canvas says so") {
    for (const char* id : kIds) {
        CAPTURE(id);
        UiHarness ui(id);
        const auto h = ui.handles();
        const std::size_t n = ui.state()["points"].size();
        const std::size_t segments = std::string(id) == "natural-cubic" ? n - 1 : n;
        const std::string message = std::to_string(segments) + " of " + std::to_string(segments) + " segments changed";
        CHECK(ui.export_svg().find("segments changed") == std::string::npos);  // nothing before a drag
        ui.move_to(h[0]);
        ui.press(0);
        for (int k = 1; k <= 4; ++k) ui.move_to(h[0] + glm::dvec2(0, -10.0 * k));
        const std::string during = ui.export_svg();
        CHECK(during.find(message) != std::string::npos);
        ui.release(0);
        CHECK(ui.export_svg().find(message) != std::string::npos);  // the last drag's shading stays
        ui.type("l");  // the overlay hides it
        CHECK(ui.state()["overlays"]["locality"] == false);
        CHECK(ui.export_svg().find("segments changed") == std::string::npos);
        ui.type("l");
        CHECK(ui.export_svg().find(message) != std::string::npos);
        ui.ctrl_key(ImGuiKey_Z);  // any other edit (here: undo the drag) ends the locality view
        CHECK(ui.export_svg().find("segments changed") == std::string::npos);
    }
}

TEST_CASE("natural-cubic: clamped ends get two tangent handles that edit end_tangents") {
    UiHarness ui("natural-cubic", {1280, 800},
                 scene_doc("natural-cubic", {{"points", {{-3, 0}, {-1, 1}, {1, -1}, {3, 0}}},
                                       {"boundary", "clamped"},
                                       {"end_tangents", {{2, 0}, {0, 2}}}})
                     .dump());
    const auto h = ui.handles();
    REQUIRE(h.size() == 6);  // four points, two handles
    const Json before = ui.state();
    ui.drag(h[4], h[4] + glm::dvec2(0, -30));  // the start handle, upwards
    Json s = ui.state();
    CHECK(s["points"] == before["points"]);
    CHECK(s["end_tangents"][0][1].get<double>() > 0.1);
    CHECK(s["end_tangents"][1] == before["end_tangents"][1]);
    // Moving P0 carries its handle along: the tangent is unchanged.
    const Json mid = ui.state();
    ui.drag(ui.handles()[0], ui.handles()[0] + glm::dvec2(-20, 0));
    s = ui.state();
    CHECK(s["end_tangents"] == mid["end_tangents"]);
    CHECK(point(s, 0).x < point(mid, 0).x);
    // Right-clicking a handle deletes nothing.
    ui.click(ui.handles()[5], 1);
    CHECK(ui.state()["points"].size() == 4);
    CHECK(ui.handles().size() == 6);
}

TEST_CASE("natural-cubic: overlay shortcuts and the comb") {
    UiHarness ui("natural-cubic");
    Json o = ui.state()["overlays"];
    CHECK(o["polygon"] == true);
    CHECK(o["locality"] == true);
    CHECK(o["comb"] == false);
    const std::size_t lines = [&] {
        const std::string svg = ui.export_svg();
        std::size_t k = 0;
        for (auto at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) ++k;
        return k;
    }();
    ui.type("cp");
    o = ui.state()["overlays"];
    CHECK(o["comb"] == true);
    CHECK(o["polygon"] == false);
    const std::string svg = ui.export_svg();
    std::size_t k = 0;
    for (auto at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) ++k;
    CHECK(k > lines + 20);  // the comb's teeth
}

TEST_CASE("natural-cubic: bad states are refused and change nothing") {
    UiHarness ui("natural-cubic");
    const Json before = ui.state();
    const Json pts = {{0, 0}, {1, 1}, {2, 0}};
    CHECK(ui.set_state(scene_doc("natural-cubic", {{"points", pts}, {"boundary", "clamped"}})).find("end_tangents") !=
          std::string::npos);
    CHECK(ui.set_state(scene_doc("natural-cubic", {{"points", pts}, {"params", {0, 1}}})).find("\"params\"") == 0);
    CHECK(ui.set_state(scene_doc("natural-cubic", {{"points", pts}, {"boundary", "periodic"}})).find("\"boundary\"") == 0);
    CHECK(ui.set_state(scene_doc("natural-cubic", {{"points", Json::array()}})).find("\"points\"") == 0);
    CHECK(ui.state() == before);
    // One point is a valid scene: it loads, and the canvas says what is missing.
    REQUIRE(ui.set_state(scene_doc("natural-cubic", {{"points", {{0, 0}}}})) == "");
    ui.frames(2);
    CHECK(ui.state()["points"].size() == 1);
    // Explicit parameters are kept, and dropped when a point is added.
    REQUIRE(ui.set_state(scene_doc("natural-cubic", {{"points", pts}, {"params", {0, 1, 3}}})) == "");
    CHECK(ui.state()["params"] == Json({0, 1, 3}));
    ui.double_click(ui.empty_canvas_point());
    CHECK(ui.state()["points"].size() == 4);
    CHECK(!ui.state().contains("params"));
}

TEST_CASE("natural-cubic: degenerate input shows a notice and keeps running") {
    for (const Json& fields :
         {Json{{"points", {{0, 0}, {1, 1}, {2, 0}}}, {"boundary", "not-a-knot"}},
          Json{{"points", {{0, 0}, {1, 1}}}, {"boundary", "closed"}},
          Json{{"points", {{0, 0}, {1, 1}, {1, 1}, {2, 0}}}, {"parameterization", "chord-length"}}}) {
        for (const char* id : kIds) {
            CAPTURE(fields.dump());
            CAPTURE(id);
            UiHarness ui(id, {1280, 800}, scene_doc(id, fields).dump());
            CHECK(ui.state()["points"] == fields["points"]);
            CHECK(ui.export_svg().find("<circle") != std::string::npos);  // the points are still drawn
            const auto h = ui.handles();
            ui.drag(h[0], h[0] + glm::dvec2(25, 10));
            CHECK(point(ui.state(), 0) != glm::dvec2(0, 0));
            auto demo = make_demo(id);
            REQUIRE(load(*demo, fields) == "");
            CHECK(!demo->inspected_curve().has_value());
        }
    }
}

TEST_CASE("natural-cubic: every preset loads under both ids, and every joint is C2") {
    for (const char* id : kIds) {
        auto demo = make_demo(id);
        const auto presets = demo_info(id).presets;
        CHECK(presets.size() >= 5);
        UiHarness ui(id);
        for (const auto& p : presets) {
            CAPTURE(id);
            CAPTURE(p.name);
            CHECK(ui.set_state(scene_doc(id, p.fields)) == "");
            CHECK(ui.state()["boundary"] == p.fields["boundary"]);
            REQUIRE(load(*demo, p.fields) == "");
            const auto curve = demo->inspected_curve();
            REQUIRE(curve.has_value());
            const auto joints = curve->joints(splinelab::ContinuityTolerance{1e-7, 1e-7, 0.0});
            CHECK(!joints.empty());
            for (const auto& j : joints) CHECK(j.continuity.c2);
            CHECK(curve->closed() == (p.fields["boundary"] == "closed"));
        }
    }
}

TEST_CASE("natural-cubic: declared controls: boundary and parameterisation keys, clamping keeps the curve") {
    UiHarness ui("natural-cubic");
    const auto h = ui.handles();
    ui.type("n");  // natural -> clamped, from the tangents the natural curve has at its ends
    Json s = ui.state();
    REQUIRE(s["boundary"] == "clamped");
    REQUIRE(s.contains("end_tangents"));
    // Clamped to the natural spline's own end tangents: the same spline, so
    // p'' = 0 still holds at the ends (the tangent handles appear, the points stay).
    const auto demo = make_demo("natural-cubic");
    REQUIRE(load(*demo, Json{{"points", s["points"]}, {"boundary", "natural"}}) == "");
    const auto natural = demo->inspected_curve();
    REQUIRE(load(*demo, Json{{"points", s["points"]}, {"boundary", "clamped"}, {"end_tangents", s["end_tangents"]}}) == "");
    const auto clamped = demo->inspected_curve();
    REQUIRE(natural);
    REQUIRE(clamped);
    for (double u : {0.3, 1.7, 4.5}) CHECK(glm::length(natural->position(u) - clamped->position(u)) < 1e-9);
    CHECK(ui.handles().size() == h.size() + 2);
    ui.type("u");
    CHECK(ui.state()["parameterization"] == "chord-length");
    // The button that drops explicit parameters is only there when there are some.
    CHECK_FALSE(ui.app().set_control("computed_params", 1).ok());
    REQUIRE(ui.set_state(scene_doc("natural-cubic", {{"points", {{0, 0}, {1, 1}, {2, 0}}}, {"params", {0, 1, 3}}})) == "");
    REQUIRE(ui.app().set_control("computed_params", 1).ok());
    CHECK(!ui.state().contains("params"));
    REQUIRE(ui.app().set_control("boundary", 2).ok());
    CHECK(ui.state()["boundary"] == "closed");
}

TEST_CASE("natural-cubic: coincident points with chord length fail with the coincident code") {
    const Json fields = {{"points", {{0, 0}, {1, 1}, {1, 1}, {2, 0}}}, {"parameterization", "chord-length"}};
    auto scene = splinelab::state::parse_curve_scene<glm::dvec2>({"natural-cubic", fields});
    REQUIRE(scene);
    const auto built = splinelab::state::build_curve<glm::dvec2>(scene.value());
    REQUIRE_FALSE(built);
    CHECK(built.code() == splinelab::ErrorCode::coincident_points);
}
