// Editing points in 3D through an orbit camera (orbit_camera.hpp): the
// points' projections are the handles of the demo's PointEditor, so picking works as
// in every 2D demo; a dragged point moves in the plane through it parallel
// to the view, or along an axis; dragging empty canvas orbits the camera
// instead of panning, and the wheel changes its distance instead of zooming.
#pragma once

#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "canvas.hpp"
#include "math/orbit_camera.hpp"
#include "point_editor.hpp"

namespace splinelab::ui {

class OrbitDrag {
public:
    // Moves at most the dragged point, its coordinates clamped to ±bound,
    // and only while it stays finite and in front of the camera.
    EditEvents update(Canvas& canvas, PointEditor& editor, OrbitCamera& camera, std::vector<glm::dvec3>& points,
                      double bound, std::optional<glm::dvec3> axis = std::nullopt);

private:
    bool orbiting_ = false;
};

}  // namespace splinelab::ui
