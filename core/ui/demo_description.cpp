// The generic parts of a demo's accessible description: handle names and
// roles from the declared groups, and the sentences every demo starts from.
#include <cmath>

#include "demo.hpp"
#include "description.hpp"
#include "scene_description.hpp"

namespace splinelab::ui {

std::pair<const HandleGroup*, std::size_t> Demo::handle_group(std::size_t i, const Overlays& overlays) const {
    std::size_t first = 0;
    for (std::size_t g = 0; g < handle_groups_.size(); ++g) {
        const HandleGroup& group = handle_groups_[g];
        const bool last = g + 1 == handle_groups_.size() || !group.count;
        const std::size_t n = last ? std::size_t(-1) : group.count(overlays);
        if (i - first < n) return {&group, i - first};
        first += n;
    }
    return {nullptr, i};
}

std::string Demo::handle_name(std::size_t i, const Overlays& overlays) const {
    const auto [group, k] = handle_group(i, overlays);
    return (group ? group->prefix : std::string("P")) + std::to_string(k);
}

std::string Demo::handle_role(std::size_t i, const Overlays& overlays) const {
    const auto [group, k] = handle_group(i, overlays);
    (void)k;
    return group ? group->role : std::string("control point");
}

std::string Demo::scene_sentences(const Overlays& overlays, const std::string& demo_id) const {
    std::string own = describe_scene(overlays);
    return own.empty() ? family_description(demo_id, *this, overlays) : own;
}

std::string Demo::describe(const Overlays& overlays, const std::string& demo_id) const {
    const std::vector<glm::dvec2> points = handles(overlays);
    std::string out;
    // "4 control points and 4 tangent handles, from P0 (..) to P3 (..)."
    std::size_t first_group_size = 0;
    std::string counts;
    for (std::size_t i = 0; i < points.size();) {
        const std::string role = handle_role(i, overlays);
        std::size_t n = 0;
        while (i < points.size() && handle_role(i, overlays) == role) ++i, ++n;
        if (first_group_size == 0) first_group_size = n;
        counts += (counts.empty() ? "" : " and ") + counted(n, role);
    }
    if (points.empty()) out = "No points yet.";
    else if (first_group_size == 1) out = counts + ", " + handle_name(0, overlays) + " at " + spoken_point(points[0]) + ".";
    else
        out = counts + ", from " + handle_name(0, overlays) + " " + spoken_point(points[0]) + " to " +
              handle_name(first_group_size - 1, overlays) + " " + spoken_point(points[first_group_size - 1]) + ".";
    if (const std::string scene = scene_sentences(overlays, demo_id); !scene.empty()) out += " " + scene;
    if (const Control* t = parameter_control()) {
        const double v = t->get();
        const std::string name = t->spec.label;
        const auto curve = traced_curve();
        const ControlRange r = t->current_range();
        const bool same_domain = curve && std::abs(curve->begin() - r.min) < 1e-9 && std::abs(curve->end() - r.max) < 1e-9;
        if (same_domain) out += " At " + name + " = " + spoken_number(v) + " the point is " + spoken_point(curve->position(v)) + ".";
        else out += " " + name + " = " + spoken_number(v) + ".";
    }
    if (const auto inspected = inspected_curve()) out += " " + joints_sentence(*inspected);
    return out;
}

}  // namespace splinelab::ui
