#include "subdivision.hpp"

#include <cmath>

#include <string>
#include <utility>

#include "i18n/translate.hpp"
#include "number_text.hpp"
#include "subdivision_rules.hpp"
#include "validate.hpp"

namespace splinelab {


const char* scheme_name(SubdivisionScheme scheme) {
    switch (scheme) {
        case SubdivisionScheme::chaikin: return "Chaikin";
        case SubdivisionScheme::cubic_bspline: return "cubic B-spline";
        case SubdivisionScheme::four_point: return "four-point";
        case SubdivisionScheme::lane_riesenfeld: return "Lane-Riesenfeld";
    }
    return "unknown";
}

std::size_t minimum_points(const SubdivisionRule& rule, bool closed) {
    if (closed) return 3;
    if (rule.scheme == SubdivisionScheme::lane_riesenfeld && rule.degree >= 1) {
        return static_cast<std::size_t>(rule.degree) + 1;
    }
    return 2;
}

bool is_primal(const SubdivisionRule& rule) {
    switch (rule.scheme) {
        case SubdivisionScheme::chaikin: return false;
        case SubdivisionScheme::cubic_bspline:
        case SubdivisionScheme::four_point: return true;
        case SubdivisionScheme::lane_riesenfeld: return rule.degree % 2 == 1;
    }
    return false;
}

bool is_interpolating(const SubdivisionRule& rule) {
    return rule.scheme == SubdivisionScheme::four_point ||
           (rule.scheme == SubdivisionScheme::lane_riesenfeld && rule.degree == 1);
}

std::size_t refined_count(const SubdivisionRule& rule, bool closed, std::size_t count) {
    if (closed) return 2 * count;
    switch (rule.scheme) {
        case SubdivisionScheme::chaikin: return 2 * count;
        case SubdivisionScheme::cubic_bspline:
        case SubdivisionScheme::four_point: return 2 * count - 1;
        case SubdivisionScheme::lane_riesenfeld: {
            // Degree 1 keeps its own end points; the others add p0 and pn.
            const auto d = static_cast<std::size_t>(rule.degree);
            return d == 1 ? 2 * count - 1 : 2 * count + 2 - d;
        }
    }
    return 2 * count;
}

namespace {

// Too few points for a scheme, one whole sentence per scheme and kind of
// polygon; Lane-Riesenfeld names its {degree}.
const char* too_few_template(SubdivisionScheme scheme, bool closed) {
    switch (scheme) {
        case SubdivisionScheme::chaikin:
            return closed ? N_("need at least {count} points, got {got} (closed Chaikin subdivision)")
                          : N_("need at least {count} points, got {got} (open Chaikin subdivision)");
        case SubdivisionScheme::cubic_bspline:
            return closed ? N_("need at least {count} points, got {got} (closed cubic B-spline subdivision)")
                          : N_("need at least {count} points, got {got} (open cubic B-spline subdivision)");
        case SubdivisionScheme::four_point:
            return closed ? N_("need at least {count} points, got {got} (closed four-point subdivision)")
                          : N_("need at least {count} points, got {got} (open four-point subdivision)");
        case SubdivisionScheme::lane_riesenfeld:
            return closed ? N_("need at least {count} points, got {got} (closed Lane-Riesenfeld subdivision of degree {degree})")
                          : N_("need at least {count} points, got {got} (open Lane-Riesenfeld subdivision of degree {degree})");
    }
    return closed ? N_("need at least {count} points, got {got} (closed unknown subdivision)")
                  : N_("need at least {count} points, got {got} (open unknown subdivision)");
}

}  // namespace

template <class P>
Result<SubdivisionCurve<P>> SubdivisionCurve<P>::create(std::vector<P> polygon, bool closed, SubdivisionRule rule) {
    if (rule.scheme == SubdivisionScheme::lane_riesenfeld &&
        (rule.degree < min_lane_riesenfeld_degree || rule.degree > max_lane_riesenfeld_degree)) {
        return make_error(ErrorCode::invalid, {}, N_("Lane-Riesenfeld degree must lie in {low}..{high}, got {degree}"),
                          {{"low", std::to_string(min_lane_riesenfeld_degree)},
                           {"high", std::to_string(max_lane_riesenfeld_degree)}, {"degree", std::to_string(rule.degree)}});
    }
    if (rule.scheme == SubdivisionScheme::four_point &&
        !(rule.tension >= 0.0 && rule.tension < max_four_point_tension)) {
        return make_error(ErrorCode::invalid, {}, N_("four-point tension must lie in [0, (sqrt(5)-1)/8 = {limit}), got {value}"),
                          {{"limit", number_text(max_four_point_tension)}, {"value", number_text(rule.tension)}});
    }
    if (auto e = check_count(polygon, minimum_points(rule, closed), too_few_template(rule.scheme, closed),
                             {{"degree", std::to_string(rule.degree)}}))
        return *e;
    if (auto e = check_finite(polygon, N_("point[{index}] is not a finite number"))) return *e;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        for (int k = 0; k < P::length(); ++k)
            if (!(std::abs(polygon[i][k]) <= max_subdivision_coordinate))
                return make_error(ErrorCode::invalid, {},
                                  N_("point[{index}] has a coordinate beyond +-{limit}, which refinement could overflow"),
                                  {{"index", std::to_string(i)}, {"limit", number_text(max_subdivision_coordinate)}});
    }
    return SubdivisionCurve(std::move(polygon), closed, rule);
}

