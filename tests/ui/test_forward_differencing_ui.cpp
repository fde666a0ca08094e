// The forward-differencing demo driven through the real ImGui layer: stepping
// and playing the walk, dragging the four control points (no adds, no
// deletes), overlays, strict state validation, presets, and the magnified
// error that single precision makes visible.
#include <doctest/doctest.h>

#include <cstdlib>
#include <string>

#include "ui/demo.hpp"
#include "cell_number.hpp"
#include "ui_harness.hpp"

using namespace splinelab::test;
using Json = splinelab::state::Json;

namespace {

Json doc(Json fields) { return scene_doc("forward-differencing", std::move(fields)); }

// The power of ten in the canvas label "error ×1e+NN" (the magnification that
// makes the current error about 40 px long), or -99 without a label.
int error_magnification(const std::string& svg) {
    const auto at = svg.find("error ×1e");
    if (at == std::string::npos) return -99;
    return std::atoi(svg.c_str() + at + std::string("error ×1e").size());
}

const Json kArch = {{-3, -1.5}, {-2, 1.5}, {1, 2}, {3, -1}};
}  // namespace

TEST_CASE("forward-differencing: the default state, and 'n' steps, 'r' restarts, 'a' plays to the end") {
    UiHarness ui("forward-differencing");
    Json s = ui.state();
    CHECK(s["points"].size() == 4);
    CHECK(s["steps"] == 10);
    CHECK(s["precision"] == "double");
    CHECK(s["t"].get<double>() == 0.0);
    ui.type("n");
    CHECK(ui.state()["t"].get<double>() == doctest::Approx(0.1));
    ui.type("nn");
    CHECK(ui.state()["t"].get<double>() == doctest::Approx(0.3));
    ui.type("r");
    CHECK(ui.state()["t"].get<double>() == 0.0);
    ui.type("a");
    ui.frames(60);  // one second: about a quarter of the walk
    const double t = ui.state()["t"].get<double>();
    CHECK(t >= 0.2);
    CHECK(t <= 0.4);
    ui.frames(240);
    CHECK(ui.state()["t"].get<double>() == 1.0);
    ui.type("n");  // nothing past the end
    CHECK(ui.state()["t"].get<double>() == 1.0);
}

TEST_CASE("forward-differencing: drag moves one control point; there is no adding or deleting") {
    UiHarness ui("forward-differencing");
    const Json before = ui.state();
    const auto h = ui.handles();
    REQUIRE(h.size() == 4);
    ui.drag(h[2], h[2] + glm::dvec2(-50, 30));
    Json s = ui.state();
    CHECK(point(s, 2).x < point(before, 2).x - 0.05);
    CHECK(point(s, 2).y < point(before, 2).y - 0.05);
    for (std::size_t i : {0u, 1u, 3u}) CHECK(point(s, i) == point(before, i));
    ui.double_click(ui.empty_canvas_point());
    CHECK(ui.state()["points"].size() == 4);
    ui.click(ui.handles()[0], 1);
    CHECK(ui.state()["points"].size() == 4);
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state() == before);
}

TEST_CASE("forward-differencing: overlay shortcuts toggle what is drawn") {
    UiHarness ui("forward-differencing");
    ui.type("nnn");
    const std::string with = ui.export_svg();
    CHECK(with.find("Δp") != std::string::npos);
    CHECK(ui.state()["overlays"]["differences"] == true);
    ui.type("v");
    CHECK(ui.state()["overlays"]["differences"] == false);
    CHECK(ui.export_svg().find("Δp") == std::string::npos);
    for (const char* key : {"e", "x", "p"}) ui.type(key);
    const Json o = ui.state()["overlays"];
    CHECK(o["exact"] == false);
    CHECK(o["error"] == false);
    CHECK(o["polygon"] == false);
}

TEST_CASE("forward-differencing: in float the walk drifts far more than in double") {
    UiHarness ui("forward-differencing");
    REQUIRE(ui.set_state(doc({{"points", kArch}, {"steps", 10000}, {"precision", "double"}, {"t", 1.0}})) == "");
    const int double_m = error_magnification(ui.export_svg());
    REQUIRE(ui.set_state(doc({{"points", kArch}, {"steps", 10000}, {"precision", "float"}, {"t", 1.0}})) == "");
    const int float_m = error_magnification(ui.export_svg());
    CAPTURE(double_m);
    CAPTURE(float_m);
    REQUIRE(float_m != -99);
    // The label magnifies the error to about 40 px: the float error is at least 10^5 times larger.
    CHECK((double_m == -99 || double_m - float_m >= 5));
    CHECK(float_m <= 5);
}

