// The inverse-kinematics demo through the real ImGui layer: dragging the
// goal solves (the saved angles, put through forward kinematics here, reach
// it), step mode runs one iteration per key press, an unreachable goal
// leaves the shortfall, keyed angles pass through their keys, the goal path
// is followed, and bad documents are refused with the scene kept.
#include <doctest/doctest.h>

#include <cmath>

#include "math/kinematic_chain.hpp"
#include "cell_number.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using namespace splinelab::test;
using Json = state::Json;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The end effector of a saved document, by forward kinematics written here.
glm::dvec2 tip_of(const Json& s) {
    glm::dvec2 p = vec2(s["base"]);
    double phi = 0.0;
    for (std::size_t i = 0; i < s["links"].size(); ++i) {
        phi += s["angles"][i].get<double>() * kPi / 180.0;
        p += s["links"][i]["length"].get<double>() * glm::dvec2(std::cos(phi), std::sin(phi));
    }
    return p;
}

std::string cell(ui::App& app, const std::string& table, std::size_t row) {
    for (const auto& t : app.demo().tables())
        if (t.id == table) return t.rows.at(row).at(1);
    return "";
}

Json doc(Json fields) { return scene_doc("inverse-kinematics", std::move(fields)); }

const Json kLinks = {{{"length", 2}, {"min", -150}, {"max", 150}},
                     {{"length", 1.6}, {"min", -150}, {"max", 150}},
                     {{"length", 1.2}, {"min", -150}, {"max", 150}}};

}  // namespace

TEST_CASE("inverse-kinematics: dragging the goal solves, and FK of the saved angles reaches it") {
    UiHarness ui("inverse-kinematics");
    ui.frames(2);
    const Json before = ui.state();
    CHECK(glm::length(tip_of(before) - vec2(before["goal"])) < 1e-6);
    const auto h = ui.handles();
    REQUIRE(h.size() == 5);  // the goal, the base and the three joints after it
    ui.drag(h[0], h[0] + glm::dvec2(-60, 40));
    ui.frames(1);
    const Json s = ui.state();
    CHECK(vec2(s["goal"]).x < vec2(before["goal"]).x - 0.1);
    CHECK(s["angles"] != before["angles"]);
    CHECK(glm::length(tip_of(s) - vec2(s["goal"])) < 1e-6);
}

TEST_CASE("inverse-kinematics: step mode runs one iteration per press, each closer for DLS") {
    UiHarness ui("inverse-kinematics");
    REQUIRE(ui.set_state(doc({{"links", kLinks}, {"angles", {0, 0, 0}}, {"goal", {1, 3}}, {"follow", false},
                              {"method", "dls"}, {"damping", 0.5}})) == "");
    ui.frames(2);
    const Json start = ui.state();
    CHECK(start["angles"] == Json({0, 0, 0}));  // not solved while follow is off
    double last = glm::length(tip_of(start) - glm::dvec2(1, 3));
    for (int k = 0; k < 4; ++k) {
        ui.type("n");
        ui.frames(1);
        CHECK(cell(ui.app(), "solve", 1) == "1");
        const double now = glm::length(tip_of(ui.state()) - glm::dvec2(1, 3));
        CHECK(now < last);
        last = now;
    }
    ui.type("s");  // solve to convergence
    ui.frames(1);
    CHECK(glm::length(tip_of(ui.state()) - glm::dvec2(1, 3)) < 1e-8);
}

TEST_CASE("inverse-kinematics: an unreachable goal leaves the shortfall, the chain pointing at it") {
    UiHarness ui("inverse-kinematics");
    REQUIRE(ui.set_state(doc({{"links", kLinks}, {"angles", {10, 0, 0}}, {"goal", {6, 8}}, {"method", "ccd"},
                              {"iterations", 200}})) == "");
    ui.frames(3);
    const Json s = ui.state();
    const glm::dvec2 tip = tip_of(s);
    CHECK(glm::length(tip) == doctest::Approx(4.8).epsilon(1e-6));     // stretched out straight
    CHECK(glm::length(glm::dvec2(6, 8) - tip) == doctest::Approx(10.0 - 4.8).epsilon(1e-6));
    CHECK(splinelab::test::cell_number(cell(ui.app(), "solve", 2)) == doctest::Approx(5.2).epsilon(1e-3));
}

