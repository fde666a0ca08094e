// The blend-shapes demo's face, drawn as strokes of one point list, in a
// neutral pose and in four expressions of our own (smile, raised brows,
// open mouth, closed eyes). Each expression moves the points linearly in
// its amount, so a mix of the targets is itself a face.
#pragma once

#include "state/scenes/blend_shapes.hpp"

namespace splinelab::ui::blend {

// The neutral face, the four targets and their weight keys over `duration`.
state::BlendShapesScene face_scene(double duration);

}  // namespace splinelab::ui::blend
