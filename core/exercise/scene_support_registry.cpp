// The scene supports this build carries (scene_support.hpp): a registry of
// what is linked, filled during static initialisation by the demo files,
// or by use_every_scene_support() at the start of a program.
#include <algorithm>

#include "scene_support_table.hpp"

namespace splinelab::exercise {
namespace {

std::vector<const SceneSupport*>& registered() {
    // A function-local static: the demo files register from their static
    // objects, in an order we do not control.
    static std::vector<const SceneSupport*> supports;
    return supports;
}

}  // namespace

void use_scene_support(const SceneSupport& support) {
    auto& supports = registered();
    if (std::find(supports.begin(), supports.end(), &support) == supports.end()) supports.push_back(&support);
}

const SceneSupport* find_scene_support(const std::string& demo, const state::Json& document) {
    for (const SceneSupport* support : registered()) {
        if (std::find(support->demos.begin(), support->demos.end(), demo) == support->demos.end()) continue;
        const bool space = support->dimension != 0 && state::point_dimension(document) == 3;
        if (support->dimension == 0 || space == (support->dimension == 3)) return support;
    }
    return nullptr;
}

}  // namespace splinelab::exercise
