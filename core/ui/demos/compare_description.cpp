// The comparison demo's scene in words: which families it draws and how they differ, read from its result table.
// In the demo parts, not the shell: only the page module of its demo links
// it (with the math it reads), through the demo's DescriberRegistration.
#include <algorithm>

#include "i18n/translate.hpp"
#include "math/number_text.hpp"
#include "state/curve_scene.hpp"
#include "state/scenes/compare.hpp"
#include "ui/description.hpp"
#include "ui/scene_description.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::tr;
using i18n::trc;
using i18n::trn;

namespace {

std::string lower_label(std::string s) {
    s.erase(std::remove(s.begin(), s.end(), '?'), s.end());
    if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z') s[0] = char(s[0] - 'A' + 'a');
    return s;
}

}  // namespace

std::string describe_compare(const Demo& demo) {
    const auto scene = state::compare::read_scene(demo.save());
    if (!scene) return {};
    std::size_t shown = 0;
    for (bool on : scene->enabled) shown += on ? 1 : 0;
    const std::size_t points = scene->points.size();
    // TRANSLATORS: {families} is "{count} spline families", {points} is "{count} points".
    std::string out = format(tr("{families} on the same {points}."),
                             {{"families", format(trn("{count} spline family", "{count} spline families", shown), {{"count", shown}})},
                              {"points", format(trn("{count} point", "{count} points", points), {{"count", points}})}});
    // The measured desiderata, row by row: "Natural: through yes, joints C2, local no."
    for (const ResultTable& t : demo.tables()) {
        if (t.id != "desiderata") continue;
        for (const auto& row : t.rows) {
            if (row.empty()) continue;
            std::vector<std::string> measures;
            for (std::size_t c = 1; c < row.size() && c < t.columns.size(); ++c)
                // TRANSLATORS: a measured property of a spline family and its value ("through yes", "joints C2").
                measures.push_back(format(trc("property and value", "{property} {value}"),
                                          {{"property", lower_label(t.columns[c])}, {"value", row[c]}}));
            // TRANSLATORS: {family} is a spline family's name, {measures} lists its measured properties.
            out += " " + format(tr("{family}: {measures}."), {{"family", row[0]}, {"measures", listed(measures)}});
        }
    }
    return out;
}

}  // namespace splinelab::ui
