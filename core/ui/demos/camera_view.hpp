// Drawing for the camera-path demo: a camera's frame and frustum in the
// orbit view, and the inset that shows the scene through the flying camera
// (a pinhole at the pose: image x = f·(p·right)/(p·forward), y likewise with
// up, f = cot of half the horizontal field of view).
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "math/camera_path.hpp"
#include "ui/canvas.hpp"
#include "math/orbit_camera.hpp"

namespace splinelab::ui::camera {

// What both views show besides the frames: the path, posts from the ground
// up to each key, and a ground grid at height ground_z.
struct World {
    std::vector<glm::dvec3> path;
    std::vector<glm::dvec3> keys;
    double ground_z = 0.0;
    glm::dvec2 ground_lo{0.0}, ground_hi{0.0};  // the grid's x-y extent, at whole units
};

// Aims the orbit view at the middle of the points, from far enough to see them all.
void aim_at(OrbitCamera& view, const std::vector<glm::dvec3>& points);

World make_world(std::vector<glm::dvec3> path, std::vector<glm::dvec3> keys);

// The ground grid and the posts, faint, in the orbit view.
void draw_ground(Canvas& canvas, const OrbitCamera& view, const World& world);

// Forward, up and right at a pose, `length` long; named when `labels`.
// An undefined frame (Frenet on a straight part) is drawn dashed and muted.
void draw_frame(Canvas& canvas, const OrbitCamera& view, const CameraPose& pose, double length, bool labels);
// The camera itself: a frustum pyramid along forward with a tick on its up side.
void draw_camera(Canvas& canvas, const OrbitCamera& view, const CameraPose& pose, double size);

// Reference lines of the sky as the camera at `pose` sees them, in the
// inset's image coordinates (x in [-1, 1] across the picture, y up): the
// horizon, circles of elevation 30° and 60°, and meridians every 45° up to the
// zenith. Directions, not points, so they turn with the camera but never move
// with it; each polyline is the part in front of the camera (it may run past
// the picture's edge, which clips it).
struct SkyLine {
    bool horizon = false;
    std::vector<glm::dvec2> image;
};
std::vector<SkyLine> sky_lines(const CameraPose& pose);

// The view through the camera at `pose`, in the lower right of the canvas,
// titled `title`. Returns the inset's rectangle in screen pixels (min, max).
std::pair<glm::dvec2, glm::dvec2> draw_inset(Canvas& canvas, const CameraPose& pose, const World& world,
                                             const std::string& title);

}  // namespace splinelab::ui::camera