TEST_CASE("forward-differencing: state is validated strictly and changes nothing on error") {
    UiHarness ui("forward-differencing");
    const Json before = ui.state();
    CHECK(ui.set_state(doc({{"points", {{0, 0}, {1, 1}, {2, 0}}}})) ==
          "\"points\" must hold exactly 4 control points (one cubic segment), got 3");
    CHECK(ui.set_state(doc({{"points", kArch}, {"steps", 0}})) == "\"steps\" must be a whole number from 1 to 10000, got 0");
    CHECK(ui.set_state(doc({{"points", kArch}, {"steps", 2.5}})).find("\"steps\" must be a whole number") == 0);
    CHECK(ui.set_state(doc({{"points", kArch}, {"precision", "half"}})) ==
          "\"precision\" must be one of \"double\", \"float\", got \"half\"");
    CHECK(ui.set_state(doc({{"points", kArch}, {"degree", 3}})) == "unknown field \"degree\"");
    CHECK(ui.set_state(doc({{"steps", 5}})) == "missing field \"points\"");
    CHECK(ui.set_state(doc({{"points", {{1e300, 0}, {-1e300, 0}, {1e300, 0}, {0, 0}}}, {"precision", "float"}})) ==
          "\"points\"[0][0] is 1e+300, outside the limit of 1e+06 in absolute value");
    CHECK(ui.state() == before);
    // t snaps to the nearest step.
    CHECK(ui.set_state(doc({{"points", kArch}, {"steps", 8}, {"t", 0.3}})) == "");
    CHECK(ui.state()["t"].get<double>() == 0.25);
}

TEST_CASE("forward-differencing: degenerate input keeps running, and every preset loads") {
    UiHarness ui("forward-differencing");
    CHECK(ui.set_state(doc({{"points", {{1, 1}, {1, 1}, {1, 1}, {1, 1}}}, {"steps", 1}})) == "");
    ui.type("nna");
    ui.frames(10);
    CHECK(ui.state()["t"].get<double>() == 1.0);
    const auto demo = make_demo("forward-differencing");
    for (const auto& p : demo_info("forward-differencing").presets) {
        CAPTURE(p.name);
        CHECK(ui.set_state(doc(p.fields)) == "");
        ui.frames(2);
    }
}

TEST_CASE("forward-differencing: the differences table is the walk at step k, and the buttons drive it") {
    UiHarness ui("forward-differencing");
    auto& app = ui.app();
    ui.type("nnn");  // k = 3, t = 0.3
    const auto tables = app.demo().tables();
    REQUIRE(tables.size() == 1);
    const auto& rows = tables[0].rows;
    REQUIRE(rows.size() == 6);
    // The cubic Bezier at t = 0.3 from its Bernstein form, independent of the demo.
    const double t = 0.3, b[4] = {(1 - t) * (1 - t) * (1 - t), 3 * t * (1 - t) * (1 - t), 3 * t * t * (1 - t), t * t * t};
    glm::dvec2 p(0.0);
    for (std::size_t i = 0; i < 4; ++i) p += b[i] * point(ui.state(), i);
    for (std::size_t r : {0u, 4u, 5u}) {  // walked, Horner, de Casteljau
        CAPTURE(rows[r][0]);
        CHECK(splinelab::test::cell_number(rows[r][1]) == doctest::Approx(p.x).epsilon(1e-5));
        CHECK(splinelab::test::cell_number(rows[r][2]) == doctest::Approx(p.y).epsilon(1e-5));
    }
    // Doubling N keeps t: k = 3 of 10 becomes 6 of 20.
    REQUIRE(app.set_control("steps", 20).ok());
    CHECK(ui.state()["t"].get<double>() == doctest::Approx(0.3));
    REQUIRE(app.set_control("run_to_end", 1).ok());
    CHECK(ui.state()["t"].get<double>() == 1.0);
    CHECK_FALSE(app.set_control("step", 1).ok());  // nothing left to walk
    REQUIRE(app.set_control("restart", 1).ok());
    CHECK(ui.state()["t"].get<double>() == 0.0);
}
