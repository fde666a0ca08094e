// The camera-path scene's flight (core/state/scenes/camera_flight): on a
// straight, evenly spaced path the length is the distance, arc-length timing
// at half the time is half the way, and a rule that keeps a constant frame
// turns the camera by nothing while Frenet has no frame at all.
#include <doctest/doctest.h>

#include "state/scenes/camera_flight.hpp"

using namespace splinelab;
using namespace splinelab::state;

TEST_CASE("camera flight: a straight path is flown at its length, without turning") {
    CameraPathScene s;
    s.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
    s.orientations.assign(4, glm::dvec3(0.0));
    const auto flight = camera::Flight::build(s);
    REQUIRE(flight.ok());
    CHECK(flight->length() == doctest::Approx(3.0).epsilon(1e-9));
    const double half = flight->u_at(0.5, FlightTiming::ArcLength);
    CHECK(flight->path().path().position(half).x == doctest::Approx(1.5).epsilon(1e-7));
    CHECK(flight->u_at(1.0, FlightTiming::Uniform) == doctest::Approx(flight->path().end()));
    const auto& stats = flight->stats();
    CHECK(stats[std::size_t(OrientationMode::Slerp)].total_turn == doctest::Approx(0.0));
    CHECK(stats[std::size_t(OrientationMode::Frenet)].undefined == camera::kMeasureSteps);
    CHECK(stats[std::size_t(OrientationMode::Slerp)].rate.size() == std::size_t(camera::kMeasureSteps));
    CHECK(flight->stations(4).size() == 4);
}
