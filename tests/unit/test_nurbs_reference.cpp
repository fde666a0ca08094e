// The nurbs format's "reference" conic (core/state/scenes/nurbs_reference):
// written and read back the same, refused with the field named when it is
// malformed, and a curve's error against it: zero (to rounding) for the
// exact rational quarter circle, the radial gap for a curve off the circle.
#include <doctest/doctest.h>

#include <cmath>

#include "state/scenes/nurbs_reference.hpp"

using namespace splinelab;
using namespace splinelab::state;

TEST_CASE("nurbs reference: the conic round-trips, a bad one is refused naming \"reference\"") {
    const Conic c{{1, 2}, {3, 0}, {0, 1.5}};
    const auto back = read_reference({{"reference", conic_json(c)}});
    REQUIRE(back.ok());
    REQUIRE(back->has_value());
    CHECK((*back)->center == c.center);
    CHECK((*back)->axis_u == c.axis_u);
    CHECK((*back)->axis_v == c.axis_v);
    CHECK_FALSE(read_reference(Json::object()).value().has_value());  // the field is optional
    const auto parallel = read_reference({{"reference", conic_json({{0, 0}, {1, 0}, {2, 0}})}});
    REQUIRE_FALSE(parallel.ok());
    CHECK(parallel.failure().code == ErrorCode::singular);
    CHECK(parallel.failure().field == "reference");
    Json extra = conic_json(c);
    extra["radius"] = 1;
    CHECK(read_reference({{"reference", extra}}).failure().code == ErrorCode::unknown_field);
}

TEST_CASE("nurbs reference: the rational quarter circle has no error, a circle of radius 1.1 has 0.1") {
    const double w = std::sqrt(0.5);  // the middle weight of a 90-degree arc: cos 45°
    const auto kv = KnotVector::open_uniform(2, 3).value();
    const auto exact = NurbsCurve<glm::dvec2>::create({{1, 0}, {1, 1}, {0, 1}}, {1, w, 1}, kv).value();
    const Conic unit{{0, 0}, {1, 0}, {0, 1}};
    CHECK(is_circle(unit));
    CHECK(conic_error(exact, unit) < 1e-14);
    const Conic larger{{0, 0}, {1.1, 0}, {0, 1.1}};
    // In units of the radius 1.1: | 1/1.1 - 1 | * 1.1 = 0.1.
    CHECK(conic_error(exact, larger) == doctest::Approx(0.1).epsilon(1e-9));
    CHECK_FALSE(is_circle({{0, 0}, {2, 0}, {0, 1}}));
}
