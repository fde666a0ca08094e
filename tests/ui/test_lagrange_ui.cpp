// The Lagrange demo driven through the real ImGui layer: drag, add, delete,
// overlay shortcuts, node spacing, the Runge samples, degenerate scenes and
// the presets.
#include <cmath>

#include <doctest/doctest.h>

#include "state/scene_document.hpp"
#include "ui/demo.hpp"
#include "ui_harness.hpp"

using namespace splinelab::test;
using Json = splinelab::state::Json;

namespace {

const double kPi = std::acos(-1.0);


double runge(double x) { return 1.0 / (1.0 + 25.0 * x * x); }

Json doc(Json fields) { return scene_doc("lagrange", std::move(fields)); }

// The interpolant of the state's points y(x) as a function of x, written out
// from the product formula (independent of the library's barycentric form):
// the Runge samples have increasing x, so x itself can be the node.
double interpolate_y(const Json& s, double x) {
    const std::size_t n = s["points"].size();
    double y = 0;
    for (std::size_t i = 0; i < n; ++i) {
        double li = 1;
        for (std::size_t k = 0; k < n; ++k)
            if (k != i) li *= (x - point(s, k).x) / (point(s, i).x - point(s, k).x);
        y += li * point(s, i).y;
    }
    return y;
}

double max_runge_error(const Json& s) {
    double worst = 0;
    for (int k = 0; k <= 400; ++k) {
        const double x = -1.0 + 2.0 * k / 400.0;
        worst = std::max(worst, std::abs(interpolate_y(s, x) - runge(x)));
    }
    return worst;
}

}  // namespace

TEST_CASE("lagrange: the default scene is five equispaced points, degree 4") {
    UiHarness ui("lagrange");
    const Json s = ui.state();
    CHECK(s["points"].size() == 5);
    CHECK(s["nodes"] == "equispaced");
    CHECK(s["t"] == 0.5);
    CHECK(ui.handles().size() == 5);
}

TEST_CASE("lagrange: drag moves one point; double-click adds, right-click deletes, and undo works") {
    UiHarness ui("lagrange");
    const Json before = ui.state();
    auto h = ui.handles();
    ui.drag(h[2], h[2] + glm::dvec2(0, -50));
    Json s = ui.state();
    CHECK(point(s, 2).y > point(before, 2).y + 0.1);  // screen up is world up
    CHECK(point(s, 2).x == doctest::Approx(point(before, 2).x));
    for (std::size_t i : {0u, 1u, 3u, 4u}) CHECK(point(s, i) == point(before, i));

    ui.double_click(ui.empty_canvas_point());
    const Json six = ui.state();
    CHECK(six["points"].size() == 6);
    h = ui.handles();
    ui.click(h[0], 1);
    s = ui.state();
    REQUIRE(s["points"].size() == 5);
    CHECK(point(s, 0) == point(six, 1));  // the first point went, the rest shifted down
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["points"].size() == 6);
}

TEST_CASE("lagrange: overlay shortcuts toggle the overlays in the state") {
    UiHarness ui("lagrange");
    Json o = ui.state()["overlays"];
    CHECK(o["point"] == true);
    CHECK(o["natural_cubic"] == false);
    CHECK(o["node_labels"] == false);
    CHECK(o["runge_function"] == true);
    const std::size_t circles = count_of(ui.export_svg(), "<circle");
    ui.type("tnlr");
    o = ui.state()["overlays"];
    CHECK(o["point"] == false);
    CHECK(o["natural_cubic"] == true);
    CHECK(o["node_labels"] == true);
    CHECK(o["runge_function"] == false);
    // Without p(t) one circle fewer; the natural cubic adds a polyline.
    const std::string svg = ui.export_svg();
    CHECK(count_of(svg, "<circle") == circles - 1);
    CHECK(count_of(svg, "<polyline") == 2);
    CHECK(svg.find("t=0.25") != std::string::npos);  // the node labels of P1
}

TEST_CASE("lagrange: Runge samples oscillate with equispaced nodes and settle with Chebyshev nodes") {
    UiHarness ui("lagrange");
    Json pts = Json::array();
    for (int i = 0; i < 11; ++i) pts.push_back({0, 0});  // only the count matters in Runge mode
    REQUIRE(ui.set_state(doc({{"points", pts}, {"nodes", "equispaced"}, {"runge", true}})) == "");
    Json s = ui.state();
    REQUIRE(s["points"].size() == 11);
    CHECK(s["runge"] == true);
    for (std::size_t i = 0; i < 11; ++i) {
        CHECK(point(s, i).x == doctest::Approx(-1.0 + 0.2 * double(i)));
        CHECK(point(s, i).y == doctest::Approx(runge(point(s, i).x)));
    }
    const double equispaced_error = max_runge_error(s);
    CHECK(equispaced_error > 1.5);  // the classic overshoot near x = ±0.96

    // Switching the nodes samples f again at the new nodes.
    REQUIRE(ui.set_state(doc({{"points", pts}, {"nodes", "chebyshev"}, {"runge", true}})) == "");
    s = ui.state();
    for (std::size_t i = 0; i < 11; ++i) {
        CHECK(point(s, i).x == doctest::Approx(-std::cos(kPi * double(i) / 10.0)));
        CHECK(point(s, i).y == doctest::Approx(runge(point(s, i).x)));
    }
    CHECK(max_runge_error(s) < 0.15);

    // Editing a sample makes the points free: the flag goes, the edit stays.
    ui.frames(2);  // the new scene is framed
    const auto h = ui.handles();
    ui.drag(h[5], h[5] + glm::dvec2(0, 40));
    s = ui.state();
    CHECK_FALSE(s.contains("runge"));
    CHECK(point(s, 5).y < 0.98);
}

