// The animation lecture's checks: speed under a timing, the camera's up
// vector, IK reach within limits, skinned area, a keyed blend weight; and
// the surface point, normal and the forward-difference walk.
#include <doctest/doctest.h>

#include <cmath>

#include <glm/gtc/constants.hpp>

#include "exercise/check_kinds.hpp"
#include "exercise_check_helpers.hpp"

using namespace splinelab;
using namespace splinelab::test;

TEST_CASE("speed_variation: arc-length timing is constant, uniform timing of uneven keys is not") {
    // Keys 1 and 2 apart on a line: uniform timing gives each half of the
    // time, so the speeds are 2/T and 4/T around the mean 3/T: off by 1/3.
    const auto uniform = scene_of(R"({"version": 1, "demo": "animation", "points": [[0, 0], [1, 0], [3, 0]],
        "interpolation": "linear", "timing": "uniform", "duration": 6})");
    const auto off = check_on(uniform, R"({"check": "speed_variation", "tolerance": 0.02})");
    CHECK_FALSE(off.pass);
    CHECK(off.measured == doctest::Approx(1.0 / 3.0).epsilon(1e-9));
    CHECK(off.measured_text == "33.3%");
    CHECK(contains(off.feedback, "A constant speed needs time spread over the path by arc length."));
    const auto even = scene_of(R"({"version": 1, "demo": "animation", "points": [[0, 0], [1, 0], [3, 0]],
        "interpolation": "linear", "timing": "arc-length", "duration": 6})");
    const auto steady = check_on(even, R"({"check": "speed_variation", "tolerance": 0.001})");
    CHECK(steady.pass);
    CHECK(steady.measured < 1e-6);
    CHECK(check_error(even, R"({"check": "speed_variation"})").field == "tolerance");
}

TEST_CASE("camera_up: Frenet flips at an inflection, rotation-minimizing does not") {
    const std::string s_curve = R"("points": [[-3, 0, 0], [-1, 1, 0], [1, -1, 0], [3, 0, 0]])";
    const auto frenet = scene_of(R"({"version": 1, "demo": "camera-path", )" + s_curve + R"(, "orientation": "frenet"})");
    const auto flip = check_on(frenet, R"({"check": "camera_up"})");
    CHECK_FALSE(flip.pass);
    CHECK(flip.measured > 90.0);
    CHECK(contains(flip.feedback, "it flips"));
    const auto rmf = scene_of(R"({"version": 1, "demo": "camera-path", )" + s_curve + R"(, "orientation": "rotation-minimizing"})");
    const auto smooth = check_on(rmf, R"({"check": "camera_up", "max_step": 5})");
    CHECK(smooth.pass);
    CHECK(smooth.measured < 5.0);
}

TEST_CASE("ik_reached: the end effector of the scene's angles against the goal") {
    // Links 1 and 1 at 90° and 0°: the end effector is (0, 2).
    const std::string chain = R"("links": [{"length": 1, "min": -120, "max": 120}, {"length": 1, "min": -120, "max": 120}],
        "angles": [90, 0])";
    const auto reached = scene_of(R"({"version": 1, "demo": "inverse-kinematics", )" + chain + R"(, "goal": [0, 2]})");
    const auto r = check_on(reached, R"({"check": "ik_reached", "tolerance": 1e-9})");
    CHECK(r.pass);
    CHECK(r.measured < 1e-12);
    const auto short_of = scene_of(R"({"version": 1, "demo": "inverse-kinematics", )" + chain + R"(, "goal": [0, 1.5]})");
    const auto miss = check_on(short_of, R"({"check": "ik_reached", "tolerance": 0.01})");
    CHECK_FALSE(miss.pass);
    CHECK(miss.measured == doctest::Approx(0.5));
    const auto beyond = scene_of(R"({"version": 1, "demo": "inverse-kinematics", )" + chain + R"(, "goal": [0, 3]})");
    CHECK(contains(check_on(beyond, R"({"check": "ik_reached", "tolerance": 0.01})").feedback,
                   "The goal is 3 from the base, beyond the chain's reach of 2: no pose reaches it."));
}

TEST_CASE("area_kept: a rigid pose keeps the area, linear blending loses it at a bend") {
    const std::string arm = R"("version": 1, "demo": "skinning", "lengths": [3, 3], "duration": 4)";
    const auto rigid = scene_of("{" + arm + R"(, "keys": [{"time": 0, "angles": [90, 0]}]})");
    const auto kept = check_on(rigid, R"({"check": "area_kept", "share": 1})");
    CHECK(kept.pass);
    CHECK(kept.measured == doctest::Approx(1.0).epsilon(1e-12));
    const std::string bend = R"(, "keys": [{"time": 0, "angles": [0, 0]}, {"time": 2, "angles": [0, 130]}, {"time": 4, "angles": [0, 0]}])";
    const auto lbs = check_on(scene_of("{" + arm + bend + R"(, "method": "linear"})"), R"({"check": "area_kept", "share": 0.95})");
    const auto dq = check_on(scene_of("{" + arm + bend + R"(, "method": "dual-quaternion"})"), R"({"check": "area_kept", "share": 0.95})");
    CHECK_FALSE(lbs.pass);
    CHECK(lbs.measured < dq.measured);
    CHECK(contains(lbs.feedback, "Linear blending averages the bones' positions"));
    // The strip at rest is a rectangle: the arm's length by twice the half-width.
    state::SkinningScene rest;
    rest.lengths = {3.0, 2.0};
    rest.width = 0.4;
    CHECK(state::skinned_strip(rest).rest_area == doctest::Approx(5.0 * 0.8).epsilon(1e-12));
    // At the rest pose alone nothing has moved.
    CHECK(check_on(scene_of("{" + arm + bend + "}"), R"({"check": "area_kept", "share": 1, "time": 0})").measured ==
          doctest::Approx(1.0).epsilon(1e-12));
}

