// Drawing a timed motion (math/keyframe_motion.hpp), for the keyframe demo and
// the IK demo's goal path: the path, the trail of the last moments, the
// velocity and acceleration arrows at one scale for the whole motion, and the
// panel's plots of |v| and |a| over time.
#pragma once

#include "math/keyframe_motion.hpp"
#include "ui/canvas.hpp"

namespace splinelab::ui::motion {

// The motion's path over its whole domain as one polyline of `samples` points.
void draw_path(Canvas& canvas, const anim::KeyframeMotion& motion, ImU32 color, float width, int samples);
// The last fifth of the duration before `time`, fading out towards the past.
void draw_trail(Canvas& canvas, const anim::MotionTable& table, double time, double duration);
// `value` (v or a) as an arrow from `at`, named `name`; `largest` (the
// fastest moment, or the largest acceleration) is 110 pixels long.
void draw_vector(Canvas& canvas, glm::dvec2 at, glm::dvec2 value, double largest, ImU32 color, const char* name);
// The panel's readout at `time`: u, the plots of |v(t)| and |a(t)| with their
// values now, and why the velocity jumps where it does. `requested` is the
// scene's timing, which a path without length replaces by uniform timing.
void motion_plots(const Canvas& canvas, const anim::KeyframeMotion& motion, const anim::MotionTable& table, double time,
                  anim::Timing requested);

}  // namespace splinelab::ui::motion
