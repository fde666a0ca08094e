// The generic parts of a demo's accessible description: handle names and
// roles from the declared groups, and the sentences every demo starts from.
#include <algorithm>
#include <cctype>
#include <cmath>

#include "demo.hpp"
#include "description.hpp"
#include "i18n/translate.hpp"
#include "scene_description.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::tr;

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
    return group ? group->role : std::string(N_("control point"));
}

PointPlaces Demo::point_places(const Overlays& overlays) const {
    PointPlaces out;
    out.scene = scene_points();  // a 3D scene in its own coordinates, not the projections the mouse picks
    if (!out.scene) out.handles = handles(overlays);
    return out;
}

std::string PointPlaces::spoken(std::size_t i) const {
    if (scene) return i < scene->points.size() ? spoken_point(scene->points[i]) : std::string();
    return i < handles.size() ? spoken_point(handles[i]) : std::string();
}

std::string Demo::scene_sentences(const Overlays& overlays, const std::string& demo_id) const {
    std::string own = describe_scene(overlays);
    return own.empty() ? family_description(demo_id, *this, overlays) : own;
}

namespace {

// "a goal (goal0) at (1.00, 2.00)", "an end point (P0) at …": the English
// article by the English role's first letter, each as its own template.
std::string single_point(const std::string& role, const std::string& name, const std::string& at) {
    const bool vowel = !role.empty() && std::string("aeiouAEIOU").find(role[0]) != std::string::npos;
    // TRANSLATORS: one point of a role in a list, {role} its role ("goal"), {name} its name ("goal0").
    const char* text = vowel ? tr("an {role} ({name}) at {point}") : tr("a {role} ({name}) at {point}");
    return format(text, {{"role", tr(role)}, {"name", name}, {"point", at}});
}

std::string sentence_case(std::string s) {
    if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = char(s[0] - 'a' + 'A');
    return s;
}

}  // namespace

// "4 control points and 4 tangent handles, from P0 (..) to P3 (..).", or
// where a role has one point, that point in place: "A goal (goal0) at (..),
// a base (base0) at (..) and 3 joints."
std::string Demo::points_sentence(const PointPlaces& points, const Overlays& overlays) const {
    const std::size_t count = points.size();
    if (count == 0) return tr("No points yet.");
    struct Group {
        std::string role;
        std::size_t first, count;
    };
    std::vector<Group> groups;
    for (std::size_t i = 0; i < count;) {
        Group g{handle_role(i, overlays), i, 0};
        while (i < count && handle_role(i, overlays) == g.role) ++i, ++g.count;
        groups.push_back(std::move(g));
    }
    const bool singles = std::any_of(groups.begin(), groups.end(), [](const Group& g) { return g.count == 1; });
    std::vector<std::string> items;
    for (const Group& g : groups)
        items.push_back(singles && g.count == 1 ? single_point(g.role, handle_name(g.first, overlays), points.spoken(g.first))
                                                : counted(g.count, g.role));
    if (singles) return sentence_case(listed_with_and(items)) + ".";
    const std::size_t last = groups[0].count - 1;
    // TRANSLATORS: {points} counts the points by role ("4 control points and 4 tangent handles"),
    // {first} and {last} are point names (P0, P3), {first_point} and {last_point} their coordinates.
    return format(tr("{points}, from {first} {first_point} to {last} {last_point}."),
                  {{"points", listed_with_and(items)},
                   {"first", handle_name(0, overlays)},
                   {"first_point", points.spoken(0)},
                   {"last", handle_name(last, overlays)},
                   {"last_point", points.spoken(last)}});
}

std::string Demo::describe(const Overlays& overlays, const std::string& demo_id) const {
    std::string out = points_sentence(point_places(overlays), overlays);
    if (const std::string scene = scene_sentences(overlays, demo_id); !scene.empty()) out += " " + scene;
    if (const Control* t = parameter_control()) {
        const double v = t->get();
        const std::string name = control_label(t->spec);
        const auto curve = traced_curve();
        const ControlRange r = t->current_range();
        const bool same_domain = curve && std::abs(curve->begin() - r.min) < 1e-9 && std::abs(curve->end() - r.max) < 1e-9;
        // TRANSLATORS: {parameter} is the curve parameter's name (t or u), {point} the curve's point there.
        if (same_domain)
            out += " " + format(tr("At {parameter} = {value} the point is {point}."),
                                {{"parameter", name}, {"value", spoken_number(v)}, {"point", spoken_point(curve->position(v))}});
        else out += " " + format("{parameter} = {value}.", {{"parameter", name}, {"value", spoken_number(v)}});
    }
    if (const auto inspected = inspected_curve()) out += " " + joints_sentence(*inspected);
    return out;
}

}  // namespace splinelab::ui
