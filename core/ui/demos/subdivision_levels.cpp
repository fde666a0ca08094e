#include "subdivision_levels.hpp"

#include <cctype>
#include <cstdio>

namespace splinelab::ui {
namespace {

using P = glm::dvec2;
using Scene = state::SubdivisionScene<P>;

// All levels drawn together stay below this many points, so a frame stays
// fast with a large polygon; deeper levels are refused with a notice.
constexpr std::size_t kMaxDrawnPoints = 200000;
// The refinement that stands in for a limit curve without a closed form.
constexpr std::size_t kMaxApproximationPoints = 40000;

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
        char buf[256];
        std::snprintf(buf, sizeof buf, "%s %s subdivision%s needs at least %zu points (it has %zu). Double-click to add points.",
                      s.closed ? "Closed" : "Open", scheme_name(s.rule.scheme),
                      s.rule.scheme == SubdivisionScheme::lane_riesenfeld ? (" of degree " + std::to_string(s.rule.degree)).c_str() : "",
                      need, s.points.size());
        d.error = s.points.size() < need ? std::string(buf) : curve.error();
        return d;
    }
    // The deepest level whose points, summed over all levels, fit the budget.
    std::size_t count = s.points.size(), total = count;
    for (int k = 1; k <= s.levels; ++k) {
        count = refined_count(s.rule, s.closed, count);
        total += count;
        if (total > kMaxDrawnPoints) {
            char buf[200];
            std::snprintf(buf, sizeof buf,
                          "Level %d would need %zu points in all, more than this demo draws (%zu). Showing "
                          "level %d: remove points or step back.",
                          s.levels, total, kMaxDrawnPoints, d.shown);
            d.guard_note = buf;
            break;
        }
        d.shown = k;
    }
    auto levels = curve->levels(d.shown);
    if (!levels) {
        d.error = levels.error();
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
                "Limit curve: the " + std::string(scheme_name(s.rule.scheme)) + " limit sampled exactly (a uniform B-spline)."};
    // No closed form: a deep refinement stands in for it.
    std::size_t count = s.points.size();
    int level = 0;
    for (; level < kMaxSubdivisionLevel; ++level) {
        const std::size_t next = refined_count(s.rule, s.closed, count);
        if (next > kMaxApproximationPoints) break;
        count = next;
    }
    auto approx = curve.refined(level);
    std::string why = exact.error();
    if (!why.empty()) why[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(why[0])));
    return {approx ? std::move(approx).value() : std::vector<P>{}, false,
            why + "; the limit overlay shows level " + std::to_string(level) + " instead."};
}

}  // namespace splinelab::ui
