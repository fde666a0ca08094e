#include "blend_shapes.hpp"

#include <string>

namespace splinelab {

Result<std::vector<glm::dvec2>> blend_shapes(const std::vector<glm::dvec2>& neutral,
                                             const std::vector<std::vector<glm::dvec2>>& targets,
                                             const std::vector<double>& weights) {
    if (weights.size() != targets.size())
        return make_error(ErrorCode::invalid, "one weight per target is needed: " + std::to_string(targets.size()) +
                                                  " targets, " + std::to_string(weights.size()) + " weights");
    for (std::size_t i = 0; i < targets.size(); ++i)
        if (targets[i].size() != neutral.size())
            return make_error(ErrorCode::invalid, "target " + std::to_string(i) + " has " +
                                                      std::to_string(targets[i].size()) + " points, the neutral shape " +
                                                      std::to_string(neutral.size()));
    std::vector<glm::dvec2> mix = neutral;
    for (std::size_t i = 0; i < targets.size(); ++i)
        for (std::size_t k = 0; k < mix.size(); ++k) mix[k] += weights[i] * (targets[i][k] - neutral[k]);
    return mix;
}

}  // namespace splinelab