TEST_CASE("lagrange: node spacing and explicit parameters round-trip through the state") {
    UiHarness ui("lagrange");
    const Json pts = {{-2, 0}, {-1, 1}, {1, 1}, {2, 0}};
    for (const char* nodes : {"equispaced", "chebyshev", "chord-length"}) {
        REQUIRE(ui.set_state(doc({{"points", pts}, {"nodes", nodes}, {"t", 0.25}})) == "");
        CHECK(ui.state()["nodes"] == nodes);
        CHECK(ui.state()["t"] == 0.25);
    }
    REQUIRE(ui.set_state(doc({{"points", pts}, {"params", {0, 1, 3, 4}}, {"t", 2.5}})) == "");
    CHECK(ui.state()["params"] == Json({0, 1, 3, 4}));
    CHECK(ui.state()["t"] == 2.5);
    // Adding a point drops the explicit parameters (the nodes take over).
    ui.double_click(ui.empty_canvas_point());
    CHECK_FALSE(ui.state().contains("params"));
    CHECK(ui.state()["points"].size() == 5);
    CHECK(ui.state()["t"].get<double>() <= 1.0);
}

TEST_CASE("lagrange: bad states are refused with a message naming the field") {
    UiHarness ui("lagrange");
    const Json before = ui.state();
    const Json pts = {{0, 0}, {1, 1}};
    CHECK(ui.set_state(doc({{"points", pts}, {"nodes", "random"}})).find("\"nodes\" must be one of") == 0);
    CHECK(ui.set_state(doc({{"points", pts}, {"params", {0, 1, 2}}})).find("\"params\"") == 0);
    CHECK(ui.set_state(doc({{"points", pts}, {"params", {0, 1}}, {"runge", true}})).find("\"runge\"") == 0);
    CHECK(ui.set_state(doc({{"points", pts}, {"runge", 1}})).find("\"runge\"") == 0);
    CHECK(ui.set_state(doc({{"points", Json::array()}})).find("\"points\"") == 0);
    CHECK(ui.set_state(doc({{"points", pts}, {"tension", 1}})) == "unknown field \"tension\"");
    CHECK(ui.state() == before);
}

TEST_CASE("lagrange: degenerate scenes show a notice and draw no NaN") {
    UiHarness ui("lagrange");
    // Deleting down to one point: the editor stops there, the demo keeps running.
    for (int k = 0; k < 6; ++k) ui.click(ui.handles()[0], 1);
    CHECK(ui.state()["points"].size() == 1);
    std::string svg = ui.export_svg();
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(count_of(svg, "<circle") == 1);  // the point, but no curve and no p(t)
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["points"].size() == 2);

    // Coincident neighbours have no chord-length parameters, yet the scene loads.
    REQUIRE(ui.set_state(doc({{"points", {{0, 0}, {0, 0}, {1, 1}}}, {"nodes", "chord-length"}})) == "");
    svg = ui.export_svg();
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(count_of(svg, "<polyline") == 0);

    // A high degree with equispaced nodes blows up, but what is drawn stays finite.
    Json pts = Json::array();
    for (int i = 0; i < 31; ++i) pts.push_back({0, 0});
    REQUIRE(ui.set_state(doc({{"points", pts}, {"runge", true}})) == "");
    svg = ui.export_svg();
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(svg.find("inf") == std::string::npos);
}

TEST_CASE("lagrange: every preset loads") {
    UiHarness ui("lagrange");
    const auto demo = make_demo("lagrange");
    const auto presets = demo_info("lagrange").presets;
    CHECK(presets.size() >= 5);
    bool has_runge = false;
    for (const auto& p : presets) {
        INFO(p.name);
        CHECK(ui.set_state(splinelab::state::make_scene_document("lagrange", p.fields)) == "");
        CHECK(ui.state()["points"].size() >= 2);
        has_runge = has_runge || ui.state().contains("runge");
    }
    CHECK(has_runge);
}

TEST_CASE("lagrange: the declared controls sample Runge's function, set the count and cycle the nodes [o]") {
    UiHarness ui("lagrange");
    auto& app = ui.app();
    CHECK_FALSE(app.set_control("samples", 7).ok());  // only for Runge samples
    REQUIRE(app.set_control("sample_runge", 1).ok());
    Json s = ui.state();
    CHECK(s["runge"] == true);
    CHECK(s["points"].size() == 11);
    CHECK_FALSE(app.set_control("sample_runge", 1).ok());  // already sampled
    REQUIRE(app.set_control("samples", 7).ok());
    s = ui.state();
    REQUIRE(s["points"].size() == 7);
    for (std::size_t i = 0; i < 7; ++i) CHECK(point(s, i).x == doctest::Approx(-1.0 + double(i) / 3.0));
    ui.type("o");  // equispaced -> Chebyshev: f sampled again at the new nodes
    s = ui.state();
    CHECK(s["nodes"] == "chebyshev");
    for (std::size_t i = 0; i < 7; ++i) {
        CHECK(point(s, i).x == doctest::Approx(-std::cos(kPi * double(i) / 6.0)));
        CHECK(point(s, i).y == doctest::Approx(runge(point(s, i).x)));
    }
    // Explicit parameters show as no spacing; choosing one drops them.
    REQUIRE(ui.set_state(doc({{"points", {{-2, 0}, {-1, 1}, {1, 1}, {2, 0}}}, {"params", {0, 1, 3, 4}}})) == "");
    CHECK(app.demo().controls()[0].get() == -1.0);
    REQUIRE(app.set_control("nodes", 1).ok());
    CHECK_FALSE(ui.state().contains("params"));
    CHECK(ui.state()["nodes"] == "chebyshev");
}
