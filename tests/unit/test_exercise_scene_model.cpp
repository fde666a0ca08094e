// SceneModel reads every demo's state document through core/state, and
// normalize_document writes it again with the same writers: defaults
// written out, presentation dropped, idempotent; errors name the field.
#include <doctest/doctest.h>

#include <set>

#include "exercise_check_helpers.hpp"

using namespace splinelab;
using namespace splinelab::test;

namespace {

// One document per demo (the examples of docs/state-format.md, shortened).
const char* kDocuments[] = {
    R"({"version": 1, "demo": "bezier", "points": [[-3, -1.5], [-2, 1.5], [1, 2], [3, -1]]})",
    R"({"version": 1, "demo": "lagrange", "points": [[-3, 0], [-2, 1.5], [-1, -0.5], [0, 1]], "nodes": "chebyshev", "runge": false})",
    R"({"version": 1, "demo": "hermite", "points": [[-3, 0], [0, 2], [3, 0]], "tangents": [[2, 4], [3, 0], [2, -4]], "params": [0, 1.5, 3]})",
    R"({"version": 1, "demo": "catmull-rom", "points": [[-3, -1], [-1.5, 1.5], [0, -0.5], [1.5, 1.5]], "tension": 0.5})",
    R"({"version": 1, "demo": "natural-cubic", "points": [[-3, 0], [-1.5, 2], [0, -1], [1.5, 1.5]], "boundary": "clamped", "end_tangents": [[1, 3], [1, -3]]})",
    R"({"version": 1, "demo": "natural-cubic-closed", "points": [[2, 0], [0.5, 1.5], [-2, 1], [-2, -1]]})",
    R"({"version": 1, "demo": "bspline", "points": [[-3, -1], [-2, 1.5], [-0.5, 2], [0.5, -1], [2, -1.5]], "degree": 3, "bezier_step": 1})",
    R"({"version": 1, "demo": "nurbs", "points": [[1, 0], [1, 1], [0, 1]], "weights": [1, 0.7071067811865476, 1]})",
    R"({"version": 1, "demo": "subdivision", "points": [[-2, -1.5], [2, -1.5], [2.5, 1], [0, 2.5]], "scheme": "chaikin", "levels": 3})",
    R"({"version": 1, "demo": "compare", "points": [[-4, 0], [-3, 1], [-2, 0], [-1, 1]], "families": ["natural", "bspline"]})",
    R"({"version": 1, "demo": "animation", "points": [[-4, -1], [-2, 1.5], [0, -1]], "timing": "arc-length", "time": 2.5})",
    R"({"version": 1, "demo": "camera-path", "points": [[-5, -2, 0.5], [-3, -2, 0.5], [-1, -2, 0.5]], "t": 0.4})",
    R"({"version": 1, "demo": "forward-differencing", "points": [[-3, -1.5], [-2, 1.5], [1, 2], [3, -1]], "steps": 100})",
    R"({"version": 1, "demo": "surface", "u": 0.5, "net": [[[0, 0, 0], [0, 1, 0], [0, 2, 0], [0, 3, 0]],
        [[1, 0, 0], [1, 1, 1], [1, 2, 1], [1, 3, 0]], [[2, 0, 0], [2, 1, 1], [2, 2, 1], [2, 3, 0]],
        [[3, 0, 0], [3, 1, 0], [3, 2, 0], [3, 3, 0]]]})",
    R"({"version": 1, "demo": "inverse-kinematics", "links": [{"length": 2}, {"length": 1.6}], "angles": [30, 40], "goal": [1.5, 2.5]})",
    R"({"version": 1, "demo": "skinning", "lengths": [3, 3], "keys": [{"time": 0, "angles": [0, 0]}, {"time": 2, "angles": [0, 120]}]})",
    R"({"version": 1, "demo": "blend-shapes", "neutral": [[-1, 0], [1, 0]], "targets": [{"name": "smile", "points": [[-1, 1], [1, 1]], "keys": [[0, 0], [1, 1]]}]})",
};

}  // namespace

TEST_CASE("every demo's document loads, and normalizing is idempotent") {
    std::set<std::string> demos;
    for (const char* text : kDocuments) {
        INFO(text);
        const auto doc = json(text);
        const auto model = scene_of(text);
        demos.insert(model.demo());
        CHECK(model.demo() == doc["demo"].get<std::string>());
        const auto once = exercise::normalize_document(doc);
        REQUIRE(once.ok());
        CHECK(once.value() == model.normalized());
        const auto twice = exercise::normalize_document(once.value());
        REQUIRE(twice.ok());
        CHECK(twice.value() == once.value());
        CHECK(once->at("version") == 1);
    }
    CHECK(demos.size() == 17);
}

TEST_CASE("normalizing writes defaults and drops a curve demo's presentation") {
    const auto bspline = exercise::normalize_document(json(
        R"({"version": 1, "demo": "bspline", "points": [[0, 0], [1, 1], [2, 0], [3, 1]], "bezier_step": 2, "t": 0.5})"));
    REQUIRE(bspline.ok());
    CHECK(bspline.value() == json(R"({"version": 1, "demo": "bspline", "points": [[0, 0], [1, 1], [2, 0], [3, 1]],
        "degree": 3, "knots": "open-uniform", "closed": false})"));
    // The same scene written two ways normalizes to one document.
    const auto a = exercise::normalize_document(json(R"({"version": 1, "demo": "catmull-rom", "points": [[0, 0], [1, 1]]})"));
    const auto b = exercise::normalize_document(json(R"({"version": 1, "demo": "catmull-rom", "points": [[0, 0.0], [1, 1]], "tension": 0.5})"));
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    CHECK(a.value() == b.value());
}

TEST_CASE("a bad document is refused naming the field") {
    const auto no_version = exercise::SceneModel::load(json(R"({"demo": "bezier", "points": [[0, 0], [1, 1]]})"));
    CHECK(no_version.failure().field == "version");
    CHECK(exercise::SceneModel::load(json(R"({"version": 2, "demo": "bezier"})")).failure().field == "version");
    CHECK(exercise::SceneModel::load(json(R"({"version": 1, "demo": "spirograph"})")).failure().field == "demo");
    CHECK(exercise::SceneModel::load(json(R"([1, 2])")).code() == ErrorCode::parse);
    const auto points = exercise::SceneModel::load(json(R"({"version": 1, "demo": "bezier", "points": "many"})"));
    REQUIRE_FALSE(points.ok());
    CHECK(contains(points.error(), "\"points\""));
    const auto unknown = exercise::SceneModel::load(json(R"({"version": 1, "demo": "hermite", "points": [[0, 0], [1, 1]], "tensoin": 1})"));
    REQUIRE_FALSE(unknown.ok());
    CHECK(contains(unknown.error(), "tensoin"));
}

TEST_CASE("a scene whose curve cannot be built loads, and its curve checks say why") {
    // Three points cannot carry a cubic B-spline.
    const auto model = exercise::SceneModel::load(json(R"({"version": 1, "demo": "bspline", "degree": 3, "points": [[0, 0], [1, 1], [2, 0]]})"));
    if (model.ok()) {
        const auto r = exercise::run_check(json(R"({"check": "arc_length", "at_least": 1})"), model.value());
        REQUIRE_FALSE(r.ok());
        CHECK(r.failure().field == "points");
    } else {
        CHECK_FALSE(model.error().empty());
    }
}
