// The blend-shapes demo through the real ImGui layer: the weights shown pass
// through their keys, the key controls edit the curves (and adding a key
// keeps the curve's value), dragging moves the points of the chosen shape
// only, and bad documents are refused with the scene kept.
#include <cmath>

#include <doctest/doctest.h>

#include "math/key_curve.hpp"
#include "cell_number.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using namespace splinelab::test;
using Json = state::Json;

namespace {

std::string weight_cell(ui::App& app, std::size_t target) {
    for (const auto& t : app.demo().tables())
        if (t.id == "weights") return t.rows.at(target).at(2);
    return "";
}

std::vector<CurveKey> keys_of(const Json& s, std::size_t target) {
    std::vector<CurveKey> keys;
    for (const auto& k : s["targets"][target]["keys"]) keys.push_back({k[0].get<double>(), k[1].get<double>()});
    return keys;
}

}  // namespace

TEST_CASE("blend-shapes: the shown weights pass through the keys, and the key controls edit them") {
    UiHarness ui("blend-shapes");
    ui.frames(2);
    const Json s = ui.state();
    REQUIRE(s["targets"].size() == 4);
    for (const auto& k : keys_of(s, 0)) {
        REQUIRE(ui.app().set_control("time", k.time).ok());
        ui.frames(1);
        CHECK(splinelab::test::cell_number(weight_cell(ui.app(), 0)) == doctest::Approx(k.value).epsilon(1e-3));
    }
    // Curve 2, key 1: weight 2 (a caricature) at that key's time.
    REQUIRE(ui.app().set_control("curve", 2).ok());
    REQUIRE(ui.app().set_control("key", 1).ok());
    REQUIRE(ui.app().set_control("key_weight", 2.0).ok());
    const double t1 = keys_of(ui.state(), 1)[1].time;
    REQUIRE(ui.app().set_control("time", t1).ok());
    ui.frames(1);
    CHECK(keys_of(ui.state(), 1)[1].value == 2.0);
    CHECK(weight_cell(ui.app(), 1) == "2.000");
    // A key added between keys keeps the curve's value there; deleting it restores the count.
    const auto before = keys_of(ui.state(), 1);
    const double t = 0.5 * (before[1].time + before[2].time);
    REQUIRE(ui.app().set_control("time", t).ok());
    const double w = evaluate_key_curve(before, t);
    ui.type("k");
    ui.frames(1);
    const auto after = keys_of(ui.state(), 1);
    REQUIRE(after.size() == before.size() + 1);
    CHECK(after[2].time == doctest::Approx(t));
    CHECK(after[2].value == doctest::Approx(w));
    ui.type("x");
    ui.frames(1);
    CHECK(keys_of(ui.state(), 1).size() == before.size());
}

TEST_CASE("blend-shapes: the demo opens on a mixed face, not on the neutral one") {
    UiHarness ui("blend-shapes");
    ui.frames(2);
    CHECK(ui.state()["time"].get<double>() > 0.0);
    std::size_t mixed_in = 0;  // targets with a visible share of the face
    for (std::size_t i = 0; i < 4; ++i) {
        CAPTURE(i);
        std::string cell = weight_cell(ui.app(), i);
        if (const auto minus = cell.find("\u2212"); minus != std::string::npos) cell.replace(minus, 3, "-");
        if (std::abs(splinelab::test::cell_number(cell)) >= 0.3) ++mixed_in;
    }
    CHECK(mixed_in >= 2);
}

TEST_CASE("blend-shapes: dragging moves the chosen shape's points only") {
    UiHarness ui("blend-shapes");
    ui.frames(2);
    const Json before = ui.state();
    auto h = ui.handles();
    REQUIRE(h.size() == before["neutral"].size());
    ui.drag(h[0], h[0] + glm::dvec2(30, 0));
    Json s = ui.state();
    CHECK(vec2(s["neutral"][0]).x > vec2(before["neutral"][0]).x + 0.05);
    CHECK(s["targets"][0]["points"] == before["targets"][0]["points"]);
    REQUIRE(ui.app().set_control("shape", 3).ok());  // target 3: the open mouth
    ui.frames(1);
    h = ui.handles();
    ui.drag(h[5], h[5] + glm::dvec2(0, 30));
    const Json t = ui.state();
    CHECK(vec2(t["targets"][2]["points"][5]).y < vec2(s["targets"][2]["points"][5]).y - 0.05);
    CHECK(t["neutral"] == s["neutral"]);
    CHECK(t["targets"][0]["points"] == s["targets"][0]["points"]);
}

TEST_CASE("blend-shapes: bad documents are refused, naming the field, and the scene is kept") {
    UiHarness ui("blend-shapes");
    const std::string kept = ui.app().state_json();
    const Json neutral = {{0, 0}, {1, 0}, {1, 1}};
    const auto doc = [&](Json targets) {
        return scene_doc("blend-shapes", {{"neutral", neutral}, {"targets", std::move(targets)}});
    };
    const auto r1 = ui.app().set_state_json(doc({{{"points", {{0, 0}, {1, 0}}}, {"keys", {{0, 1}}}}}).dump());
    CHECK(r1.failure().field == "targets[0]");
    CHECK(r1.error().find("one point per neutral point") != std::string::npos);
    CHECK(ui.set_state(doc({{{"points", neutral}, {"keys", {{0, 5}}}}})).find("outside -2 to 3") != std::string::npos);
    CHECK(ui.set_state(doc({{{"points", neutral}, {"keys", {{1, 0}, {0.5, 1}}}}})).find("must increase") != std::string::npos);
    CHECK(ui.set_state(doc(Json::array())).find("1 to 4 targets") != std::string::npos);
    CHECK(ui.app().state_json() == kept);
    // The smallest valid scene: one target, one key.
    CHECK(ui.set_state(doc({{{"name", "up"}, {"points", {{0, 1}, {1, 1}, {1, 2}}}, {"keys", {{0, 0.5}}}}})) == "");
    ui.frames(2);
    CHECK(weight_cell(ui.app(), 0) == "0.500");
}

TEST_CASE("blend-shapes: every preset loads and draws") {
    UiHarness ui("blend-shapes");
    for (const auto& p : demo_info("blend-shapes").presets) {
        CAPTURE(p.name);
        REQUIRE(ui.set_state(scene_doc("blend-shapes", p.fields)) == "");
        ui.frames(2);
    }
}
