#include "description.hpp"

#include <cmath>
#include <cstdio>
#include <algorithm>

#include "continuity_panel.hpp"
#include "math/bounds.hpp"
#include "math/number_text.hpp"

namespace splinelab::ui {

std::string spoken_number(double v, int decimals) { return decimal_text(v, decimals); }

std::string spoken_point(glm::dvec2 p, int decimals) {
    return "(" + spoken_number(p.x, decimals) + ", " + spoken_number(p.y, decimals) + ")";
}

std::string spoken_point(glm::dvec3 p, int decimals) {
    return "(" + spoken_number(p.x, decimals) + ", " + spoken_number(p.y, decimals) + ", " + spoken_number(p.z, decimals) + ")";
}

std::string counted(std::size_t n, const std::string& noun) {
    if (n == 1) return "1 " + noun;
    // The plural of the noun before any remark: "control points (projected)", "families".
    const std::size_t end = std::min(noun.find(" ("), noun.size());
    std::string word = noun.substr(0, end);
    const bool consonant_y =
        word.size() > 1 && word.back() == 'y' && std::string("aeiou").find(word[word.size() - 2]) == std::string::npos;
    word = consonant_y ? word.substr(0, word.size() - 1) + "ies" : word + "s";
    return std::to_string(n) + " " + word + noun.substr(end);
}

std::string bezier_curve_sentence(const std::vector<glm::dvec2>& p) {
    static const char* names[] = {"Constant", "Linear", "Quadratic", "Cubic", "Quartic", "Quintic"};
    if (p.size() < 2) return {};
    const std::size_t n = p.size() - 1;
    const std::string name = n <= 5 ? names[n] : "Degree " + std::to_string(n);
    return name + " Bezier curve: it leaves P0 towards P1 and arrives at P" + std::to_string(n) + " from P" +
           std::to_string(n - 1) + ". It stays inside the convex hull of its control points, a polygon with " +
           std::to_string(convex_hull(p).size()) + " corners.";
}

std::string bezier_path_sentence(std::size_t point_count, const std::vector<JointType>& anchor_types) {
    static const char* kinds[] = {"corner", "aligned", "smooth"};
    std::string types;
    for (JointType j : anchor_types) types += (types.empty() ? "" : ", ") + std::string(kinds[int(j)]);
    return "A path of " + counted(point_count / 3, "cubic segment") + "; anchor types: " + types + ".";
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
