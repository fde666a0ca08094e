// The self-crossing test behind no_self_loop: its grid of cells against the
// direct test of every pair of edges, and on subdivision polygons.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "exercise/polyline_crossing.hpp"
#include "exercise_check_helpers.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using namespace splinelab::test;

namespace {

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// Every pair of non-adjacent edges, each end strictly on either side.
std::size_t first_crossing_by_pairs(const std::vector<glm::dvec2>& p) {
    const std::size_t edges = p.size() - 1;
    std::size_t first = exercise::checks::kNoCrossing;
    for (std::size_t i = 0; i < edges; ++i)
        for (std::size_t j = i + 2; j < edges; ++j) {
            const double d1 = cross(p[i + 1] - p[i], p[j] - p[i]), d2 = cross(p[i + 1] - p[i], p[j + 1] - p[i]);
            const double d3 = cross(p[j + 1] - p[j], p[i] - p[j]), d4 = cross(p[j + 1] - p[j], p[i + 1] - p[j]);
            if (d1 * d2 < 0.0 && d3 * d4 < 0.0) first = std::min(first, i);
        }
    return first;
}

}  // namespace

TEST_CASE("the grid finds the same first crossing as every pair") {
    int crossed = 0;
    for (unsigned seed = 1; seed <= 40; ++seed) {
        // Random walks: the odd ones wander and cross themselves, the even
        // ones drift to the right and mostly do not.
        const auto steps = random_points<glm::dvec2>(20 + seed * 5, seed);
        const glm::dvec2 drift = seed % 2 ? glm::dvec2(0.0) : glm::dvec2(1.0, 0.0);
        std::vector<glm::dvec2> walk = {glm::dvec2(0.0)};
        for (const auto& s : steps) walk.push_back(walk.back() + s + drift);
        CAPTURE(seed);
        const std::size_t first = first_crossing_by_pairs(walk);
        CHECK(exercise::checks::first_crossing_edge(walk, false) == first);
        crossed += first != exercise::checks::kNoCrossing ? 1 : 0;
    }
    CHECK(crossed > 5);
    CHECK(crossed < 35);
}

TEST_CASE("a figure eight crosses itself, a square does not, and its closing edge is no crossing") {
    using exercise::checks::first_crossing_edge;
    CHECK(first_crossing_edge({{0, 0}, {2, 2}, {2, 0}, {0, 2}, {0, 0}}, true) == 0);
    CHECK(first_crossing_edge({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}, true) == exercise::checks::kNoCrossing);
    CHECK(first_crossing_edge({{0, 0}, {1, 0}}, false) == exercise::checks::kNoCrossing);
}

TEST_CASE("no_self_loop on a refined polygon, one segment however many edges") {
    const auto eight = scene_of(R"({"version": 1, "demo": "subdivision", "scheme": "chaikin", "levels": 6,
        "points": [[0, 0], [4, 2], [4, 0], [0, 2]], "closed": true})");
    const auto r = check_on(eight, R"({"check": "no_self_loop"})");
    CHECK_FALSE(r.pass);
    CHECK(r.feedback.rfind("Segment 1 crosses itself", 0) == 0);
    CHECK(check_error(eight, R"({"check": "no_self_loop", "segment": 2})").field == "segment");
    // 400 points refined 8 times: 102400 edges, compared cell by cell.
    std::string circle;
    for (int k = 0; k < 400; ++k)
        circle += (k ? ", [" : "[") + std::to_string(std::cos(k * 0.0157079632679)) + ", " +
                  std::to_string(std::sin(k * 0.0157079632679)) + "]";
    const auto ring = scene_of(R"({"version": 1, "demo": "subdivision", "scheme": "chaikin", "levels": 8, "closed": true, "points": [)" +
                               circle + "]}");
    CHECK(check_on(ring, R"({"check": "no_self_loop"})").pass);
}
