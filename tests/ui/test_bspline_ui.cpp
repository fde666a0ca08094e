// The B-spline demo driven through the real ImGui layer: drag, add, delete,
// custom knots that follow the point count, overlays, the Bezier conversion
// steps, local control while dragging, closed curves, bad and degenerate
// states, presets; and the knot editor's count-preserving edits.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "ui/demos/knot_scene.hpp"
#include "ui/knot_editor.hpp"
#include "math/knots.hpp"
#include "state/scene_document.hpp"
#include "ui/demo.hpp"
#include "cell_number.hpp"
#include "ui_harness.hpp"

using namespace splinelab::test;
using Json = splinelab::state::Json;

namespace {

Json doc(Json fields) { return scene_doc("bspline", std::move(fields)); }

Json twelve_uniform() {
    Json pts = Json::array();
    for (int i = 0; i < 12; ++i) pts.push_back({-5.5 + i, (i % 2) ? 1.0 : -1.0});
    return doc({{"points", pts}, {"degree", 3}, {"knots", "uniform"}});
}

}  // namespace

TEST_CASE("bspline: the default scene, and a drag moves exactly the grabbed point") {
    UiHarness ui("bspline");
    const Json before = ui.state();
    CHECK(before["degree"] == 3);
    CHECK(before["knots"] == "open-uniform");
    CHECK(before["closed"] == false);
    REQUIRE(before["points"].size() == 7);
    const auto h = ui.handles();
    ui.drag(h[3], h[3] + glm::dvec2(40, -30));
    const Json after = ui.state();
    CHECK(point(after, 3).x > point(before, 3).x + 0.05);
    CHECK(point(after, 3).y > point(before, 3).y + 0.05);  // screen up is world up
    for (std::size_t i : {0u, 1u, 2u, 4u, 5u, 6u}) CHECK(point(after, i) == point(before, i));
}

TEST_CASE("bspline: double-click adds, right-click deletes, both undo") {
    UiHarness ui("bspline");
    ui.double_click(ui.empty_canvas_point());
    CHECK(ui.state()["points"].size() == 8);
    ui.click(ui.handles()[2], 1);
    CHECK(ui.state()["points"].size() == 7);
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["points"].size() == 8);
}

TEST_CASE("bspline: custom knots follow the point count and stay valid") {
    UiHarness ui("bspline");
    REQUIRE(ui.set_state(doc({{"points", {{-3, 0}, {-2, 1}, {-1, -1}, {0, 1}, {1, -1}, {2, 1}, {3, 0}}},
                              {"degree", 3},
                              {"knots", {0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1}}})) == "");
    ui.frames(2);
    ui.double_click(ui.empty_canvas_point());
    Json s = ui.state();
    REQUIRE(s["points"].size() == 8);
    REQUIRE(s["knots"].is_array());
    std::vector<double> k = s["knots"].get<std::vector<double>>();
    CHECK(k.size() == 8 + 3 + 1);
    CHECK(std::is_sorted(k.begin(), k.end()));
    CHECK(k.front() == 0.0);
    CHECK(k.back() == 1.0);
    CHECK(std::count(k.begin(), k.end(), 0.5) == 3);  // the triple knot survives
    CHECK(splinelab::KnotVector::from_values(k, 3, 8).ok());
    ui.click(ui.handles()[1], 1);
    ui.click(ui.handles()[1], 1);
    s = ui.state();
    REQUIRE(s["points"].size() == 6);
    k = s["knots"].get<std::vector<double>>();
    CHECK(k.size() == 6 + 3 + 1);
    CHECK(splinelab::KnotVector::from_values(k, 3, 6).ok());
    // The state round-trips through a load (what undo and shared links do).
    CHECK(ui.set_state(ui.state()) == "");
}

TEST_CASE("bspline: overlay shortcuts toggle the state's overlays") {
    UiHarness ui("bspline");
    const Json o = ui.state()["overlays"];
    CHECK(o["construction"] == true);
    CHECK(o["bezier"] == false);
    ui.type("c");
    CHECK(ui.state()["overlays"]["construction"] == false);
    ui.type("e");
    CHECK(ui.state()["overlays"]["bezier"] == true);
    ui.type("s");
    CHECK(ui.state()["overlays"]["segments"] == true);
    ui.type("h");
    CHECK(ui.state()["overlays"]["hull"] == true);
    ui.type("k");
    CHECK(ui.state()["overlays"]["knots"] == false);
}

TEST_CASE("bspline: the de Boor construction draws p+1 points less one per level") {
    UiHarness ui("bspline");
    ui.type("k");  // knot points off, so the circles are the points and the construction
    const std::string with = ui.export_svg();
    ui.type("c");
    const std::string without = ui.export_svg();
    CHECK(count_of(without, "<circle") == 7);
    CHECK(count_of(with, "<circle") == 7 + (3 + 2 + 1) + 1);  // levels 1..3 and C(u)
}

