// A curve document read for a page, which draws in the plane: a 3D scene
// (docs/state-format.md, "Points") loads with its z coordinates dropped. The
// verdict and the message are those of parse_curve_scene<glm::dvec3>, the
// CLI's reading, without the 3D readers in a page's module: each point and
// vector is checked as that reader checks it, then read in 2D.
#pragma once

#include <string>
#include <vector>

#include "curve_scene.hpp"

namespace splinelab::state {

Result<CurveScene<glm::dvec2>> parse_curve_scene_in_the_plane(const SceneDocument& doc,
                                                              const std::vector<std::string>& extra_fields = {});

}  // namespace splinelab::state
