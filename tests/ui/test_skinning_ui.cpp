// The skinning demo through the real ImGui layer: on every preset with a
// blend zone the area table shows dual quaternions closer to the rest area
// than linear blending; dragging a joint keys the pose at the current time;
// the key, bone and method controls; bad documents are refused.
#include <doctest/doctest.h>

#include <cmath>

#include "ui_harness.hpp"

using namespace splinelab;
using namespace splinelab::test;
using Json = state::Json;

namespace {

// The area column of the "area" table: rest, linear blend, dual quaternion.
std::vector<double> areas(ui::App& app) {
    std::vector<double> out;
    for (const auto& t : app.demo().tables())
        if (t.id == "area")
            for (const auto& row : t.rows) out.push_back(std::stod(row.at(1)));
    return out;
}

Json doc(Json fields) { return scene_doc("skinning", std::move(fields)); }

}  // namespace

TEST_CASE("skinning: on the presets dual-quaternion blending keeps the area better than linear blending") {
    UiHarness ui("skinning");
    int compared = 0;
    for (const auto& p : demo_info("skinning").presets) {
        CAPTURE(p.name);
        REQUIRE(ui.set_state(scene_doc("skinning", p.fields)) == "");
        ui.frames(2);
        const auto a = areas(ui.app());
        REQUIRE(a.size() == 3);
        if (p.fields["falloff"].get<double>() == 0.0) {
            CHECK(a[1] == a[2]);  // one-hot weights: both blends are the same rigid motions
            continue;
        }
        CHECK(a[1] < a[0]);  // the collapsing elbow
        CHECK(std::abs(a[2] - a[0]) < std::abs(a[1] - a[0]));
        ++compared;
    }
    CHECK(compared >= 3);
}

TEST_CASE("skinning: dragging a joint keys the pose at the current time") {
    UiHarness ui("skinning");
    const Json key = {{{"time", 0}, {"angles", {0, 0}}}};
    REQUIRE(ui.set_state(doc({{"lengths", {3, 3}}, {"keys", key}, {"time", 1.5}})) == "");
    ui.frames(2);
    auto h = ui.handles();
    REQUIRE(h.size() == 2);
    ui.drag(h[1], h[1] + glm::dvec2(-40, -120));  // the tip upwards: the elbow bends
    ui.frames(1);
    const Json s = ui.state();
    REQUIRE(s["keys"].size() == 2);
    CHECK(s["keys"][1]["time"].get<double>() == doctest::Approx(1.5));
    CHECK(s["keys"][1]["angles"][0].get<double>() == 0.0);
    CHECK(s["keys"][1]["angles"][1].get<double>() > 5.0);  // upwards: counter-clockwise
    // The tip handle stays on the circle of the forearm's length about the elbow.
    h = ui.handles();
    CHECK(glm::length(h[1] - h[0]) > 10.0);
}

TEST_CASE("skinning: key, delete, bones and method controls") {
    UiHarness ui("skinning");
    ui.frames(1);
    const std::size_t keys = ui.state()["keys"].size();
    REQUIRE(ui.app().set_control("time", 0.7).ok());
    ui.type("k");
    CHECK(ui.state()["keys"].size() == keys + 1);
    ui.type("x");
    CHECK(ui.state()["keys"].size() == keys);
    REQUIRE(ui.app().set_control("bones", 3).ok());
    const Json s = ui.state();
    CHECK(s["lengths"].size() == 3);
    CHECK(s["lengths"][0].get<double>() + s["lengths"][1].get<double>() + s["lengths"][2].get<double>() ==
          doctest::Approx(6.0));
    for (const auto& k : s["keys"]) CHECK(k["angles"].size() == 3);
    ui.type("m");
    CHECK(ui.state()["method"] == "dual-quaternion");
    ui.frames(2);
}

TEST_CASE("skinning: bad documents are refused, naming the field, and the scene is kept") {
    UiHarness ui("skinning");
    const std::string kept = ui.app().state_json();
    const Json key = {{{"time", 0}, {"angles", {0, 0}}}};
    CHECK(ui.set_state(doc({{"lengths", {1, 1, 1, 1}}, {"keys", key}})).find("\"lengths\"") != std::string::npos);
    CHECK(ui.set_state(doc({{"lengths", {1}}, {"keys", key}})).find("2 or 3 bones") != std::string::npos);
    CHECK(ui.set_state(doc({{"lengths", {3, 3}}, {"keys", {{{"time", 0}, {"angles", {0, 0, 0}}}}}})).find("\"keys\"[0]") !=
          std::string::npos);
    CHECK(ui.set_state(doc({{"lengths", {3, 3}}})).find("\"keys\"") != std::string::npos);
    CHECK(ui.app().set_state_json(doc({{"lengths", {3, 3}}, {"keys", key}, {"falloff", 0.7}}).dump()).failure().field ==
          "falloff");
    CHECK(ui.app().state_json() == kept);
}
