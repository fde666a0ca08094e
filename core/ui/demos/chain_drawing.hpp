// Drawing of joint chains for the inverse-kinematics and skinning demos: the
// links as thick segments with their joints, each limited joint's allowed
// turn as a wedge, keyed poses as faint ghosts with the tip's path, and
// the residuals of a solve.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "math/key_curve.hpp"
#include "math/kinematic_chain.hpp"
#include "ui/canvas.hpp"

namespace splinelab::ui {

// Points on the circle arc about `centre` from angle `from` to `to` (radians).
std::vector<glm::dvec2> arc_points(glm::dvec2 centre, double radius, double from, double to, int segments = 64);

// Links between consecutive joints, the base larger, the tip in the marker colour.
void draw_chain(Canvas& canvas, const std::vector<glm::dvec2>& joints, ImU32 link_color, float width);

// A wedge at each joint with limits narrower than the full circle, about
// the previous link's direction (`angles` in radians).
void draw_joint_limits(Canvas& canvas, const KinematicChain& chain, const std::vector<double>& angles,
                       const std::vector<glm::dvec2>& joints);

// Each keyed pose (angles in degrees) as a faint chain, and the tip's path
// over [0, duration].
void draw_keyed_poses(Canvas& canvas, const KinematicChain& chain, const std::vector<KeyedPose>& poses,
                      double duration);

// The panel plot of log10 |g - e| per iteration of the last IK solve.
void plot_residuals(const Canvas& canvas, const std::vector<double>& residuals);

}  // namespace splinelab::ui