TEST_CASE("blend_weight: the keyed weight at a time, by name or index") {
    const auto face = scene_of(R"({"version": 1, "demo": "blend-shapes", "neutral": [[0, 0], [1, 0]],
        "targets": [{"name": "smile", "points": [[0, 1], [1, 1]], "keys": [[0, 0], [1, 1], [2, 0]]}], "duration": 2})");
    CHECK(check_on(face, R"({"check": "blend_weight", "target": "smile", "time": 1, "equals": 1, "tolerance": 1e-12})").pass);
    const auto low = check_on(face, R"({"check": "blend_weight", "target": 0, "time": 0, "at_least": 0.5})");
    CHECK_FALSE(low.pass);
    CHECK(low.feedback == "The weight of \"smile\" at 0 s is 0. The goal needs at least 0.5.");
    CHECK(measure_on(face, R"({"measure": "blend_weight", "target": "smile", "time": 2})") == 0.0);
    CHECK(check_error(face, R"({"check": "blend_weight", "target": "frown", "time": 1, "at_least": 0})").field == "target");
}

TEST_CASE("surface_point and surface_normal of the bump patch") {
    // Bernstein weights at 1/2 are 1/8, 3/8, 3/8, 1/8: the four raised inner
    // points (z = 1.6) give z = 4 (3/8)^2 1.6 = 0.9 at the centre, where the
    // symmetric patch's normal is +z.
    const auto bump = scene_of(R"({"version": 1, "demo": "surface", "net": [
        [[-1.5, -1.5, 0], [-1.5, -0.5, 0], [-1.5, 0.5, 0], [-1.5, 1.5, 0]],
        [[-0.5, -1.5, 0], [-0.5, -0.5, 1.6], [-0.5, 0.5, 1.6], [-0.5, 1.5, 0]],
        [[0.5, -1.5, 0], [0.5, -0.5, 1.6], [0.5, 0.5, 1.6], [0.5, 1.5, 0]],
        [[1.5, -1.5, 0], [1.5, -0.5, 0], [1.5, 0.5, 0], [1.5, 1.5, 0]]]})");
    CHECK(check_on(bump, R"({"check": "surface_point", "u": 0.5, "v": 0.5, "target": [0, 0, 0.9], "tolerance": 1e-12})").pass);
    const auto low = check_on(bump, R"({"check": "surface_point", "u": 0.5, "v": 0.5, "target": [0, 0, 1], "tolerance": 0.05})");
    CHECK_FALSE(low.pass);
    CHECK(low.measured == doctest::Approx(0.1));
    CHECK(check_on(bump, R"({"check": "surface_normal", "u": 0.5, "v": 0.5, "direction": [0, 0, -1]})").pass);
    const auto side = check_on(bump, R"({"check": "surface_normal", "u": 0.5, "v": 0.5, "direction": [1, 0, 1]})");
    CHECK_FALSE(side.pass);
    CHECK(side.measured == doctest::Approx(45.0));
}

TEST_CASE("walk_error: the walk in double ends on C(1), in float it drifts") {
    const std::string cubic = R"("version": 1, "demo": "forward-differencing", "points": [[-3, -1.5], [-2, 1.5], [1, 2], [3, -1]])";
    const auto exact = check_on(scene_of("{" + cubic + R"(, "steps": 10})"), R"({"check": "walk_error", "at_most": 1e-9})");
    CHECK(exact.pass);
    const auto drift = check_on(scene_of("{" + cubic + R"(, "steps": 10000, "precision": "float"})"),
                                R"({"check": "walk_error", "at_most": 1e-9})");
    CHECK_FALSE(drift.pass);
    CHECK(drift.measured > 100.0 * exact.measured);
}

TEST_CASE("ik_reached fails an angle beyond its joint's limit, even at the goal") {
    // The state reader refuses such angles; the check holds on its own too.
    exercise::SceneParts parts;
    parts.demo = "inverse-kinematics";
    state::InverseKinematicsDoc doc;
    doc.scene.links = {{1.0, -90.0, 90.0}, {1.0, -90.0, 90.0}};
    doc.scene.angles = {120.0, 0.0};
    doc.scene.goal = {2.0 * std::cos(120.0 * glm::pi<double>() / 180.0), 2.0 * std::sin(120.0 * glm::pi<double>() / 180.0)};
    parts.ik = doc;
    const auto r = exercise::checks::ik_reached(json(R"({"check": "ik_reached", "tolerance": 0.01})"), parts);
    REQUIRE(r.ok());
    CHECK_FALSE(r->pass);
    CHECK(r->measured < 1e-12);
    CHECK(r->feedback == "Joint 1's angle is 120.0\u00b0, outside its limits from \u221290.0\u00b0 to 90.0\u00b0. "
                         "The pose must keep every joint within its limits.");
}
