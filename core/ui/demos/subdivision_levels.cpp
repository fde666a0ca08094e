#include "subdivision_levels.hpp"

#include <cctype>

#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"

namespace splinelab::ui {
namespace {

using P = glm::dvec2;
using Scene = state::SubdivisionScene<P>;

// All levels drawn together stay below this many points, so a frame stays
// fast with a large polygon; deeper levels are refused with a notice.
constexpr std::size_t kMaxDrawnPoints = 200000;
// The refinement that stands in for a limit curve without a closed form.
constexpr std::size_t kMaxApproximationPoints = 40000;

// The scheme's name inside a sentence ("Open {scheme} subdivision needs ...").
std::string scheme_text(SubdivisionScheme scheme) {
    switch (scheme) {
        case SubdivisionScheme::chaikin: return i18n::trc("subdivision scheme in a sentence", "Chaikin");
        case SubdivisionScheme::cubic_bspline: return i18n::trc("subdivision scheme in a sentence", "cubic B-spline");
        case SubdivisionScheme::four_point: return i18n::trc("subdivision scheme in a sentence", "four-point");
        case SubdivisionScheme::lane_riesenfeld: return i18n::trc("subdivision scheme in a sentence", "Lane-Riesenfeld");
    }
    return scheme_name(scheme);
}

// Too few points for the rule, as one sentence per case.
std::string too_few_points(const Scene& s, std::size_t need) {
    const bool degree = s.rule.scheme == SubdivisionScheme::lane_riesenfeld;
    // TRANSLATORS: {scheme} is a subdivision scheme (Chaikin, cubic B-spline, ...); {needed} is at least 2.
    const char* text = s.closed ? (degree ? i18n::tr("Closed {scheme} subdivision of degree {degree} needs at least "
                                                     "{needed} points (it has {count}). Double-click to add points.")
                                          : i18n::tr("Closed {scheme} subdivision needs at least {needed} points (it "
                                                     "has {count}). Double-click to add points."))
                                : (degree ? i18n::tr("Open {scheme} subdivision of degree {degree} needs at least "
                                                     "{needed} points (it has {count}). Double-click to add points.")
                                          : i18n::tr("Open {scheme} subdivision needs at least {needed} points (it "
                                                     "has {count}). Double-click to add points."));
    return i18n::format(text, {{"scheme", scheme_text(s.rule.scheme)},
                               {"degree", s.rule.degree},
                               {"needed", need},
                               {"count", s.points.size()}});
}

}  // namespace

std::vector<P> thinned(const View2D& view, const std::vector<P>& points) {
    const double min_world = 0.5 / view.pixels_per_unit();
    if (points.size() < 3) return points;
    std::vector<P> out;
    out.reserve(points.size());
    out.push_back(points.front());
    for (std::size_t i = 1; i + 1 < points.size(); ++i)
        if (glm::length(points[i] - out.back()) >= min_world) out.push_back(points[i]);
    out.push_back(points.back());
    return out;
}

SubdivisionLevels build_levels(const Scene& s) {
    SubdivisionLevels d;
    auto curve = SubdivisionCurve<P>::create(s.points, s.closed, s.rule);
    if (!curve) {
        const std::size_t need = minimum_points(s.rule, s.closed);
        d.error = s.points.size() < need ? too_few_points(s, need) : i18n::error_text(curve.failure());
        return d;
    }
    // The deepest level whose points, summed over all levels, fit the budget.
    std::size_t count = s.points.size(), total = count;
    for (int k = 1; k <= s.levels; ++k) {
        count = refined_count(s.rule, s.closed, count);
        total += count;
        if (total > kMaxDrawnPoints) {
            d.guard_note = i18n::format(i18n::tr("Level {level} would need {count} points in all, more than this demo "
                                                 "draws ({limit}). Showing level {shown}: remove points or step back."),
                                        {{"level", s.levels},
                                         {"count", total},
                                         {"limit", kMaxDrawnPoints},
                                         {"shown", d.shown}});
            break;
        }
        d.shown = k;
    }
    auto levels = curve->levels(d.shown);
    if (!levels) {
        d.error = i18n::error_text(levels.failure());
        return d;
    }
    d.levels = std::move(levels).value();
    d.curve = std::move(curve).value();
    return d;
}

SubdivisionLimit build_limit(const SubdivisionCurve<P>& curve, const Scene& s, int per_span) {
    auto exact = curve.sample_limit_curve(per_span);
    if (exact)
        return {std::move(exact).value(), true,
                i18n::format(i18n::tr("Limit curve: the {scheme} limit sampled exactly (a uniform B-spline)."),
                             {{"scheme", scheme_text(s.rule.scheme)}})};
    // No closed form: a deep refinement stands in for it.
    std::size_t count = s.points.size();
    int level = 0;
    for (; level < kMaxSubdivisionLevel; ++level) {
        const std::size_t next = refined_count(s.rule, s.closed, count);
        if (next > kMaxApproximationPoints) break;
        count = next;
    }
    auto approx = curve.refined(level);
    // The reason starts the sentence (a letter of a script without case stays as it is).
    std::string why = i18n::error_text(exact.failure());
    if (!why.empty()) why[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(why[0])));
    // TRANSLATORS: {reason} says why the limit has no closed form ("The limit of closed four-point
    // subdivision has no closed form to sample"), already translated.
    return {approx ? std::move(approx).value() : std::vector<P>{}, false,
            i18n::format(i18n::tr("{reason}; the limit overlay shows level {level} instead."),
                         {{"reason", why}, {"level", level}})};
}

}  // namespace splinelab::ui
