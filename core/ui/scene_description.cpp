// The table that picks a demo's describer by its registered id: the curve
// families' (curve_description.cpp) for every curve demo, and the one a demo
// with a state format of its own registered (core/ui/demos/*_description.cpp).
#include "scene_description.hpp"

#include "state/curve_scene.hpp"

namespace splinelab::ui {
namespace {

// The describers the linked demos registered (one per page module).
std::vector<std::pair<std::string, SceneDescriber>>& describers() {
    static std::vector<std::pair<std::string, SceneDescriber>> list;
    return list;
}

}  // namespace

DescriberRegistration::DescriberRegistration(const char* demo_id, SceneDescriber describe) {
    describers().emplace_back(demo_id, describe);
}

std::string family_description(const std::string& demo_id, const Demo& demo, const Overlays&) {
    if (state::is_curve_demo(demo_id)) return describe_curve_family(demo_id, demo);
    for (const auto& [id, describe] : describers())
        if (demo_id == id) return describe(demo);
    return {};
}

}  // namespace splinelab::ui
