// Blend shapes (morph targets): a shape is a list of points, and a mix is
// the neutral shape plus weighted offsets towards each target,
//     x = n + sum_i w_i (t_i - n),
// linear in the weights: zero weights give the neutral shape, a single unit
// weight gives that target, and weights outside [0, 1] exaggerate or invert
// it. An animator keys each weight over time (math/key_curve.hpp).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "result.hpp"

namespace splinelab {

// Every target has as many points as the neutral shape, and there is one
// weight per target; otherwise an error.
Result<std::vector<glm::dvec2>> blend_shapes(const std::vector<glm::dvec2>& neutral,
                                             const std::vector<std::vector<glm::dvec2>>& targets,
                                             const std::vector<double>& weights);

}  // namespace splinelab
