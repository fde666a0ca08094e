#include "compare_table.hpp"

#include <cstdio>

#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "ui/result_table.hpp"

namespace splinelab::ui {

namespace compare = state::compare;

std::string continuity_cell(const compare::ContinuitySummary& c) {
    // TRANSLATORS: the continuity of a curve made of one polynomial piece (no joints).
    if (c.joints == 0) return i18n::tr("C∞ (1 piece)");
    // TRANSLATORS: the pieces of a curve do not meet at a joint.
    if (c.parametric < 0) return i18n::trc("continuity", "gap");
    return compare::continuity_text(c);
}

std::vector<std::string> measure_cells(const compare::FamilyMeasure& m) {
    // TRANSLATORS: the family is switched off in the table because its curve cannot be built; {reason} says why.
    if (!m.error.empty())
        return {i18n::format(i18n::tr("off: {reason}"), {{"reason", i18n::error_text(m.failure)}}), "", ""};
    char buf[64];
    std::string through;
    if (!m.interpolation_measured) {
        through = i18n::format(i18n::tr("not measured (over {count} points)"),
                               {{"count", state::limits::kMaxMeasuredPoints}});
    } else if (m.interpolates) {
        // TRANSLATORS: the curve passes through every point.
        through = i18n::trc("passes through the points", "yes");
    } else {
        // TRANSLATORS: the curve misses the points; {distance} is the largest distance from a point to it.
        through = i18n::format(i18n::tr("no, {distance}"), {{"distance", format_cell(m.interpolation_error, "%.2g")}});
    }
    std::snprintf(buf, sizeof buf, "%zu/%zu", m.locality.changed, m.locality.total);
    return {through, continuity_cell(m.continuity), buf};
}

}  // namespace splinelab::ui
