// Drawing 3D geometry on the 2D canvas through an orbit camera: the canvas's
// world coordinates are the camera's image plane (orbit_camera.hpp), so a
// projected point is drawn like any 2D point. Shaded meshes are painted back
// to front (painter's algorithm) with two-sided Lambert lighting.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "math/bezier_surface.hpp"
#include "canvas.hpp"
#include "math/orbit_camera.hpp"

namespace splinelab::ui::view3d {

// Samples of a curve in space (an iso line) on [0, 1].
template <class Curve>
std::vector<glm::dvec3> sample3(const Curve& curve, int samples) {
    std::vector<glm::dvec3> out;
    for (int s = 0; s <= samples; ++s) out.push_back(curve.evaluate(double(s) / samples));
    return out;
}

// The points as the canvas draws them: their projections on the image plane
// (behind the eye too, so the indices stay those of `points`).
std::vector<glm::dvec2> projected(const OrbitCamera& camera, const std::vector<glm::dvec3>& points);

// A 3D polyline, projected; segments with an end behind the eye are dropped.
void polyline3(Canvas& canvas, const OrbitCamera& camera, const std::vector<glm::dvec3>& points, ImU32 color,
               float width, bool dashed = false);
// An arrow with a name at its tip; nothing if an end is behind the eye.
void arrow3(Canvas& canvas, const OrbitCamera& camera, glm::dvec3 from, glm::dvec3 to, ImU32 color, const char* name);
// The mesh's triangles (index triples), farthest first, lit from above and to
// the left of the eye; the front in series colour 0, the back in 1.
void draw_shaded_mesh(Canvas& canvas, const OrbitCamera& camera, const SurfaceTessellation& mesh,
                      const std::vector<std::uint32_t>& triangles);

}  // namespace splinelab::ui::view3d
