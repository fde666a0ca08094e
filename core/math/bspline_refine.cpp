#include "bspline_refine.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace splinelab {

namespace {

// One Boehm insertion, for a u already known to be valid.
template <class P>
BSpline<P> insert_once(const BSpline<P>& curve, double u) {
    const std::vector<double>& t = curve.knots().values();
    const std::vector<P>& c = curve.control();
    const auto p = static_cast<std::size_t>(curve.degree());
    // k: the last index with t_k <= u (at the domain end this is past t_n).
    const auto k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), u) - t.begin()) - 1;
    const auto s = static_cast<std::size_t>(curve.knots().multiplicity(u));
    std::vector<P> q;
    q.reserve(c.size() + 1);
    for (std::size_t i = 0; i + p <= k; ++i) q.push_back(c[i]);  // i <= k-p
    for (std::size_t i = k - p + 1; i <= k - s; ++i) {
        const double a = (u - t[i]) / (t[i + p] - t[i]);
        q.push_back((1.0 - a) * c[i - 1] + a * c[i]);
    }
    for (std::size_t i = k - s; i < c.size(); ++i) q.push_back(c[i]);  // Q_(i+1) = P_i
    std::vector<double> knots(t);
    knots.insert(knots.begin() + static_cast<std::ptrdiff_t>(k + 1), u);
    return BSpline<P>::from_knots(std::move(q), curve.degree(), std::move(knots)).value();
}

}  // namespace

template <class P>
Result<BSpline<P>> insert_knot(const BSpline<P>& curve, double u, int times) {
    if (!std::isfinite(u)) return make_error("knot to insert is not a finite number");
    if (u < curve.domain_begin() || u > curve.domain_end()) {
        return make_error("knot to insert lies outside the domain [" + format_number(curve.domain_begin()) + ", " +
                          format_number(curve.domain_end()) + "]");
    }
    if (times < 1) return make_error("knot must be inserted at least once, got " + std::to_string(times));
    const int existing = curve.knots().multiplicity(u);
    if (existing + times > curve.degree()) {
        return make_error("inserting the knot would raise its multiplicity to " + std::to_string(existing + times) +
                          ", above the degree " + std::to_string(curve.degree()));
    }
    BSpline<P> refined = curve;
    for (int r = 0; r < times; ++r) refined = insert_once(refined, u);
    return refined;
}

template <class P>
std::vector<BezierPiece<P>> to_bezier_segments(const BSpline<P>& curve) {
    const int p = curve.degree();
    std::vector<double> breaks = curve.knots().interior_breakpoints();
    breaks.insert(breaks.begin(), curve.domain_begin());
    breaks.push_back(curve.domain_end());
    BSpline<P> refined = curve;
    for (double b : breaks) {
        const int missing = p - refined.knots().multiplicity(b);
        for (int r = 0; r < missing; ++r) refined = insert_once(refined, b);
    }
    std::vector<BezierPiece<P>> pieces;
    const std::vector<double>& t = refined.knots().values();
    const std::vector<P>& c = refined.control();
    const auto pu = static_cast<std::size_t>(p);
    for (std::size_t k = pu; k < c.size(); ++k) {
        if (!(t[k] < t[k + 1])) continue;
        std::vector<P> points(c.begin() + static_cast<std::ptrdiff_t>(k - pu),
                              c.begin() + static_cast<std::ptrdiff_t>(k + 1));
        pieces.push_back({t[k], t[k + 1], BezierCurve<P>::from_points(std::move(points)).value()});
    }
    return pieces;
}

template Result<BSpline<glm::dvec2>> insert_knot(const BSpline<glm::dvec2>&, double, int);
template Result<BSpline<glm::dvec3>> insert_knot(const BSpline<glm::dvec3>&, double, int);
template std::vector<BezierPiece<glm::dvec2>> to_bezier_segments(const BSpline<glm::dvec2>&);
template std::vector<BezierPiece<glm::dvec3>> to_bezier_segments(const BSpline<glm::dvec3>&);

}  // namespace splinelab
