// The camera-path inset keeps its bearings at every pitch: the sky's lines
// (horizon, rings of elevation, meridians) are finite and pass through the
// picture, level and looking straight up, where the ground and the horizon
// are both out of the frame (the loop preset's key 3, nose up).
#include <doctest/doctest.h>

#include <cmath>

#include "math/camera_path.hpp"
#include "ui/demos/camera_view.hpp"

using namespace splinelab;
using splinelab::ui::camera::sky_lines;
using splinelab::ui::camera::SkyLine;

namespace {

// The inset's picture: x in [-1, 1], y within 0.72 of 0 (its aspect ratio).
bool in_picture(const glm::dvec2& p) { return std::abs(p.x) <= 1.0 && std::abs(p.y) <= 0.72; }

bool all_finite(const std::vector<SkyLine>& lines) {
    for (const auto& line : lines)
        for (const auto& p : line.image)
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
    return true;
}

std::size_t lines_in_picture(const std::vector<SkyLine>& lines) {
    std::size_t n = 0;
    for (const auto& line : lines)
        for (const auto& p : line.image)
            if (in_picture(p)) {
                ++n;
                break;
            }
    return n;
}

}  // namespace

TEST_CASE("camera inset: looking straight up, the rings around the zenith and the meridians are in the picture") {
    // Key 3 of the loop: at (3, 0, 3), pitch 90°, so forward is the world's up and the camera's up points back.
    const CameraPose up = pose_from({3, 0, 3}, look_orientation({0, 0, 1}, {-1, 0, 0}));
    REQUIRE(std::abs(up.forward.z - 1.0) < 1e-12);
    const auto lines = sky_lines(up);
    CHECK(all_finite(lines));
    CHECK(lines_in_picture(lines) >= 8);  // the eight meridians meet at the picture's centre
    std::size_t at_centre = 0;
    for (const auto& line : lines)
        for (const auto& p : line.image)
            if (glm::length(p) < 1e-9) {
                ++at_centre;
                break;
            }
    CHECK(at_centre == 8);
    // Rolled about the vertical, the picture turns with the camera: the meridian towards +x
    // (azimuth 0, the way the loop flies in) points down the picture, behind the camera's up.
    bool towards_x_below = false;
    for (const auto& line : lines)
        for (const auto& p : line.image)
            if (in_picture(p) && p.y < -0.3 && std::abs(p.x) < 1e-9) towards_x_below = true;
    CHECK(towards_x_below);
}

TEST_CASE("camera inset: looking level, the horizon crosses the picture's middle") {
    const CameraPose level = pose_from({0, 0, 0}, look_orientation({1, 0, 0}, {0, 0, 1}));
    const auto lines = sky_lines(level);
    CHECK(all_finite(lines));
    bool horizon_at_middle = false;
    for (const auto& line : lines)
        if (line.horizon)
            for (const auto& p : line.image)
                if (in_picture(p) && std::abs(p.y) < 1e-9) horizon_at_middle = true;
    CHECK(horizon_at_middle);
}
