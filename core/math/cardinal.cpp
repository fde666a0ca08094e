#include "cardinal.hpp"

#include <cmath>
#include <optional>
#include <string>

#include "i18n/translate.hpp"
#include "validate.hpp"

namespace splinelab {

namespace {

template <class P>
std::optional<Error> check_cardinal_input(const std::vector<P>& points, const CardinalOptions& o) {
    if (!std::isfinite(o.tension)) return make_error(ErrorCode::invalid, N_("tension is not a finite number"));
    if (!std::isfinite(o.alpha)) return make_error(ErrorCode::invalid, N_("alpha is not a finite number"));
    if (o.alpha < 0.0) return make_error(ErrorCode::invalid, N_("alpha must be >= 0 (0 uniform, 0.5 centripetal, 1 chordal)"));
    if (o.closed) {
        if (auto e = check_count(points, 3, N_("need at least {count} points, got {got} (a closed curve needs three or more)"))) return e;
    } else if (o.end_mode == EndMode::TangentGuides) {
        if (auto e = check_count(points, 4, N_("need at least {count} points, got {got} (the first and last points only guide the end tangents)")))
            return e;
    } else {
        if (auto e = check_count(points, 2, N_("need at least {count} points, got {got} (a segment joins two points)"))) return e;
    }
    return check_finite(points, N_("point[{index}] is not a finite number"));
}

// m_i from the neighbours and the knot intervals d = t_i - t_(i-1),
// e = t_(i+1) - t_i; d + e > 0 is guaranteed by the callers. A zero interval
// can only be a Duplicate phantom: it carries no direction, so Barry-Goldman
// falls back to the chord difference there.
template <class P>
P cardinal_tangent(const P& prev, const P& here, const P& next, double d, double e, const CardinalOptions& o) {
    if (o.tangent_rule == TangentRule::BarryGoldman && d > 0.0 && e > 0.0) {
        return (2.0 * o.tension) * ((here - prev) / d - (next - prev) / (d + e) + (next - here) / e);
    }
    return (2.0 * o.tension / (d + e)) * (next - prev);
}

Error zero_interval_error(std::size_t i, std::size_t j) {
    return make_error(ErrorCode::coincident_points, "points[" + std::to_string(j) + "]",
                      N_("point[{first}] and point[{second}] coincide: with alpha > 0 that is a zero-length knot interval"),
                      {{"first", std::to_string(i)}, {"second", std::to_string(j)}});
}

template <class P>
Result<HermiteSpline<P>> closed_cardinal(const std::vector<P>& points, const CardinalOptions& o) {
    const std::size_t n = points.size();
    std::vector<double> t = cardinal_knots(points, o.alpha, true);  // n + 1 knots
    for (std::size_t i = 0; i < n; ++i) {
        if (!(t[i + 1] > t[i])) return zero_interval_error(i, (i + 1) % n);
    }
    std::vector<P> pts(points);
    pts.push_back(points.front());
    std::vector<P> tangents(n + 1);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t prev = (i + n - 1) % n, next = (i + 1) % n;
        const double interval_before = i == 0 ? t[n] - t[n - 1] : t[i] - t[i - 1];
        tangents[i] = cardinal_tangent(points[prev], points[i], points[next], interval_before, t[i + 1] - t[i], o);
    }
    tangents[n] = tangents[0];
    return HermiteSpline<P>::from_tangents(std::move(pts), std::move(tangents), std::move(t));
}

template <class P>
Result<HermiteSpline<P>> open_cardinal(const std::vector<P>& points, const CardinalOptions& o) {
    const std::size_t n = points.size();
    // q: the points with their end neighbours; the curve runs q[first..last].
    // offset maps q's index back to points' index for messages.
    std::vector<P> q;
    std::size_t first = 1, last = 0, offset = 0;
    if (o.end_mode == EndMode::TangentGuides) {
        q = points;
        last = n - 2;
    } else {
        const bool reflect = o.end_mode == EndMode::Reflect;
        q.reserve(n + 2);
        q.push_back(reflect ? 2.0 * points[0] - points[1] : points[0]);
        q.insert(q.end(), points.begin(), points.end());
        q.push_back(reflect ? 2.0 * points[n - 1] - points[n - 2] : points[n - 1]);
        last = n;
        offset = 1;
    }
    const std::vector<double> t = cardinal_knots(q, o.alpha);
    for (std::size_t j = first; j < last; ++j) {
        if (!(t[j + 1] > t[j])) return zero_interval_error(j - offset, j + 1 - offset);
    }
    std::vector<P> pts(q.begin() + std::ptrdiff_t(first), q.begin() + std::ptrdiff_t(last) + 1);
    std::vector<P> tangents;
    std::vector<double> params;
    tangents.reserve(pts.size());
    params.reserve(pts.size());
    for (std::size_t j = first; j <= last; ++j) {
        // A phantom interval may be zero (Duplicate with alpha > 0), but the
        // traversed one beside it is not, so the span is positive.
        tangents.push_back(cardinal_tangent(q[j - 1], q[j], q[j + 1], t[j] - t[j - 1], t[j + 1] - t[j], o));
        params.push_back(t[j] - t[first]);
    }
    return HermiteSpline<P>::from_tangents(std::move(pts), std::move(tangents), std::move(params));
}

}  // namespace

template <class P>
std::vector<double> cardinal_knots(const std::vector<P>& points, double alpha, bool closed) {
    std::vector<double> t;
    if (points.empty()) return t;
    t.reserve(points.size() + 1);
    t.push_back(0.0);
    const std::size_t intervals = closed ? points.size() : points.size() - 1;
    for (std::size_t i = 0; i < intervals; ++i) {
        const P& next = points[(i + 1) % points.size()];
        t.push_back(t.back() + std::pow(glm::length(next - points[i]), alpha));
    }
    return t;
}

template <class P>
Result<HermiteSpline<P>> cardinal_spline(const std::vector<P>& points, const CardinalOptions& options) {
    if (auto e = check_cardinal_input(points, options)) return *e;
    return options.closed ? closed_cardinal(points, options) : open_cardinal(points, options);
}

template <class P>
Result<HermiteSpline<P>> catmull_rom_spline(const std::vector<P>& points, double alpha, EndMode end_mode,
                                            bool closed) {
    return cardinal_spline(points, CardinalOptions{0.5, alpha, end_mode, closed, TangentRule::ChordDifference});
}

template Result<HermiteSpline<glm::dvec2>> cardinal_spline(const std::vector<glm::dvec2>&, const CardinalOptions&);
template Result<HermiteSpline<glm::dvec3>> cardinal_spline(const std::vector<glm::dvec3>&, const CardinalOptions&);
template Result<HermiteSpline<glm::dvec2>> catmull_rom_spline(const std::vector<glm::dvec2>&, double, EndMode, bool);
template Result<HermiteSpline<glm::dvec3>> catmull_rom_spline(const std::vector<glm::dvec3>&, double, EndMode, bool);
template std::vector<double> cardinal_knots(const std::vector<glm::dvec2>&, double, bool);
template std::vector<double> cardinal_knots(const std::vector<glm::dvec3>&, double, bool);

}  // namespace splinelab