TEST_CASE("bspline: the Bezier conversion goes one knot insertion per step") {
    UiHarness ui("bspline");
    // Open-uniform cubic with 7 points: interior knots 1/4, 1/2, 3/4 each
    // need two more copies, six insertions, then 4 Bezier segments of 4 points.
    const auto circles_at = [&](int step) {
        Json d = doc({{"points", ui.state()["points"]}, {"degree", 3}, {"bezier_step", step}});
        d["overlays"] = {{"bezier", true}, {"construction", false}, {"knots", false}};
        REQUIRE(ui.set_state(d) == "");
        ui.frames(1);
        return count_of(ui.export_svg(), "<circle");
    };
    CHECK(circles_at(1) == 7 + 8);
    CHECK(ui.state()["bezier_step"] == 1);
    CHECK(circles_at(3) == 7 + 10);
    CHECK(circles_at(6) == 7 + 16);
    CHECK(circles_at(50) == 7 + 16);  // past the end: clamped to the last step
    CHECK(ui.state()["bezier_step"] == 6);
}

TEST_CASE("bspline: dragging one point of a uniform cubic changes exactly p+1 segments") {
    UiHarness ui("bspline", {1280, 800}, twelve_uniform().dump());
    const auto h = ui.handles();
    REQUIRE(h.size() == 12);
    ui.type("k");
    ui.move_to(h[5]);
    ui.press(0);
    for (int k = 1; k <= 4; ++k) ui.move_to(h[5] + glm::dvec2(0, -10.0 * k));
    const std::string svg = ui.export_svg();
    ui.release(0);
    // Shaded segments are the thick strokes.
    CHECK(count_of(svg, "stroke-width=\"9\"") == 4);
    CHECK(svg.find("4 of 9 segments changed") != std::string::npos);
    CHECK(svg.find("nan") == std::string::npos);
}

TEST_CASE("bspline: a closed curve adds points on the closing edge and stays closed") {
    UiHarness ui("bspline", {1280, 800},
                 doc({{"points", {{2, 0}, {1, 1.8}, {-1, 1.8}, {-2, 0}, {-1, -1.8}, {1, -1.8}}}, {"closed", true}}).dump());
    CHECK(ui.state()["closed"] == true);
    const auto h = ui.handles();
    ui.drag(h[0], h[0] + glm::dvec2(30, 0));
    CHECK(point(ui.state(), 0).x > 2.05);
    ui.double_click(ui.empty_canvas_point());
    CHECK(ui.state()["points"].size() == 7);
    CHECK(ui.state()["closed"] == true);
    REQUIRE(ui.app().state_json().find("\"closed\":true") != std::string::npos);
}

TEST_CASE("bspline: bad states are refused with the field named, degenerate ones draw a notice") {
    UiHarness ui("bspline");
    const Json before = ui.state();
    CHECK(ui.set_state(doc({{"points", {{0, 0}, {1, 1}, {2, 0}, {3, 1}}}, {"degree", 8}})).find("\"degree\"") == 0);
    CHECK(ui.set_state(doc({{"points", {{0, 0}, {1, 1}, {2, 0}, {3, 1}}}, {"knots", {0, 0, 0, 0, 1, 1, 1}}}))
              .find("\"knots\"") == 0);
    CHECK(ui.set_state(doc({{"points", {{0, 0}, {1, 1}, {2, 0}, {3, 1}}}, {"knots", {0, 0, 0, 1, 0.5, 1, 1, 1}}}))
              .find("\"knots\": knots must be non-decreasing") == 0);
    CHECK(ui.state() == before);
    // t is a fraction of the domain: past 1 it loads at the end, with a notice.
    REQUIRE(ui.set_state(doc({{"points", {{0, 0}, {1, 1}}}, {"t", 2}})) == "");
    CHECK(ui.state()["t"] == 1.0);
    CHECK(ui.app().visible_notice().find("t = 2.00 lies outside") == 0);

    // Too few points for the degree: loads, keeps running, draws only the polygon.
    REQUIRE(ui.set_state(doc({{"points", {{0, 0}, {1, 1}, {2, 0}}}, {"degree", 3}})) == "");
    ui.frames(3);
    const std::string svg = ui.export_svg();
    CHECK(count_of(svg, "<circle") == 3);
    CHECK(count_of(svg, "<polyline") == 1);  // the dashed polygon, no curve
    CHECK(svg.find("nan") == std::string::npos);
    ui.double_click(ui.empty_canvas_point());  // the fourth point makes it a curve
    CHECK(count_of(ui.export_svg(), "<polyline") > 1);
    // Coincident points are no problem either.
    REQUIRE(ui.set_state(doc({{"points", {{1, 1}, {1, 1}, {1, 1}, {1, 1}}}, {"degree", 3}})) == "");
    ui.frames(3);
    CHECK(ui.export_svg().find("nan") == std::string::npos);
}

TEST_CASE("bspline: every preset loads, including the 2000-point curve") {
    const auto presets = demo_info("bspline").presets;
    CHECK(presets.size() >= 8);
    UiHarness ui("bspline");
    for (const auto& p : presets) {
        CAPTURE(p.name);
        CHECK(ui.app().set_state_json(splinelab::state::make_scene_document("bspline", p.fields).dump()).error() == "");
        ui.frames(2);
    }
    CHECK(ui.state()["points"].size() == 2000);
}

