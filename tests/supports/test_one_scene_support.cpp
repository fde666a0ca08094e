// A build that carries one scene support, as a page module does: the plane
// curve demos' exercises grade, another demo's scene (or a curve in space)
// is refused with words that say where it is graded, and every kind still
// has its name and its error.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "exercise/checks.hpp"
#include "exercise/scene_model.hpp"
#include "exercise/scene_support.hpp"

using namespace splinelab;

namespace {

state::Json json(const std::string& text) { return state::Json::parse(text, nullptr, false); }

const char* const kBezier = R"({"version": 1, "demo": "bezier", "points": [[0, 0], [1, 2], [3, 2], [4, 0]]})";

}  // namespace

TEST_CASE("the curve support grades a curve scene, also when registered twice") {
    exercise::use_scene_support(exercise::curve_scene_support());  // again, after main
    auto scene = exercise::SceneModel::load(json(kBezier));
    REQUIRE(scene.ok());
    auto degree = exercise::run_check(json(R"({"check": "degree", "equals": 3})"), scene.value());
    REQUIRE(degree.ok());
    CHECK(degree->pass);
    auto point = exercise::run_measure(json(R"({"measure": "point", "u": 1, "component": "x"})"), scene.value());
    REQUIRE(point.ok());
    CHECK(point.value() == state::Json(4.0));
}

TEST_CASE("a demo whose support the build lacks is refused, naming its page") {
    auto skinning = exercise::SceneModel::load(json(R"({"version": 1, "demo": "skinning"})"));
    REQUIRE_FALSE(skinning.ok());
    CHECK(skinning.code() == ErrorCode::unknown_demo);
    CHECK(skinning.error() == "exercises on the skinning demo are not part of this page; open them on the skinning page");
    auto space = exercise::SceneModel::load(
        json(R"({"version": 1, "demo": "bezier", "points": [[0, 0, 0], [1, 2, 1], [3, 2, 0], [4, 0, 1]]})"));
    REQUIRE_FALSE(space.ok());
    CHECK(space.error() == "exercises on 3D bezier scenes are not part of this page; the splinelab tool grades them");
    auto unknown = exercise::SceneModel::load(json(R"({"version": 1, "demo": "spirograph"})"));
    REQUIRE_FALSE(unknown.ok());
    CHECK(unknown.error() == "\"demo\" \"spirograph\" is not a demo of Spline Lab");
}

TEST_CASE("every kind keeps its name and the scenes it fits without its support") {
    const auto& kinds = exercise::check_kinds();
    CHECK(std::find(kinds.begin(), kinds.end(), "area_kept") != kinds.end());
    CHECK(std::find(kinds.begin(), kinds.end(), "surface_normal") != kinds.end());
    auto scene = exercise::SceneModel::load(json(kBezier));
    REQUIRE(scene.ok());
    auto area = exercise::run_check(json(R"({"check": "area_kept", "share": 0.9})"), scene.value());
    REQUIRE_FALSE(area.ok());
    CHECK(area.error() == "\"area_kept\" checks a skinning scene, not bezier");
    auto weight = exercise::run_measure(json(R"({"measure": "blend_weight", "target": 0, "time": 0})"), scene.value());
    REQUIRE_FALSE(weight.ok());
    CHECK(weight.error() == "\"blend_weight\" checks a blend-shapes scene, not bezier");
}

// The curve support only, as a curve demo's page registers it.
int main(int argc, char** argv) {
    exercise::use_scene_support(exercise::curve_scene_support());
    return doctest::Context(argc, argv).run();
}
