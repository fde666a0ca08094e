#include "knots.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "i18n/translate.hpp"

namespace splinelab {

std::string format_number(double v) {
    std::string s = std::to_string(v);
    // to_string prints six decimals; trim the zeros that carry nothing.
    if (s.find('.') != std::string::npos) {
        s.erase(s.find_last_not_of('0') + 1);
        if (s.back() == '.') s.pop_back();
    }
    return s;
}

Error degree_error(int degree, int lowest, int highest) {
    return make_error(ErrorCode::invalid, {}, N_("degree must be between {low} and {high}, got {degree}"),
                      {{"low", std::to_string(lowest)}, {"high", std::to_string(highest)}, {"degree", std::to_string(degree)}});
}

Result<KnotVector> KnotVector::from_values(std::vector<double> knots, int degree, std::size_t control_count) {
    if (degree < 0 || degree > kMaxDegree) return degree_error(degree, 0, kMaxDegree);
    const auto p = static_cast<std::size_t>(degree);
    if (control_count < p + 1) {
        return make_error(ErrorCode::invalid, {}, N_("need at least {count} control points, got {got} (degree {degree})"),
                          {{"count", std::to_string(p + 1)}, {"got", std::to_string(control_count)},
                           {"degree", std::to_string(degree)}});
    }
    const std::size_t expected = control_count + p + 1;
    if (knots.size() != expected) {
        return make_error(ErrorCode::invalid, {}, N_("knot vector has {count} knots, expected {expected} (control points + degree + 1)"),
                          {{"count", std::to_string(knots.size())}, {"expected", std::to_string(expected)}});
    }
    for (std::size_t i = 0; i < knots.size(); ++i) {
        if (!std::isfinite(knots[i]))
            return make_error(ErrorCode::invalid, {}, N_("knot[{index}] is not a finite number"), {{"index", std::to_string(i)}});
    }
    // Basis functions divide by knot differences and samples interpolate
    // across the whole vector, so its full span must be a finite number.
    if (!knots.empty() && !std::isfinite(knots.back() - knots.front()))
        return make_error(ErrorCode::invalid, {}, N_("knot vector spans beyond double range (knot[{last}] - knot[0] overflows)"),
                          {{"last", std::to_string(knots.size() - 1)}});
    for (std::size_t i = 1; i < knots.size(); ++i) {
        if (knots[i] < knots[i - 1]) {
            return make_error(ErrorCode::invalid, {},
                              N_("knots must be non-decreasing, but knot[{index}] = {value} < knot[{previous}] = {previous_value}"),
                              {{"index", std::to_string(i)}, {"value", format_number(knots[i])},
                               {"previous", std::to_string(i - 1)}, {"previous_value", format_number(knots[i - 1])}});
        }
    }
    for (std::size_t i = 0; i < knots.size();) {
        std::size_t j = i;
        while (j < knots.size() && knots[j] == knots[i]) ++j;
        if (j - i > p + 1) {
            return make_error(ErrorCode::invalid, {}, N_("knot {value} has multiplicity {multiplicity}, more than degree + 1 = {limit}"),
                              {{"value", format_number(knots[i])}, {"multiplicity", std::to_string(j - i)},
                               {"limit", std::to_string(p + 1)}});
        }
        i = j;
    }
    if (!(knots[p] < knots[control_count])) {
        return make_error(ErrorCode::invalid, {}, N_("knot vector has an empty domain: knot[{first}] = knot[{last}] = {value}"),
                          {{"first", std::to_string(p)}, {"last", std::to_string(control_count)},
                           {"value", format_number(knots[p])}});
    }
    return KnotVector(std::move(knots), degree);
}

Result<KnotVector> KnotVector::uniform(int degree, std::size_t control_count) {
    if (degree < 0 || degree > kMaxDegree) return degree_error(degree, 0, kMaxDegree);
    std::vector<double> knots(control_count + static_cast<std::size_t>(degree) + 1);
    for (std::size_t i = 0; i < knots.size(); ++i) knots[i] = double(i) - double(degree);
    return from_values(std::move(knots), degree, control_count);
}

Result<KnotVector> KnotVector::open_uniform(int degree, std::size_t control_count) {
    if (degree < 0 || degree > kMaxDegree) return degree_error(degree, 0, kMaxDegree);
    const auto p = static_cast<std::size_t>(degree);
    if (control_count < p + 1) return from_values({}, degree, control_count);  // reports the count
    std::vector<double> knots(control_count + p + 1, 0.0);
    const std::size_t spans = control_count - p;
    for (std::size_t i = 1; i < spans; ++i) knots[p + i] = double(i) / double(spans);
    for (std::size_t i = control_count; i < knots.size(); ++i) knots[i] = 1.0;
    return from_values(std::move(knots), degree, control_count);
}

double KnotVector::clamp(double u) const {
    if (!(u >= domain_begin())) return domain_begin();  // also catches NaN
    if (u > domain_end()) return domain_end();
    return u;
}

std::size_t KnotVector::find_span(double u) const {
    const auto p = static_cast<std::size_t>(degree_);
    const std::size_t n = control_count();
    u = clamp(u);
    if (u >= knots_[n]) {
        std::size_t span = n - 1;
        while (knots_[span] == knots_[span + 1]) --span;  // t_p < t_n bounds this loop
        return span;
    }
    // Invariant: t_low <= u < t_high.
    std::size_t low = p, high = n;
    while (high - low > 1) {
        const std::size_t mid = low + (high - low) / 2;
        if (u < knots_[mid]) high = mid;
        else low = mid;
    }
    return low;
}

int KnotVector::multiplicity(double u) const {
    const auto range = std::equal_range(knots_.begin(), knots_.end(), u);
    return static_cast<int>(range.second - range.first);
}

std::vector<double> KnotVector::interior_breakpoints() const {
    std::vector<double> breaks;
    for (std::size_t i = static_cast<std::size_t>(degree_) + 1; i < control_count(); ++i) {
        if (knots_[i] > domain_begin() && knots_[i] < domain_end() && (breaks.empty() || breaks.back() != knots_[i]))
            breaks.push_back(knots_[i]);
    }
    return breaks;
}

}  // namespace splinelab
