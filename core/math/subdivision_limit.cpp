// The limit curves of the approximating subdivision rules: each is a uniform
// B-spline of a control polygon derived from the original one (see the end
// rules in subdivision.hpp), evaluated span by span with de Boor's algorithm.
#include <array>
#include <optional>

#include "i18n/translate.hpp"
#include "subdivision.hpp"

namespace splinelab {

namespace {

// A uniform B-spline: degree d, control points, and whether they wrap around.
template <class P>
struct UniformBSpline {
    int degree;
    std::vector<P> control;
    bool periodic;

    std::size_t span_count() const {
        const std::size_t d = static_cast<std::size_t>(degree);
        return periodic ? control.size() : control.size() - d;
    }

    // de Boor on integer knots: span s is controlled by c_s .. c_(s+d), t in
    // [0,1]; round r blends neighbours with alpha = (t + d - j) / (d + 1 - r).
    P evaluate(std::size_t span, double t) const {
        const std::size_t d = static_cast<std::size_t>(degree);
        std::array<P, max_lane_riesenfeld_degree + 1> w{};
        for (std::size_t j = 0; j <= d; ++j) w[j] = control[(span + j) % control.size()];
        for (std::size_t r = 1; r <= d; ++r) {
            for (std::size_t j = d; j >= r; --j) {
                const double alpha = (t + double(d) - double(j)) / double(d + 1 - r);
                w[j] = (1.0 - alpha) * w[j - 1] + alpha * w[j];
            }
        }
        return w[d];
    }
};

int limit_degree(const SubdivisionRule& rule) {
    switch (rule.scheme) {
        case SubdivisionScheme::chaikin: return 2;
        case SubdivisionScheme::cubic_bspline: return 3;
        case SubdivisionScheme::lane_riesenfeld: return rule.degree;
        case SubdivisionScheme::four_point: return 0;
    }
    return 0;
}

// The B-spline whose uniform subdivision the rule performs, or nothing when
// the limit has no such form (four-point; open Lane-Riesenfeld for d >= 4).
template <class P>
std::optional<UniformBSpline<P>> limit_spline(const std::vector<P>& p, bool closed, const SubdivisionRule& rule) {
    const int d = limit_degree(rule);
    if (d == 0) return std::nullopt;
    if (closed) {
        // Start each window (p-1)/2 points early, so span i is centred on
        // vertex i (odd degree) or edge i (even degree), as the levels are.
        const std::size_t m = p.size();
        const std::size_t shift = static_cast<std::size_t>((d - 1) / 2) % m;
        std::vector<P> c(m);
        for (std::size_t i = 0; i < m; ++i) c[i] = p[(i + m - shift) % m];
        return UniformBSpline<P>{d, std::move(c), true};
    }
    if (d == 1) return UniformBSpline<P>{1, p, false};
    std::vector<P> c;
    c.reserve(p.size() + 2);
    if (d == 2) {  // doubled end points
        c.push_back(p.front());
        c.insert(c.end(), p.begin(), p.end());
        c.push_back(p.back());
    } else if (d == 3) {  // reflected phantoms
        c.push_back(2.0 * p[0] - p[1]);
        c.insert(c.end(), p.begin(), p.end());
        c.push_back(2.0 * p[p.size() - 1] - p[p.size() - 2]);
    } else {
        return std::nullopt;
    }
    return UniformBSpline<P>{d, std::move(c), false};
}

}  // namespace

template <class P>
std::vector<P> SubdivisionCurve<P>::limit_points() const {
    if (is_interpolating(rule_)) return polygon_;
    const auto spline = limit_spline(polygon_, closed_, rule_);
    std::vector<P> pts;
    if (spline) {
        const std::size_t spans = spline->span_count();
        pts.reserve(spans + 1);
        for (std::size_t s = 0; s < spans; ++s) pts.push_back(spline->evaluate(s, 0.0));
        if (!closed_) pts.push_back(spline->evaluate(spans - 1, 1.0));
        return pts;
    }
    // Open Lane-Riesenfeld, d >= 4: the kept ends and the knots of the spans
    // that lie wholly inside the polygon.
    const UniformBSpline<P> inner{rule_.degree, polygon_, false};
    const std::size_t spans = inner.span_count();
    pts.reserve(spans + 3);
    pts.push_back(polygon_.front());
    for (std::size_t s = 0; s < spans; ++s) pts.push_back(inner.evaluate(s, 0.0));
    pts.push_back(inner.evaluate(spans - 1, 1.0));
    pts.push_back(polygon_.back());
    return pts;
}

namespace {

// No closed form for a scheme's limit: one whole sentence per scheme and kind
// of polygon; Lane-Riesenfeld names its {degree}.
const char* no_closed_form_template(SubdivisionScheme scheme, bool closed) {
    switch (scheme) {
        case SubdivisionScheme::chaikin:
            return closed ? N_("the limit of closed Chaikin subdivision has no closed form to sample")
                          : N_("the limit of open Chaikin subdivision has no closed form to sample");
        case SubdivisionScheme::cubic_bspline:
            return closed ? N_("the limit of closed cubic B-spline subdivision has no closed form to sample")
                          : N_("the limit of open cubic B-spline subdivision has no closed form to sample");
        case SubdivisionScheme::four_point:
            return closed ? N_("the limit of closed four-point subdivision has no closed form to sample")
                          : N_("the limit of open four-point subdivision has no closed form to sample");
        case SubdivisionScheme::lane_riesenfeld:
            return closed ? N_("the limit of closed Lane-Riesenfeld subdivision of degree {degree} has no closed form to sample")
                          : N_("the limit of open Lane-Riesenfeld subdivision of degree {degree} has no closed form to sample");
    }
    return closed ? N_("the limit of closed unknown subdivision has no closed form to sample")
                  : N_("the limit of open unknown subdivision has no closed form to sample");
}

}  // namespace

template <class P>
Result<std::vector<P>> SubdivisionCurve<P>::sample_limit_curve(int samples_per_span) const {
    if (samples_per_span < 1 || samples_per_span > 1024) {
        return make_error(ErrorCode::invalid, {}, N_("samples per span must lie in 1..1024, got {got}"),
                          {{"got", std::to_string(samples_per_span)}});
    }
    const auto spline = limit_spline(polygon_, closed_, rule_);
    if (!spline) {
        return make_error(ErrorCode::invalid, {}, no_closed_form_template(rule_.scheme, closed_),
                          {{"degree", std::to_string(rule_.degree)}});
    }
    const std::size_t spans = spline->span_count();
    const auto per_span = static_cast<std::size_t>(samples_per_span);
    const std::size_t total = spans * per_span + (closed_ ? 0 : 1);
    if (total > max_subdivision_points) {
        return make_error(ErrorCode::invalid, {}, N_("sampling would create {count} points, more than the limit of {limit} (2^24)"),
                          {{"count", std::to_string(total)}, {"limit", std::to_string(max_subdivision_points)}});
    }
    std::vector<P> pts;
    pts.reserve(total);
    for (std::size_t s = 0; s < spans; ++s) {
        for (std::size_t k = 0; k < per_span; ++k) pts.push_back(spline->evaluate(s, double(k) / double(per_span)));
    }
    if (!closed_) pts.push_back(spline->evaluate(spans - 1, 1.0));
    return pts;
}

// The class itself is instantiated in subdivision.cpp; these members live here.
template std::vector<glm::dvec2> SubdivisionCurve<glm::dvec2>::limit_points() const;
template std::vector<glm::dvec3> SubdivisionCurve<glm::dvec3>::limit_points() const;
template Result<std::vector<glm::dvec2>> SubdivisionCurve<glm::dvec2>::sample_limit_curve(int) const;
template Result<std::vector<glm::dvec3>> SubdivisionCurve<glm::dvec3>::sample_limit_curve(int) const;

}  // namespace splinelab
