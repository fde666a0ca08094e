#include <algorithm>

#include "demo.hpp"

namespace splinelab::ui {

DemoRegistry& DemoRegistry::instance() {
    // A function-local static: registration runs during static initialisation
    // of the demo files, in an order we do not control.
    static DemoRegistry registry;
    return registry;
}

void DemoRegistry::add(DemoInfo info, int order) { entries_.push_back({std::move(info), order}); }

const DemoInfo* DemoRegistry::find(const std::string& id) const {
    for (const auto& e : entries_)
        if (e.info.id == id) return &e.info;
    return nullptr;
}

std::vector<const DemoInfo*> DemoRegistry::list() const {
    std::vector<const Entry*> sorted;
    for (const auto& e : entries_) sorted.push_back(&e);
    std::stable_sort(sorted.begin(), sorted.end(), [](const Entry* a, const Entry* b) { return a->order < b->order; });
    std::vector<const DemoInfo*> out;
    for (const Entry* e : sorted) out.push_back(&e->info);
    return out;
}

}  // namespace splinelab::ui
