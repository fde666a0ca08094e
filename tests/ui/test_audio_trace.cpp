// The audio trace ("hear the curve"): pitch follows the height, pan the
// horizontal position, each joint is marked, and a corner or a curvature
// jump sounds different from a smooth joint.
#include <algorithm>
#include <cmath>

#include <doctest/doctest.h>

#include "math/piecewise_curve.hpp"
#include "ui/audio_trace.hpp"

using namespace splinelab;

namespace {

PiecewiseCurve<glm::dvec2> polyline(const std::vector<glm::dvec2>& p) {
    return piecewise_polyline(p, false).value();
}

// Energy of one channel (0 left, 1 right) over [from, to) seconds.
double energy(const std::vector<float>& stereo, int rate, int channel, double from, double to) {
    double e = 0;
    for (auto f = std::size_t(from * rate); f < std::size_t(to * rate) && 2 * f + 1 < stereo.size(); ++f)
        e += double(stereo[2 * f + std::size_t(channel)]) * stereo[2 * f + std::size_t(channel)];
    return e;
}

}  // namespace

TEST_CASE("audio trace: pitch rises with y, pan goes left to right with x") {
    // A zigzag whose y rises and falls: pitch must follow y's order exactly.
    const auto curve = polyline({{0, 0}, {1, 3}, {2, 1}, {3, 2}});
    const ui::AudioTrace trace = ui::make_audio_trace(curve, {});
    REQUIRE(trace.times.size() == 400);
    for (std::size_t i = 0; i + 1 < trace.times.size(); ++i) {
        const double u0 = curve.begin() + (curve.end() - curve.begin()) * double(i) / 399.0;
        const double u1 = curve.begin() + (curve.end() - curve.begin()) * double(i + 1) / 399.0;
        const glm::dvec2 a = curve.position(u0), b = curve.position(u1);
        if (b.y > a.y + 1e-9) CHECK(trace.pitch_hz[i + 1] > trace.pitch_hz[i]);
        if (b.y < a.y - 1e-9) CHECK(trace.pitch_hz[i + 1] < trace.pitch_hz[i]);
        if (b.x > a.x + 1e-9) CHECK(trace.pan[i + 1] > trace.pan[i]);
    }
    CHECK(trace.pitch_hz.front() == doctest::Approx(220.0));   // the lowest y
    CHECK(*std::max_element(trace.pitch_hz.begin(), trace.pitch_hz.end()) == doctest::Approx(880.0));
    CHECK(trace.pan.front() == doctest::Approx(-1.0));
    CHECK(trace.pan.back() == doctest::Approx(1.0));
}

TEST_CASE("audio trace: a mark at every joint, a corner sounds unlike a smooth joint") {
    // Three unit pieces: joints at a third and two thirds of the time.
    const auto corners = ui::make_audio_trace(polyline({{0, 0}, {1, 1}, {2, 0}, {3, 1}}), {});
    REQUIRE(corners.events.size() == 2);
    CHECK(corners.events[0].time == doctest::Approx(1.0));
    CHECK(corners.events[1].time == doctest::Approx(2.0));
    CHECK(corners.events[0].mark == ui::AudioMark::corner);
    // A straight polyline: C0 and G1 and G2 (no curvature anywhere) at its joints.
    const auto straight = ui::make_audio_trace(polyline({{0, 0}, {1, 1}, {2, 2}}), {});
    REQUIRE(straight.events.size() == 1);
    CHECK(straight.events[0].mark == ui::AudioMark::tick);
    // A line running into a unit circle: the tangent is continuous (C1),
    // the curvature jumps from 0 to 1 (not G2).
    std::vector<CurvePiece<glm::dvec2>> pieces(2);
    pieces[0] = {0.0, 1.0, [](double u) { return JointSide<glm::dvec2>{{u, 0}, {1, 0}, {0, 0}}; }};
    pieces[1] = {1.0, 2.0, [](double u) {
                     const double v = u - 1;
                     return JointSide<glm::dvec2>{{1 + std::sin(v), 1 - std::cos(v)}, {std::cos(v), std::sin(v)},
                                                  {-std::sin(v), std::cos(v)}};
                 }};
    const auto jump = ui::make_audio_trace(PiecewiseCurve<glm::dvec2>::from_pieces(pieces, false).value(), {});
    REQUIRE(jump.events.size() == 1);
    CHECK(jump.events[0].mark == ui::AudioMark::curvature_jump);
}

TEST_CASE("audio trace rendering: the length asked for, and the sound moves from the left to the right") {
    const int rate = 8000;
    const auto trace = ui::make_audio_trace(polyline({{0, 0}, {4, 0.5}}), {});
    const std::vector<float> pcm = ui::render_audio_trace(trace, rate);
    CHECK(pcm.size() == 2 * std::size_t(3 * rate));
    for (float s : pcm) REQUIRE(std::abs(s) <= 1.0f);
    CHECK(energy(pcm, rate, 0, 0.1, 0.6) > 10 * energy(pcm, rate, 1, 0.1, 0.6));
    CHECK(energy(pcm, rate, 1, 2.4, 2.9) > 10 * energy(pcm, rate, 0, 2.4, 2.9));
    CHECK(ui::render_audio_trace(trace, 0).empty());
}
