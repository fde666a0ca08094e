#include "arc_length.hpp"

#include <string>

#include "i18n/translate.hpp"
#include "validate.hpp"

namespace splinelab {

std::optional<Error> check_arc_length_knots(const std::vector<double>& knots, double domain_start, double domain_end,
                                            int subdivisions) {
    if (subdivisions < 1) {
        return make_error(ErrorCode::invalid, {}, N_("need at least {count} arc-length subdivision per knot interval, got {got}"),
                          {{"count", "1"}, {"got", std::to_string(subdivisions)}});
    }
    if (auto e = check_count(knots, 2, N_("need at least {count} knots, got {got} (an arc-length table spans at least one interval)"))) return e;
    if (auto e = check_finite(knots, N_("knot[{index}] is not a finite number"))) return e;
    for (std::size_t i = 1; i < knots.size(); ++i) {
        if (!(knots[i] > knots[i - 1])) {
            return make_error(ErrorCode::invalid, {},
                              N_("knots must be strictly increasing: knot[{index}] is not greater than knot[{previous}]"),
                              {{"index", std::to_string(i)}, {"previous", std::to_string(i - 1)}});
        }
    }
    if (knots.front() != domain_start || knots.back() != domain_end) {
        return make_error(ErrorCode::invalid, {}, N_("knots must start and end at the curve's domain [{start}, {end}]"),
                          {{"start", std::to_string(domain_start)}, {"end", std::to_string(domain_end)}});
    }
    return std::nullopt;
}

std::size_t ArcLengthTable::piece_of_parameter(double u) const {
    // The last breakpoint <= u, kept inside [0, pieces - 1].
    const auto it = std::upper_bound(breakpoints_.begin(), breakpoints_.end(), u);
    const auto index = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - breakpoints_.begin() - 1, 0));
    return std::min(index, breakpoints_.size() - 2);
}

std::size_t ArcLengthTable::piece_of_length(double s) const {
    const auto it = std::upper_bound(lengths_.begin(), lengths_.end(), s);
    const auto index = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - lengths_.begin() - 1, 0));
    return std::min(index, lengths_.size() - 2);
}

double ArcLengthTable::clamp_length(double s) const {
    if (!(s > 0.0)) return 0.0;
    return std::min(s, total_length());
}

}  // namespace splinelab
