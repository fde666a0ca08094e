// The planar kinematic chain: forward kinematics against the closed form,
// the Jacobian against finite differences, IK round trips (FK of random
// angles gives a goal; both solvers find angles that reach it within 1e-9),
// joint limits kept at every iteration, and an unreachable goal.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "math/kinematic_chain.hpp"

using namespace splinelab;

namespace {

constexpr double kPi = 3.14159265358979323846;

KinematicChain chain_of(std::vector<double> lengths, double limit = kPi) {
    KinematicChain c{{0.5, -0.25}, {}};
    for (double l : lengths) c.links.push_back({l, -limit, limit});
    return c;
}

std::vector<double> random_angles(std::size_t n, double spread, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-spread, spread);
    std::vector<double> a(n);
    for (auto& x : a) x = u(rng);
    return a;
}

}  // namespace

TEST_CASE("forward kinematics: a two-link arm is the closed form") {
    const KinematicChain c = chain_of({2.0, 1.5});
    const double a0 = 0.7, a1 = -1.1;
    const auto joints = forward_kinematics(c, {a0, a1});
    REQUIRE(joints.size() == 3);
    CHECK(joints[0] == c.base);
    const glm::dvec2 e = c.base + 2.0 * glm::dvec2(std::cos(a0), std::sin(a0)) +
                         1.5 * glm::dvec2(std::cos(a0 + a1), std::sin(a0 + a1));
    CHECK(glm::length(joints[2] - e) < 1e-14);
    CHECK(chain_reach(c) == 3.5);
}

TEST_CASE("the Jacobian agrees with central finite differences of forward kinematics") {
    std::mt19937 rng(7);
    for (std::size_t n = 2; n <= 6; ++n) {
        const KinematicChain c = chain_of(std::vector<double>(n, 1.0 + 0.1 * double(n)));
        const auto angles = random_angles(n, 2.0, rng);
        const auto jac = chain_jacobian(c, angles);
        REQUIRE(jac.size() == n);
        constexpr double h = 1e-6;
        for (std::size_t i = 0; i < n; ++i) {
            auto plus = angles, minus = angles;
            plus[i] += h;
            minus[i] -= h;
            const glm::dvec2 fd = (end_effector(c, plus) - end_effector(c, minus)) / (2 * h);
            CAPTURE(n);
            CAPTURE(i);
            CHECK(glm::length(fd - jac[i]) < 1e-8);
        }
    }
}

// Goals at the edge of the reach converge slowly (the Jacobian is singular
// there: a straight chain cannot move along itself), so the round trip uses
// goals at most 95% of the reach from the base.
TEST_CASE("FK/IK round trip: both methods reach goals made by FK within 1e-9") {
    std::mt19937 rng(11);
    for (IkMethod method : {IkMethod::CyclicCoordinateDescent, IkMethod::DampedLeastSquares}) {
        for (std::size_t n = 2; n <= 6; ++n) {
            for (int trial = 0; trial < 8; ++trial) {
                const KinematicChain c = chain_of(std::vector<double>(n, 1.0));
                auto truth = random_angles(n, 1.6, rng);
                while (glm::length(end_effector(c, truth) - c.base) > 0.95 * chain_reach(c))
                    truth = random_angles(n, 1.6, rng);
                const glm::dvec2 goal = end_effector(c, truth);
                IkOptions opt;
                opt.method = method;
                opt.damping = 0.5;
                opt.max_iterations = 5000;
                opt.tolerance = 1e-10;
                const IkResult r = solve_ik(c, std::vector<double>(n, 0.3), goal, opt);
                CAPTURE(int(method));
                CAPTURE(n);
                CAPTURE(trial);
                CHECK(r.converged);
                CHECK(r.residual < 1e-9);
                // The residual reported is the residual of the angles returned.
                CHECK(glm::length(end_effector(c, r.angles) - goal) == doctest::Approx(r.residual).epsilon(1e-6));
                // IK then FK then IK: a solved pose is already a solution.
                const IkResult again = solve_ik(c, r.angles, end_effector(c, r.angles), opt);
                CHECK(again.iterations == 0);
            }
        }
    }
}

TEST_CASE("joint limits hold at every iteration, also when they keep the goal out of reach") {
    KinematicChain c = chain_of({1.0, 1.0, 1.0});
    for (auto& l : c.links) {
        l.min_angle = -0.3;
        l.max_angle = 0.5;
    }
    const glm::dvec2 goal = c.base + glm::dvec2(-1.0, -1.5);  // behind the base: the limits forbid it
    for (IkMethod method : {IkMethod::CyclicCoordinateDescent, IkMethod::DampedLeastSquares}) {
        IkOptions opt;
        opt.method = method;
        std::vector<double> angles{0.4, 0.4, 0.4};
        for (int it = 0; it < 200; ++it) {
            angles = ik_iteration(c, angles, goal, opt);
            for (std::size_t i = 0; i < angles.size(); ++i) {
                CHECK(angles[i] >= c.links[i].min_angle);
                CHECK(angles[i] <= c.links[i].max_angle);
            }
        }
        CHECK(glm::length(end_effector(c, angles) - goal) > 1.0);
    }
    // Angles given outside the limits come back inside; a free joint wraps.
    const auto clamped = clamp_to_limits(c, {2.0, -2.0, 0.1});
    CHECK(clamped == std::vector<double>{0.5, -0.3, 0.1});
    const ChainLink free_joint{1.0, -kPi, kPi};
    CHECK(limit_angle(free_joint, 3 * kPi / 2) == doctest::Approx(-kPi / 2));
    CHECK(limit_angle(free_joint, -kPi / 4) == doctest::Approx(-kPi / 4));
}

TEST_CASE("an unreachable goal: the chain points straight at it and the residual is the shortfall") {
    const KinematicChain c = chain_of({1.0, 0.8, 0.6});
    const glm::dvec2 goal = c.base + glm::dvec2(3.0, 4.0);  // 5 away, reach 2.4
    for (IkMethod method : {IkMethod::CyclicCoordinateDescent, IkMethod::DampedLeastSquares}) {
        IkOptions opt;
        opt.method = method;
        opt.damping = 1.0;  // near the singular straight pose a small lambda overshoots
        opt.max_iterations = 400;
        const IkResult r = solve_ik(c, {0.2, 0.4, -0.3}, goal, opt);
        CHECK_FALSE(r.converged);
        CHECK(r.iterations == 400);
        CHECK(r.residual == doctest::Approx(5.0 - 2.4).epsilon(1e-6));
    }
}