template <class P>
std::optional<Error> SubdivisionCurve<P>::check_levels(int levels, bool count_all_levels) const {
    if (levels < 0 || levels > max_subdivision_levels) {
        return make_error(ErrorCode::invalid, {}, N_("subdivision levels must lie in 0..{high}, got {levels}"),
                          {{"high", std::to_string(max_subdivision_levels)}, {"levels", std::to_string(levels)}});
    }
    std::size_t count = polygon_.size();
    std::size_t total = count;
    for (int k = 0; k < levels; ++k) {
        count = refined_count(rule_, closed_, count);
        total += count;
        // count <= 2^24 before doubling, so neither sum can overflow.
        const std::size_t needed = count_all_levels ? total : count;
        if (needed > max_subdivision_points) {
            return make_error(ErrorCode::invalid, {},
                              count_all_levels
                                  ? N_("{levels} levels would create {count} points in all, more than the limit of {limit} (2^24)")
                                  : N_("{levels} levels would create {count} points, more than the limit of {limit} (2^24)"),
                              {{"levels", std::to_string(levels)}, {"count", std::to_string(needed)},
                               {"limit", std::to_string(max_subdivision_points)}});
        }
    }
    return std::nullopt;
}

template <class P>
Result<std::size_t> SubdivisionCurve<P>::refine_into(int levels, std::vector<P>& out, std::vector<P>& scratch) const {
    if (auto e = check_levels(levels, false)) return *e;
    if (levels == 0) {
        out = polygon_;
        return out.size();
    }
    std::size_t before_last = polygon_.size();
    for (int k = 1; k < levels; ++k) before_last = refined_count(rule_, closed_, before_last);
    out.reserve(refined_count(rule_, closed_, before_last));
    scratch.reserve(before_last);
    // Level k is written to `out` when levels - k is even, so the last lands
    // there. Each level fills the front of its buffer, which keeps its size
    // between levels and calls (refine_once); `out` is cut to the result last.
    const P* in = polygon_.data();
    std::size_t count = polygon_.size();
    for (int k = 1; k <= levels; ++k) {
        std::vector<P>& write = (levels - k) % 2 == 0 ? out : scratch;
        count = detail::refine_once(in, count, closed_, rule_, write);
        in = write.data();
    }
    out.resize(count);
    return count;
}

template <class P>
Result<std::vector<P>> SubdivisionCurve<P>::refined(int levels) const& {
    std::vector<P> out, scratch;
    auto written = refine_into(levels, out, scratch);
    if (!written) return recoded_error(written.failure(), ErrorCode::invalid);
    return out;
}

template <class P>
Result<std::vector<P>> SubdivisionCurve<P>::refined(int levels) && {
    if (auto e = check_levels(levels, false)) return recoded_error(*e, ErrorCode::invalid);
    if (levels == 0) return std::move(polygon_);
    // One buffer with the room of the last level, each level made in place.
    std::size_t count = polygon_.size(), room = 0;
    for (int k = 1; k <= levels; ++k) {
        room = detail::in_place_room(rule_, closed_, count);
        count = refined_count(rule_, closed_, count);
    }
    std::vector<P> level;
    level.reserve(room);
    level.assign(polygon_.begin(), polygon_.end());
    std::vector<P>().swap(polygon_);
    for (int k = 1; k <= levels; ++k) detail::refine_in_place(level, level.size(), closed_, rule_);
    return level;
}

template <class P>
Result<std::vector<std::size_t>> SubdivisionCurve<P>::level_counts(int levels) const {
    if (auto e = check_levels(levels, true)) return *e;
    std::vector<std::size_t> counts{polygon_.size()};
    for (int k = 1; k <= levels; ++k) counts.push_back(refined_count(rule_, closed_, counts.back()));
    return counts;
}

template <class P>
Result<std::vector<SubdivisionLevel<P>>> SubdivisionCurve<P>::levels(int levels) const {
    if (auto e = check_levels(levels, true)) return *e;
    std::vector<SubdivisionLevel<P>> result;
    result.reserve(static_cast<std::size_t>(levels) + 1);
    result.push_back({polygon_, std::vector<bool>(polygon_.size(), false)});
    for (int k = 1; k <= levels; ++k) {
        const std::vector<P>& prev = result.back().points;
        SubdivisionLevel<P> next;
        next.points.resize(detail::refine_once(prev.data(), prev.size(), closed_, rule_, next.points));
        next.is_edge_point = detail::edge_point_flags(rule_, closed_, prev.size());
        result.push_back(std::move(next));
    }
    return result;
}

template class SubdivisionCurve<glm::dvec2>;
template class SubdivisionCurve<glm::dvec3>;

}  // namespace splinelab
