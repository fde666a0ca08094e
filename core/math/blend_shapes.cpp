#include "blend_shapes.hpp"

#include <string>

#include "i18n/translate.hpp"

namespace splinelab {

Result<std::vector<glm::dvec2>> blend_shapes(const std::vector<glm::dvec2>& neutral,
                                             const std::vector<std::vector<glm::dvec2>>& targets,
                                             const std::vector<double>& weights) {
    if (weights.size() != targets.size())
        return make_error(ErrorCode::invalid, {}, N_("one weight per target is needed: {targets} targets, {count} weights"),
                          {{"targets", std::to_string(targets.size())}, {"count", std::to_string(weights.size())}});
    for (std::size_t i = 0; i < targets.size(); ++i)
        if (targets[i].size() != neutral.size())
            return make_error(ErrorCode::invalid, {}, N_("target {index} has {count} points, the neutral shape {neutral}"),
                              {{"index", std::to_string(i)}, {"count", std::to_string(targets[i].size())},
                               {"neutral", std::to_string(neutral.size())}});
    std::vector<glm::dvec2> mix = neutral;
    for (std::size_t i = 0; i < targets.size(); ++i)
        for (std::size_t k = 0; k < mix.size(); ++k) mix[k] += weights[i] * (targets[i][k] - neutral[k]);
    return mix;
}

}  // namespace splinelab
