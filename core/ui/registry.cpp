#include <algorithm>

#include "demo.hpp"

namespace splinelab::ui {

DemoRegistry& DemoRegistry::instance() {
    // A function-local static: registration runs during static initialisation
    // of the demo files, in an order we do not control.
    static DemoRegistry registry;
    return registry;
}

void DemoRegistry::add(std::function<DemoInfo()> describe) {
    pending_.push_back(std::move(describe));
    sorted_ = false;
}

void DemoRegistry::materialize() const {
    if (sorted_) return;
    infos_.clear();
    for (const auto& describe : pending_) infos_.push_back(describe());
    std::stable_sort(infos_.begin(), infos_.end(), [](const DemoInfo& a, const DemoInfo& b) { return a.order < b.order; });
    sorted_ = true;
}

const DemoInfo* DemoRegistry::find(const std::string& id) const {
    materialize();
    for (const auto& info : infos_)
        if (info.id == id) return &info;
    return nullptr;
}

std::vector<const DemoInfo*> DemoRegistry::list() const {
    materialize();
    std::vector<const DemoInfo*> out;
    for (const auto& info : infos_) out.push_back(&info);
    return out;
}

}  // namespace splinelab::ui
