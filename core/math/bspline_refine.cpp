#include "bspline_refine.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "i18n/translate.hpp"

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
    if (!std::isfinite(u)) return make_error(ErrorCode::invalid, N_("knot to insert is not a finite number"));
    if (u < curve.domain_begin() || u > curve.domain_end()) {
        return make_error(ErrorCode::invalid, {}, N_("knot to insert lies outside the domain [{start}, {end}]"),
                          {{"start", format_number(curve.domain_begin())}, {"end", format_number(curve.domain_end())}});
    }
    if (times < 1)
        return make_error(ErrorCode::invalid, {}, N_("knot must be inserted at least once, got {times}"),
                          {{"times", std::to_string(times)}});
    const int existing = curve.knots().multiplicity(u);
    if (existing + times > curve.degree()) {
        return make_error(ErrorCode::invalid, {},
                          N_("inserting the knot would raise its multiplicity to {multiplicity}, above the degree {degree}"),
                          {{"multiplicity", std::to_string(existing + times)}, {"degree", std::to_string(curve.degree())}});
    }
    BSpline<P> refined = curve;
    for (int r = 0; r < times; ++r) refined = insert_once(refined, u);
    return refined;
}

namespace {

// Inserts u until it has multiplicity p (or already has), so that the span
// beside it starts or ends with a Bezier end point. At most p insertions.
template <class P>
BSpline<P> with_full_multiplicity(BSpline<P> curve, double u) {
    const int missing = curve.degree() - curve.knots().multiplicity(u);
    if (missing <= 0) return curve;
    return insert_knot(curve, u, missing).value();  // u is a knot of the domain, missing <= p
}

}  // namespace

// NURBS Book A5.6 (DecomposeCurve), in one sweep over the spans. A5.6 wants
// clamped ends, so the domain ends are first raised to multiplicity p (at most
// 2p Boehm insertions, O(n p)). Then, span by span, the next breakpoint t_b of
// multiplicity s is inserted p - s times into the current p+1 points only:
// insertion j computes the points with alphas (t_b - t_a) / (t_(a+k) - t_a),
// and its last point is also point r-j of the next span. O(n p^2) in all.
template <class P>
std::vector<BezierPiece<P>> to_bezier_segments(const BSpline<P>& curve) {
    const BSpline<P> clamped =
        with_full_multiplicity(with_full_multiplicity(curve, curve.domain_begin()), curve.domain_end());
    const std::vector<double>& t = clamped.knots().values();
    const std::vector<P>& c = clamped.control();
    const auto p = static_cast<std::size_t>(clamped.degree());
    const double end = clamped.domain_end();

    // a: the last index of the knot value that starts the current span.
    auto a = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), clamped.domain_begin()) - t.begin()) - 1;
    std::vector<P> q(c.begin() + static_cast<std::ptrdiff_t>(a - p), c.begin() + static_cast<std::ptrdiff_t>(a + 1));
    std::vector<P> next(p + 1);
    std::vector<double> alphas(p);
    std::vector<BezierPiece<P>> pieces;
    for (;;) {
        std::size_t b = a + 1;
        const std::size_t first = b;
        while (b + 1 < t.size() && t[b + 1] == t[b]) ++b;
        const std::size_t mult = b - first + 1;
        std::size_t kept = 0;  // next[0..kept-1] come from the insertions
        if (mult < p) {
            const double numer = t[b] - t[a];
            for (std::size_t j = p; j > mult; --j) alphas[j - mult - 1] = numer / (t[a + j] - t[a]);
            const std::size_t r = p - mult;
            for (std::size_t j = 1; j <= r; ++j) {
                const std::size_t s = mult + j;
                for (std::size_t k = p; k >= s; --k) {
                    const double alpha = alphas[k - s];
                    q[k] = alpha * q[k] + (1.0 - alpha) * q[k - 1];
                }
                next[r - j] = q[p];
            }
            kept = r;
        }
        pieces.push_back({t[a], t[b], BezierCurve<P>::from_points(q).value()});
        if (t[b] >= end) break;
        // A knot of multiplicity p+1 (a break) starts the next span afresh.
        for (std::size_t i = kept; i <= p; ++i) next[i] = c[b - p + i];
        std::swap(q, next);
        a = b;
    }
    return pieces;
}

template <class P>
void span_bezier_points(const BSpline<P>& curve, std::size_t a, const P& origin, P* out) {
    const std::vector<double>& t = curve.knots().values();
    const std::vector<P>& c = curve.control();
    const auto p = static_cast<std::size_t>(curve.degree());
    constexpr auto kPoints = static_cast<std::size_t>(kMaxDegree) + 1;
    // alpha[side][r-1][i] = (x - t_g) / (t_(g+p+1-r) - t_g), g = a-p+i, for
    // x = t_a (side 0) and x = t_(a+1) (side 1); the width is at least t_(a+1) - t_a > 0.
    std::array<std::array<std::array<double, kPoints>, kPoints - 1>, 2> alpha{};
    for (std::size_t r = 1; r <= p; ++r) {
        for (std::size_t i = r; i <= p; ++i) {
            const std::size_t g = a - p + i;
            const double width = t[g + p + 1 - r] - t[g];
            alpha[0][r - 1][i] = (t[a] - t[g]) / width;
            alpha[1][r - 1][i] = (t[a + 1] - t[g]) / width;
        }
    }
    std::array<P, kPoints> d;
    for (std::size_t j = 0; j <= p; ++j) {
        for (std::size_t i = 0; i <= p; ++i) d[i] = c[a - p + i] - origin;
        for (std::size_t r = 1; r <= p; ++r) {
            const auto& ratio = alpha[r + j > p ? 1 : 0][r - 1];  // levels 1..p-j at t_a, the rest at t_(a+1)
            for (std::size_t i = p; i >= r; --i) d[i] = glm::mix(d[i - 1], d[i], ratio[i]);
        }
        out[j] = d[p];
    }
}

template Result<BSpline<glm::dvec2>> insert_knot(const BSpline<glm::dvec2>&, double, int);
template Result<BSpline<glm::dvec3>> insert_knot(const BSpline<glm::dvec3>&, double, int);
template std::vector<BezierPiece<glm::dvec2>> to_bezier_segments(const BSpline<glm::dvec2>&);
template std::vector<BezierPiece<glm::dvec3>> to_bezier_segments(const BSpline<glm::dvec3>&);
template void span_bezier_points(const BSpline<glm::dvec2>&, std::size_t, const glm::dvec2&, glm::dvec2*);
template void span_bezier_points(const BSpline<glm::dvec3>&, std::size_t, const glm::dvec3&, glm::dvec3*);

}  // namespace splinelab
