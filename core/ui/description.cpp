#include "description.hpp"

#include <cmath>
#include <cstdio>
#include <algorithm>

#include "continuity_panel.hpp"

namespace splinelab::ui {

std::string spoken_number(double v, int decimals) {
    if (!std::isfinite(v)) return "undefined";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v));
    const bool zero = std::string(buf).find_first_not_of("0.") == std::string::npos;
    return (v < 0 && !zero ? "\u2212" : "") + std::string(buf);
}

std::string spoken_point(glm::dvec2 p, int decimals) {
    return "(" + spoken_number(p.x, decimals) + ", " + spoken_number(p.y, decimals) + ")";
}

std::string counted(std::size_t n, const std::string& noun) {
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string joints_sentence(const PiecewiseCurve<glm::dvec2>& curve) {
    const auto joints = curve.joints();
    if (joints.empty()) return "One polynomial piece, no joints.";
    if (joints.size() == 1) return std::string("One joint, ") + continuity_label(joints[0].continuity) + ".";
    // Classes in the order of the first joint that has them.
    std::vector<std::pair<std::string, std::size_t>> classes;
    for (const auto& j : joints) {
        const std::string label = continuity_label(j.continuity);
        auto it = std::find_if(classes.begin(), classes.end(), [&](const auto& c) { return c.first == label; });
        if (it == classes.end()) classes.emplace_back(label, 1);
        else ++it->second;
    }
    std::string out = counted(joints.size(), "joint") + (classes.size() == 1 && joints.size() > 1 ? ", all " : ": ");
    if (classes.size() == 1 && joints.size() > 1) return out + classes.front().first + ".";
    for (std::size_t i = 0; i < classes.size(); ++i)
        out += (i ? ", " : "") + std::to_string(classes[i].second) + " " + classes[i].first;
    return out + ".";
}

}  // namespace splinelab::ui
