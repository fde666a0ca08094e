#include "description.hpp"

#include <cmath>
#include <cstdio>
#include <algorithm>

#include "continuity_panel.hpp"
#include "i18n/translate.hpp"
#include "math/bounds.hpp"
#include "math/number_text.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::tr;
using i18n::trc;
using i18n::trn;

std::string spoken_number(double v, int decimals) {
    // TRANSLATORS: said for a number that is NaN or infinite.
    if (!std::isfinite(v)) return tr("undefined");
    return decimal_text(v, decimals);
}

std::string spoken_point(glm::dvec2 p, int decimals) {
    return "(" + spoken_number(p.x, decimals) + ", " + spoken_number(p.y, decimals) + ")";
}

std::string spoken_point(glm::dvec3 p, int decimals) {
    return "(" + spoken_number(p.x, decimals) + ", " + spoken_number(p.y, decimals) + ", " + spoken_number(p.z, decimals) + ")";
}

std::string list_separator() {
    // TRANSLATORS: between the items of a list in a spoken sentence ("P0, P1, P2").
    return trc("list separator", ", ");
}

std::string listed(const std::vector<std::string>& items) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) out += (i ? list_separator() : std::string()) + items[i];
    return out;
}

std::string listed_with_and(const std::vector<std::string>& items) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) {
        // TRANSLATORS: before the last item of a list in a spoken sentence ("a goal, a base and 3 joints").
        const std::string before = i == 0 ? std::string() : i + 1 == items.size() ? trc("last list separator", " and ") : list_separator();
        out += before + items[i];
    }
    return out;
}

namespace {

// The English plural of a noun, before any remark: "control points
// (projected)", "families".
std::string english_plural(const std::string& noun) {
    const std::size_t end = std::min(noun.find(" ("), noun.size());
    std::string word = noun.substr(0, end);
    const bool consonant_y =
        word.size() > 1 && word.back() == 'y' && std::string("aeiou").find(word[word.size() - 2]) == std::string::npos;
    word = consonant_y ? word.substr(0, word.size() - 1) + "ies" : word + "s";
    return word + noun.substr(end);
}

}  // namespace

std::string counted(std::size_t n, const std::string& noun) {
    const std::string name = tr(noun);
    // TRANSLATORS: a number of points of one role, "4 control points": {noun} is the role's name as its
    // own message translates it, in one form for every number.
    const std::string shown = i18n::trc("counted noun", "{count} {noun}");
    // English, the source, puts its noun in the plural: a catalog's one form cannot.
    const bool english = shown == "{count} {noun}" && name == noun;
    return format(shown, {{"count", n}, {"noun", english && n != 1 ? english_plural(name) : name}});
}

std::string bezier_curve_sentence(const std::vector<glm::dvec2>& p) {
    static const char* names[] = {N_("Constant Bezier curve"), N_("Linear Bezier curve"), N_("Quadratic Bezier curve"),
                                  N_("Cubic Bezier curve"), N_("Quartic Bezier curve"), N_("Quintic Bezier curve")};
    if (p.size() < 2) return {};
    const std::size_t n = p.size() - 1;
    const std::string name = n <= 5 ? std::string(tr(names[n])) : format(tr("Degree {degree} Bezier curve"), {{"degree", n}});
    // TRANSLATORS: {curve} is the curve's name ("Cubic Bezier curve"); P0, P{last} are control points.
    return format(tr("{curve}: it leaves P0 towards P1 and arrives at P{last} from P{previous}."),
                  {{"curve", name}, {"last", n}, {"previous", n - 1}}) +
           " " +
           format(trn("It stays inside the convex hull of its control points, a polygon with {count} corner.",
                      "It stays inside the convex hull of its control points, a polygon with {count} corners.",
                      convex_hull(p).size()),
                  {{"count", convex_hull(p).size()}});
}

std::string bezier_path_sentence(std::size_t point_count, const std::vector<JointType>& anchor_types) {
    static const char* kinds[] = {NC_("anchor type", "corner"), NC_("anchor type", "aligned"), NC_("anchor type", "smooth")};
    std::vector<std::string> types;
    for (JointType j : anchor_types) types.emplace_back(trc("anchor type", kinds[int(j)]));
    const std::size_t segments = point_count / 3;
    // TRANSLATORS: {types} lists each anchor's type: corner, aligned or smooth.
    return format(trn("A path of {count} cubic segment; anchor types: {types}.",
                      "A path of {count} cubic segments; anchor types: {types}.", segments),
                  {{"count", segments}, {"types", listed(types)}});
}

std::string joints_sentence(const PiecewiseCurve<glm::dvec2>& curve) {
    const auto joints = curve.joints();
    if (joints.empty()) return tr("One polynomial piece, no joints.");
    // TRANSLATORS: {class} is a continuity class: C2, C1, G1, C0 or "gap".
    if (joints.size() == 1) return format(tr("One joint, {class}."), {{"class", continuity_label(joints[0].continuity)}});
    // Classes in the order of the first joint that has them.
    std::vector<std::pair<std::string, std::size_t>> classes;
    for (const auto& j : joints) {
        const std::string label = continuity_label(j.continuity);
        auto it = std::find_if(classes.begin(), classes.end(), [&](const auto& c) { return c.first == label; });
        if (it == classes.end()) classes.emplace_back(label, 1);
        else ++it->second;
    }
    const std::size_t n = joints.size();
    if (classes.size() == 1)
        return format(trn("{count} joint, all {class}.", "{count} joints, all {class}.", n),
                      {{"count", n}, {"class", classes.front().first}});
    std::vector<std::string> items;
    // TRANSLATORS: how many joints have one continuity class, e.g. "2 C2".
    for (const auto& [label, count] : classes) items.push_back(format(trc("joints of a class", "{count} {class}"), {{"count", count}, {"class", label}}));
    // TRANSLATORS: {classes} lists the joints by class, e.g. "2 C2, 1 C0".
    return format(trn("{count} joint: {classes}.", "{count} joints: {classes}.", n), {{"count", n}, {"classes", listed(items)}});
}

}  // namespace splinelab::ui