TEST_CASE("bspline: the demo offers every degree the state format allows, and degree 7 draws") {
    UiHarness ui("bspline", {1280, 800}, twelve_uniform().dump());
    REQUIRE(ui.app().set_control("degree", 7).ok());
    ui.frames(2);
    CHECK(ui.state()["degree"] == 7);
    const std::string svg = ui.export_svg();
    CHECK(count_of(svg, "<polyline") > 1);  // a curve, not only the polygon
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(ui.set_state(ui.state()) == "");  // and loads back
    CHECK_FALSE(ui.app().set_control("degree", 8).ok());
}

TEST_CASE("bspline: the knot editor's keys select, nudge and stack knots; the tables follow") {
    UiHarness ui("bspline");
    const auto knots = [&] { return ui.state()["knots"]; };
    CHECK(knots() == "open-uniform");
    ui.type("}}}}}");  // t0..t3 are the clamped start, t4 = 0.25 the first interior knot
    ui.type(".");  // nudging makes the knots custom
    REQUIRE(knots().is_array());
    std::vector<double> k = knots().get<std::vector<double>>();
    CHECK(k[4] == doctest::Approx(0.26));  // one hundredth of the domain [0, 1]
    CHECK(splinelab::KnotVector::from_values(k, 3, 7).ok());
    ui.type(",,");
    CHECK(knots()[4].get<double>() == doctest::Approx(0.24));
    ui.type("m");  // pulls the nearest knot onto t4: a double knot
    k = knots().get<std::vector<double>>();
    CHECK(std::count(k.begin(), k.end(), k[4]) == 2);
    CHECK(splinelab::KnotVector::from_values(k, 3, 7).ok());
    ui.type("n");
    k = knots().get<std::vector<double>>();
    CHECK(std::count(k.begin(), k.end(), k[4]) == 1);

    // The basis values at u are the p+1 non-zero N, and they sum to one on the domain.
    const auto tables = ui.app().demo().tables();
    REQUIRE(tables.size() == 2);
    CHECK(tables[0].id == "basis-at-u");
    REQUIRE(tables[0].rows.size() == 4);
    double sum = 0;
    for (const auto& row : tables[0].rows) sum += splinelab::test::cell_number(row[1]);
    CHECK(sum == doctest::Approx(1.0).epsilon(0.005));
    CHECK(tables[1].id == "knots");
    CHECK(tables[1].rows.size() == k.size());
    int selected = -1;
    for (const auto& c : ui.app().demo().controls())
        if (c.spec.name == "knot") selected = static_cast<int>(c.get());
    REQUIRE(selected >= 0);
    for (std::size_t i = 0; i < k.size(); ++i) CHECK((tables[1].rows[i][0].find("▶") == 0) == (int(i) == selected));
}

TEST_CASE("bspline knot editor: adapted and multiplicity-edited knots stay valid") {
    using splinelab::KnotVector;
    using splinelab::ui::adapt_custom_knots;
    const std::vector<double> double_knot = {0, 0, 0, 0, 0.5, 0.5, 1, 1, 1, 1};  // 6 points, cubic
    REQUIRE(KnotVector::from_values(double_knot, 3, 6).ok());
    // One more point: the first longest span [0, 0.5] is split.
    CHECK(adapt_custom_knots(double_knot, 3, 3, 7) == std::vector<double>{0, 0, 0, 0, 0.25, 0.5, 0.5, 1, 1, 1, 1});
    // Degree 2 with the same 6 points: clamped ends of 3, three interior knots.
    CHECK(adapt_custom_knots(double_knot, 3, 2, 6) == std::vector<double>{0, 0, 0, 0.25, 0.5, 0.5, 1, 1, 1});
    // Degree 1: the double knot is capped at multiplicity 1.
    const auto linear = adapt_custom_knots(double_knot, 3, 1, 6);
    CHECK(linear.size() == 8);
    CHECK(std::count(linear.begin(), linear.end(), 0.5) == 1);
    CHECK(KnotVector::from_values(linear, 1, 6).ok());
    CHECK(adapt_custom_knots(double_knot, 3, 3, 3).empty());  // too few points

    splinelab::ui::KnotEditor editor;
    std::vector<double> knots = {0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1};
    editor.select(5);  // 0.5
    CHECK(editor.raise_multiplicity(knots, 3, 7) == "");
    CHECK(std::count(knots.begin(), knots.end(), 0.5) == 2);
    CHECK(editor.raise_multiplicity(knots, 3, 7) == "");
    CHECK(std::count(knots.begin(), knots.end(), 0.5) == 3);
    CHECK(editor.raise_multiplicity(knots, 3, 7).find("already has multiplicity 3") != std::string::npos);
    CHECK(knots.size() == 11);
    CHECK(KnotVector::from_values(knots, 3, 7).ok());
    CHECK(editor.lower_multiplicity(knots, 3, 7) == "");
    CHECK(std::count(knots.begin(), knots.end(), 0.5) == 2);
    CHECK(KnotVector::from_values(knots, 3, 7).ok());
}
