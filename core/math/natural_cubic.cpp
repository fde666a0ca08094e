#include "natural_cubic.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "i18n/translate.hpp"
#include "validate.hpp"

namespace splinelab {

namespace {

// The whole sentence for too few points under each end condition.
const char* too_few_template(EndCondition condition) {
    switch (condition) {
        case EndCondition::Natural: return N_("need at least {count} points, got {got} (natural end conditions)");
        case EndCondition::Clamped: return N_("need at least {count} points, got {got} (clamped end conditions)");
        case EndCondition::Closed: return N_("need at least {count} points, got {got} (a closed spline)");
        case EndCondition::NotAKnot: return N_("need at least {count} points, got {got} (not-a-knot end conditions)");
    }
    return N_("need at least {count} points, got {got}");
}

template <class P>
std::optional<Error> check_points(const std::vector<P>& points, EndCondition condition) {
    if (auto e = check_count(points, minimum_points(condition), too_few_template(condition))) return e;
    return check_finite(points, N_("point[{index}] is not a finite number"));
}

}  // namespace

std::size_t minimum_points(EndCondition condition) {
    switch (condition) {
        case EndCondition::Natural:
        case EndCondition::Clamped: return 2;
        case EndCondition::Closed: return 3;
        case EndCondition::NotAKnot: return 4;
    }
    return 2;
}

template <class P>
Result<std::vector<double>> cubic_spline_parameters(const std::vector<P>& points, Parameterization kind,
                                                    bool closed) {
    if (auto e = check_count(points, 1, N_("need at least {count} points, got {got}"))) return *e;
    if (auto e = check_finite(points, N_("point[{index}] is not a finite number"))) return *e;
    const std::size_t n = points.size();
    const std::size_t count = closed ? n + 1 : n;
    // Reserved and appended, not sized: each value is written once, so a cold
    // build's fresh pages are not zero-filled first.
    std::vector<double> params;
    params.reserve(count);
    params.push_back(0.0);
    for (std::size_t i = 1; i < count; ++i) {
        if (kind == Parameterization::Uniform) {
            params.push_back(double(i));
            continue;
        }
        const std::size_t j = i == n ? 0 : i;  // the closing chord returns to points[0]
        const double chord = glm::length(points[j] - points[i - 1]);
        if (!(chord > 0.0)) {
            return make_error(ErrorCode::coincident_points, "points[" + std::to_string(j) + "]",
                              N_("point[{first}] and point[{second}] coincide, so chord-length parameters give a zero interval"),
                              {{"first", std::to_string(i - 1)}, {"second", std::to_string(j)}});
        }
        params.push_back(params[i - 1] + chord);
        if (!std::isfinite(params[i])) {
            return make_error(ErrorCode::invalid, {},
                              N_("the chord from point[{first}] to point[{second}] (or the running length up to it) is beyond double range"),
                              {{"first", std::to_string(i - 1)}, {"second", std::to_string(j)}});
        }
    }
    return params;
}

namespace {

// Segment i runs from points[i] to points[i+1] (to points[0] for the seam of
// a closed curve): its parameter interval h and chord slope d = delta p / h.
template <class P>
struct SegmentSlope {
    double h;
    P d;
};

template <class P>
SegmentSlope<P> segment_slope(const std::vector<P>& points, const std::vector<double>& params, std::size_t i) {
    const std::size_t n = points.size();
    const double h = params[i + 1] - params[i];
    return {h, (points[i + 1 == n ? 0 : i + 1] - points[i]) / h};
}

// The C2 condition at the knot between segments `left` and `right`.
template <class P>
TridiagonalRow<P> c2_row(const SegmentSlope<P>& left, const SegmentSlope<P>& right) {
    return {right.h, 2.0 * (left.h + right.h), left.h, 3.0 * (right.h * left.d + left.h * right.d)};
}

// Assembles each row as the solver asks for it, so no bands are stored: one
// pass forward (assemble + eliminate), one back. Inputs are already validated.
template <class P>
Result<HermiteSpline<P>> solve_for_tangents(std::vector<P> points, std::vector<double> params,
                                            const SplineEnds<P>& ends, NaturalCubicWorkspace& ws) {
    const EndCondition condition = ends.condition;
    const bool closed = condition == EndCondition::Closed;
    const std::size_t n = points.size();
    const std::size_t segments = closed ? n : n - 1;
    const SegmentSlope<P> first = segment_slope(points, params, 0);
    const SegmentSlope<P> last = segment_slope(points, params, segments - 1);  // the seam when closed
    // Not-a-knot couples two segments at each end (n >= 4 there).
    const SegmentSlope<P> second = segments > 1 ? segment_slope(points, params, 1) : first;
    const SegmentSlope<P> before_last = segments > 1 ? segment_slope(points, params, segments - 2) : last;

    const auto first_row = [&]() -> TridiagonalRow<P> {
        switch (condition) {
            // p''(u_0) of the first segment's Hermite form is (6 d_0 - 4 m_0 - 2 m_1) / h_0.
            case EndCondition::Natural: return {0.0, 2.0, 1.0, 3.0 * first.d};
            case EndCondition::Clamped: return {0.0, 1.0, 0.0, ends.start_tangent};
            case EndCondition::Closed: return c2_row(last, first);
            case EndCondition::NotAKnot: break;
        }
        const double h0 = first.h, h1 = second.h;
        return {0.0, h1, h0 + h1, ((3.0 * h0 + 2.0 * h1) * h1 * first.d + h0 * h0 * second.d) / (h0 + h1)};
    };
    const auto last_row = [&]() -> TridiagonalRow<P> {
        switch (condition) {
            case EndCondition::Natural: return {1.0, 2.0, 0.0, 3.0 * last.d};
            case EndCondition::Clamped: return {0.0, 1.0, 0.0, ends.end_tangent};
            case EndCondition::Closed: return c2_row(before_last, last);
            case EndCondition::NotAKnot: break;
        }
        const double a = before_last.h, b = last.h;
        return {a + b, a, 0.0, (b * b * before_last.d + (2.0 * a + 3.0 * b) * a * last.d) / (a + b)};
    };

    SegmentSlope<P> left = first;  // the segment ending at knot i
    const auto row = [&](std::size_t i) -> TridiagonalRow<P> {
        if (i == 0) return first_row();
        if (i == n - 1) return last_row();
        const SegmentSlope<P> right = segment_slope(points, params, i);
        const TridiagonalRow<P> r = c2_row(left, right);
        left = right;
        return r;
    };

    std::vector<P> tangents;
    tangents.reserve(closed ? n + 1 : n);
    const auto failed = closed ? solve_tridiagonal_cyclic_generated(n, row, tangents, ws.scratch)
                               : solve_tridiagonal_generated(n, row, tangents, ws.scratch);
    if (failed) return *failed;
    if (closed) {
        points.reserve(n + 1);  // exactly one more, not a doubling
        points.push_back(points.front());
        tangents.push_back(tangents.front());
    }
    return HermiteSpline<P>::from_tangents(std::move(points), std::move(tangents), std::move(params));
}

template <class P>
std::optional<Error> check_clamped_tangents(const SplineEnds<P>& ends) {
    if (ends.condition != EndCondition::Clamped) return std::nullopt;
    if (!is_finite(ends.start_tangent)) return make_error(ErrorCode::invalid, N_("start tangent is not a finite number"));
    if (!is_finite(ends.end_tangent)) return make_error(ErrorCode::invalid, N_("end tangent is not a finite number"));
    return std::nullopt;
}

}  // namespace

template <class P>
Result<HermiteSpline<P>> natural_cubic_spline(std::vector<P> points, Parameterization kind,
                                              const SplineEnds<P>& ends) {
    NaturalCubicWorkspace workspace;
    return natural_cubic_spline(std::move(points), kind, ends, workspace);
}

template <class P>
Result<HermiteSpline<P>> natural_cubic_spline(std::vector<P> points, Parameterization kind,
                                              const SplineEnds<P>& ends, NaturalCubicWorkspace& workspace) {
    const EndCondition condition = ends.condition;
    if (auto e = check_count(points, minimum_points(condition), too_few_template(condition))) return *e;
    if (auto e = check_clamped_tangents(ends)) return *e;
    auto params = cubic_spline_parameters(points, kind, ends.condition == EndCondition::Closed);
    if (!params) return params.failure();
    return solve_for_tangents(std::move(points), std::move(params).value(), ends, workspace);
}

template <class P>
Result<HermiteSpline<P>> natural_cubic_spline(std::vector<P> points, std::vector<double> params,
                                              const SplineEnds<P>& ends) {
    NaturalCubicWorkspace workspace;
    return natural_cubic_spline(std::move(points), std::move(params), ends, workspace);
}

template <class P>
Result<HermiteSpline<P>> natural_cubic_spline(std::vector<P> points, std::vector<double> params,
                                              const SplineEnds<P>& ends, NaturalCubicWorkspace& workspace) {
    const bool closed = ends.condition == EndCondition::Closed;
    if (auto e = check_points(points, ends.condition)) return *e;
    if (auto e = check_clamped_tangents(ends)) return *e;
    const std::size_t n = points.size();
    if (params.size() != (closed ? n + 1 : n)) {
        return make_error(ErrorCode::invalid, {},
                          closed ? N_("need one parameter per point plus one for the closing seam: {points} points, {count} parameters")
                                 : N_("need one parameter per point: {points} points, {count} parameters"),
                          {{"points", std::to_string(n)}, {"count", std::to_string(params.size())}});
    }
    if (auto e = check_finite(params, N_("parameter[{index}] is not a finite number"))) return *e;
    for (std::size_t i = 1; i < params.size(); ++i) {
        if (!(params[i] > params[i - 1])) {
            return make_error(ErrorCode::invalid, {},
                              N_("parameters must be strictly increasing: parameter[{index}] is not greater than parameter[{previous}]"),
                              {{"index", std::to_string(i)}, {"previous", std::to_string(i - 1)}});
        }
    }
    return solve_for_tangents(std::move(points), std::move(params), ends, workspace);
}

#define SPLINELAB_INSTANTIATE_NATURAL_CUBIC(P)                                                                    \
    template Result<std::vector<double>> cubic_spline_parameters(const std::vector<P>&, Parameterization, bool); \
    template Result<HermiteSpline<P>> natural_cubic_spline(std::vector<P>, Parameterization,                     \
                                                           const SplineEnds<P>&);                                \
    template Result<HermiteSpline<P>> natural_cubic_spline(std::vector<P>, Parameterization,                     \
                                                           const SplineEnds<P>&, NaturalCubicWorkspace&);        \
    template Result<HermiteSpline<P>> natural_cubic_spline(std::vector<P>, std::vector<double>,                  \
                                                           const SplineEnds<P>&);                                \
    template Result<HermiteSpline<P>> natural_cubic_spline(std::vector<P>, std::vector<double>,                  \
                                                           const SplineEnds<P>&, NaturalCubicWorkspace&);

SPLINELAB_INSTANTIATE_NATURAL_CUBIC(glm::dvec2)
SPLINELAB_INSTANTIATE_NATURAL_CUBIC(glm::dvec3)

#undef SPLINELAB_INSTANTIATE_NATURAL_CUBIC

}  // namespace splinelab
