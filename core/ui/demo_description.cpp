// The generic parts of a demo's accessible description: handle names and
// roles from the declared groups, and the sentences every demo starts from.
#include <algorithm>
#include <cctype>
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

namespace {

// "A goal", "an end point".
std::string with_article(const std::string& noun) {
    const bool vowel = !noun.empty() && std::string("aeiouAEIOU").find(noun[0]) != std::string::npos;
    return (vowel ? "an " : "a ") + noun;
}

// "a, b and c"
std::string listed(const std::vector<std::string>& items) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i)
        out += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
    return out;
}

}  // namespace

// "4 control points and 4 tangent handles, from P0 (..) to P3 (..).", or
// where a role has one point, that point in place: "A goal (goal0) at (..),
// a base (base0) at (..) and 3 joints."
std::string Demo::points_sentence(const std::vector<glm::dvec2>& points, const Overlays& overlays) const {
    if (points.empty()) return "No points yet.";
    struct Group {
        std::string role;
        std::size_t first, count;
    };
    std::vector<Group> groups;
    for (std::size_t i = 0; i < points.size();) {
        Group g{handle_role(i, overlays), i, 0};
        while (i < points.size() && handle_role(i, overlays) == g.role) ++i, ++g.count;
        groups.push_back(std::move(g));
    }
    const bool singles = std::any_of(groups.begin(), groups.end(), [](const Group& g) { return g.count == 1; });
    std::vector<std::string> items;
    for (const Group& g : groups)
        items.push_back(singles && g.count == 1 ? with_article(g.role) + " (" + handle_name(g.first, overlays) +
                                                      ") at " + spoken_point(points[g.first])
                                                : counted(g.count, g.role));
    std::string out = listed(items);
    if (singles) {
        out[0] = char(std::toupper(static_cast<unsigned char>(out[0])));
        return out + ".";
    }
    const std::size_t last = groups[0].count - 1;
    return out + ", from " + handle_name(0, overlays) + " " + spoken_point(points[0]) + " to " + handle_name(last, overlays) +
           " " + spoken_point(points[last]) + ".";
}

std::string Demo::describe(const Overlays& overlays, const std::string& demo_id) const {
    const std::vector<glm::dvec2> points = handles(overlays);
    std::string out = points_sentence(points, overlays);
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
