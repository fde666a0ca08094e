// Blend shapes and key curves: zero weights give the neutral shape, a unit
// weight gives its target, the mix is linear in the weights, mismatched
// sizes are refused, and a key curve passes through its keys (C1 there).
#include <doctest/doctest.h>

#include "math/blend_shapes.hpp"
#include "math/key_curve.hpp"
#include "test_helpers.hpp"

using namespace splinelab;

namespace {

double largest_gap(const std::vector<glm::dvec2>& a, const std::vector<glm::dvec2>& b) {
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, glm::length(a[i] - b[i]));
    return d;
}

}  // namespace

TEST_CASE("blend shapes: zero weights are the neutral shape, a unit weight is the target, the mix is linear") {
    const auto neutral = test::random_points<glm::dvec2>(40, 1);
    const std::vector<std::vector<glm::dvec2>> targets = {test::random_points<glm::dvec2>(40, 2),
                                                          test::random_points<glm::dvec2>(40, 3),
                                                          test::random_points<glm::dvec2>(40, 4)};
    CHECK(blend_shapes(neutral, targets, {0, 0, 0}).value() == neutral);
    for (std::size_t i = 0; i < targets.size(); ++i) {
        std::vector<double> w(3, 0.0);
        w[i] = 1.0;
        CHECK(largest_gap(blend_shapes(neutral, targets, w).value(), targets[i]) < 1e-15);
    }
    // Linearity of the offsets from neutral: mix(a u + b v) - n = a (mix(u) - n) + b (mix(v) - n).
    const std::vector<double> u{0.3, -0.7, 1.4}, v{2.0, 0.5, -1.1};
    const double a = 0.6, b = -1.7;
    const auto mu = blend_shapes(neutral, targets, u).value();
    const auto mv = blend_shapes(neutral, targets, v).value();
    std::vector<double> uv(3);
    for (std::size_t i = 0; i < 3; ++i) uv[i] = a * u[i] + b * v[i];
    const auto muv = blend_shapes(neutral, targets, uv).value();
    for (std::size_t k = 0; k < neutral.size(); ++k) {
        const glm::dvec2 expected = a * (mu[k] - neutral[k]) + b * (mv[k] - neutral[k]);
        CHECK(glm::length((muv[k] - neutral[k]) - expected) < 1e-13);
    }
    // A weight of 2 doubles the offset: exaggeration.
    const auto twice = blend_shapes(neutral, targets, {2, 0, 0}).value();
    for (std::size_t k = 0; k < neutral.size(); ++k)
        CHECK(glm::length((twice[k] - neutral[k]) - 2.0 * (targets[0][k] - neutral[k])) < 1e-14);
    CHECK_FALSE(blend_shapes(neutral, targets, {1, 0}).ok());
    CHECK_FALSE(blend_shapes(neutral, {{{0, 0}}}, {1}).ok());
}

TEST_CASE("a key curve passes through its keys, is C1 there, and holds its end values") {
    const std::vector<CurveKey> keys = {{0.0, 0.0}, {0.7, 1.0}, {1.1, 0.2}, {2.5, 1.5}, {4.0, -0.4}};
    for (const auto& k : keys) CHECK(evaluate_key_curve(keys, k.time) == doctest::Approx(k.value).epsilon(1e-15));
    constexpr double h = 1e-7;
    for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
        const double t = keys[i].time;
        const double left = (evaluate_key_curve(keys, t) - evaluate_key_curve(keys, t - h)) / h;
        const double right = (evaluate_key_curve(keys, t + h) - evaluate_key_curve(keys, t)) / h;
        const double catmull_rom = (keys[i + 1].value - keys[i - 1].value) / (keys[i + 1].time - keys[i - 1].time);
        CHECK(left == doctest::Approx(catmull_rom).epsilon(1e-5));
        CHECK(right == doctest::Approx(catmull_rom).epsilon(1e-5));
    }
    CHECK(evaluate_key_curve(keys, -1.0) == 0.0);
    CHECK(evaluate_key_curve(keys, 9.0) == -0.4);
    CHECK(evaluate_key_curve({{1.0, 0.25}}, 3.0) == 0.25);
    // Keyed poses interpolate each component with the same curve.
    const std::vector<KeyedPose> poses = {{0.0, {0.0, 10.0}}, {1.0, {1.0, 20.0}}, {3.0, {0.5, -5.0}}};
    const auto at = evaluate_keyed_poses(poses, 1.8);
    CHECK(at[0] == evaluate_key_curve(pose_component(poses, 0), 1.8));
    CHECK(at[1] == evaluate_key_curve(pose_component(poses, 1), 1.8));
    CHECK(evaluate_keyed_poses(poses, 1.0) == std::vector<double>{1.0, 20.0});
}