TEST_CASE("inverse-kinematics: keyed angles pass through their keys; the goal path is followed") {
    UiHarness ui("inverse-kinematics");
    const Json poses = {{{"time", 0}, {"angles", {20, 30, 30}}}, {{"time", 2}, {"angles", {80, -60, 40}}},
                        {{"time", 4}, {"angles", {20, 30, 30}}}};
    REQUIRE(ui.set_state(doc({{"links", kLinks}, {"animation", "keyed-angles"}, {"poses", poses}, {"duration", 4}})) == "");
    REQUIRE(ui.app().set_control("time", 2.0).ok());
    ui.frames(1);
    CHECK(ui.state()["angles"][0].get<double>() == doctest::Approx(80));
    CHECK(ui.state()["angles"][1].get<double>() == doctest::Approx(-60));
    REQUIRE(ui.app().set_control("time", 1.0).ok());
    ui.frames(1);
    const double between = ui.state()["angles"][0].get<double>();
    CHECK(between > 20);
    CHECK(between < 80);

    REQUIRE(ui.set_state(doc({{"links", kLinks}, {"animation", "goal-path"}, {"duration", 6},
                              {"path", {{2.5, 0.5}, {3.0, 2.5}, {0.5, 3.5}, {-2.0, 2.0}}}})) == "");
    CHECK(ui.handles().size() == 9);  // the goal, the base, three joints and the path's four keys
    for (double t : {0.0, 1.7, 3.1, 6.0}) {
        REQUIRE(ui.app().set_control("time", t).ok());
        ui.frames(1);
        const Json s = ui.state();
        CHECK(glm::length(tip_of(s) - vec2(s["goal"])) < 1e-6);
    }
    CHECK(glm::length(vec2(ui.state()["goal"]) - glm::dvec2(-2.0, 2.0)) < 1e-6);  // the path's end at the end of time
}

TEST_CASE("inverse-kinematics: controls change the chain; bad documents keep the scene") {
    UiHarness ui("inverse-kinematics");
    REQUIRE(ui.app().set_control("links", 5).ok());
    ui.frames(1);
    CHECK(ui.state()["links"].size() == 5);
    CHECK(ui.state()["angles"].size() == 5);
    REQUIRE(ui.app().set_control("animation", 1).ok());  // keyed angles: the pose becomes the first key
    CHECK(ui.state()["poses"].size() == 1);
    const std::string kept = ui.app().state_json();
    Json seven = Json::array();
    for (int i = 0; i < 7; ++i) seven.push_back({{"length", 1}});
    CHECK(ui.set_state(doc({{"links", seven}})).find("2 to 6 links") != std::string::npos);
    CHECK(ui.app().set_state_json(doc({{"links", kLinks}, {"angles", {0, 170, 0}}}).dump()).failure().field == "angles");
    CHECK(ui.set_state(doc({{"links", kLinks}, {"animation", "goal-path"}})).find("\"path\"") != std::string::npos);
    CHECK(ui.set_state(doc({{"links", kLinks}, {"poses", {{{"time", 1}, {"angles", {0, 0, 0}}},
                                                          {{"time", 0.5}, {"angles", {0, 0, 0}}}}}}))
              .find("must increase") != std::string::npos);
    CHECK(ui.app().state_json() == kept);
}

TEST_CASE("inverse-kinematics: every preset loads, solves and draws") {
    UiHarness ui("inverse-kinematics");
    for (const auto& p : demo_info("inverse-kinematics").presets) {
        CAPTURE(p.name);
        REQUIRE(ui.set_state(scene_doc("inverse-kinematics", p.fields)) == "");
        ui.frames(3);
        const Json s = ui.state();
        for (const auto& a : s["angles"]) CHECK(std::isfinite(a.get<double>()));
    }
}
