#include "piecewise_curve.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "bspline_refine.hpp"
#include "i18n/translate.hpp"
#include "lagrange_derivatives.hpp"

namespace splinelab {
namespace {

// p, p', p'' of a Bezier piece mapped from [begin, end]: by the chain rule each
// derivative w.r.t. the global u picks up a factor 1/(end - begin).
template <class P>
CurvePiece<P> bezier_piece(const BezierCurve<P>& curve, double begin, double end) {
    const double inv = 1.0 / (end - begin);
    const BezierCurve<P> d1 = curve.derivative();
    const BezierCurve<P> d2 = d1.derivative();
    return {begin, end, [curve, d1, d2, begin, inv](double u) {
                const double s = std::clamp((u - begin) * inv, 0.0, 1.0);
                return JointSide<P>{curve.evaluate(s), d1.evaluate(s) * inv, d2.evaluate(s) * (inv * inv)};
            }};
}

}  // namespace

template <class P>
Result<PiecewiseCurve<P>> PiecewiseCurve<P>::from_pieces(std::vector<CurvePiece<P>> pieces, bool closed) {
    if (pieces.empty()) return make_error(ErrorCode::invalid, N_("a curve needs at least one piece"));
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        if (!(pieces[i].begin < pieces[i].end) || !pieces[i].evaluate)
            return make_error(ErrorCode::invalid, {}, N_("piece {index} has an empty parameter interval"),
                              {{"index", std::to_string(i)}});
        if (i > 0 && pieces[i].begin != pieces[i - 1].end)
            return make_error(ErrorCode::invalid, {}, N_("piece {index} does not start where the previous one ends"),
                              {{"index", std::to_string(i)}});
    }
    return PiecewiseCurve(std::move(pieces), closed);
}

template <class P>
JointSide<P> PiecewiseCurve<P>::evaluate(double u) const {
    if (!(u >= begin())) u = begin();  // also catches NaN
    if (u > end()) u = end();
    // First piece whose end is beyond u; the last piece owns u == end().
    auto it = std::upper_bound(pieces_.begin(), pieces_.end(), u,
                               [](double v, const CurvePiece<P>& p) { return v < p.end; });
    if (it == pieces_.end()) --it;
    return it->evaluate(u);
}

template <class P>
std::vector<typename PiecewiseCurve<P>::Joint> PiecewiseCurve<P>::joints(const ContinuityTolerance& tolerance) const {
    std::vector<Joint> out;
    for (std::size_t i = 0; i + 1 < pieces_.size(); ++i) {
        const double u = pieces_[i].end;
        out.push_back({u, analyze_joint(pieces_[i].evaluate(u), pieces_[i + 1].evaluate(u), tolerance)});
    }
    if (closed_) {
        out.push_back({end(), analyze_joint(pieces_.back().evaluate(end()), pieces_.front().evaluate(begin()),
                                            tolerance)});
    }
    return out;
}

template <class P>
PiecewiseCurve<P> piecewise_from(const BezierCurve<P>& curve) {
    return PiecewiseCurve<P>::from_pieces({bezier_piece(curve, 0.0, 1.0)}, false).value();
}

template <class P>
PiecewiseCurve<P> piecewise_from(const BezierSpline<P>& spline) {
    std::vector<CurvePiece<P>> pieces;
    for (std::size_t i = 0; i < spline.segment_count(); ++i) {
        const auto seg = spline.segment(i);
        const auto curve = BezierCurve<P>::from_points({seg.begin(), seg.end()}).value();
        pieces.push_back(bezier_piece(curve, double(i), double(i + 1)));
    }
    return PiecewiseCurve<P>::from_pieces(std::move(pieces), spline.closed()).value();
}

template <class P>
PiecewiseCurve<P> piecewise_from(const HermiteSpline<P>& spline, bool closed) {
    std::vector<CurvePiece<P>> pieces;
    const auto& u = spline.params();
    const auto bez = spline.to_bezier_segments();
    for (std::size_t i = 0; i < bez.size(); ++i) {
        const auto curve = BezierCurve<P>::from_points({bez[i].begin(), bez[i].end()}).value();
        pieces.push_back(bezier_piece(curve, u[i], u[i + 1]));
    }
    return PiecewiseCurve<P>::from_pieces(std::move(pieces), closed).value();
}

template <class P>
PiecewiseCurve<P> piecewise_from(const BSpline<P>& curve, bool closed) {
    std::vector<CurvePiece<P>> pieces;
    for (const auto& piece : to_bezier_segments(curve)) pieces.push_back(bezier_piece(piece.curve, piece.begin, piece.end));
    return PiecewiseCurve<P>::from_pieces(std::move(pieces), closed).value();
}

PiecewiseCurve<glm::dvec2> piecewise_from(const NurbsCurve<glm::dvec2>& curve) {
    using P = glm::dvec2;
    // The homogeneous curve A(u) = (w C, w) is a B-spline; split it into
    // Bezier pieces and apply the quotient rule exactly on each:
    //   C = a / w,  C' = (a' - w' C) / w,  C'' = (a'' - 2 w' C' - w'' C) / w.
    using H = typename NurbsCurve<P>::Homogeneous;
    constexpr int d = P::length();
    std::vector<CurvePiece<P>> pieces;
    const auto homog = BSpline<H>::create(curve.homogeneous_control(), curve.knots());
    if (!homog) return piecewise_from(BezierCurve<P>::from_points({curve.evaluate(0.0)}).value());
    for (const auto& hp : to_bezier_segments(homog.value())) {
        const CurvePiece<H> h = bezier_piece(hp.curve, hp.begin, hp.end);
        pieces.push_back({hp.begin, hp.end, [h](double u) {
                              const JointSide<H> a = h.evaluate(u);
                              const double w = a.position[d], w1 = a.first[d], w2 = a.second[d];
                              P c, c1, c2;
                              for (int k = 0; k < d; ++k) c[k] = a.position[k] / w;
                              for (int k = 0; k < d; ++k) c1[k] = (a.first[k] - w1 * c[k]) / w;
                              for (int k = 0; k < d; ++k) c2[k] = (a.second[k] - 2 * w1 * c1[k] - w2 * c[k]) / w;
                              return JointSide<P>{c, c1, c2};
                          }});
    }
    return PiecewiseCurve<P>::from_pieces(std::move(pieces), false).value();
}

template <class P>
PiecewiseCurve<P> piecewise_from(const LagrangeCurve<P>& curve) {
    // Exact derivatives: central differences would step outside the domain at both ends.
    return PiecewiseCurve<P>::from_pieces({{curve.domain_start(), curve.domain_end(),
                                            [curve](double u) {
                                                const LagrangeJet<P> jet = lagrange_derivatives(curve, u);
                                                return JointSide<P>{jet.point, jet.first, jet.second};
                                            }}},
                                          false)
        .value();
}

template <class P>
Result<PiecewiseCurve<P>> piecewise_polyline(const std::vector<P>& points, bool closed) {
    if (points.size() < 2)
        return make_error(ErrorCode::invalid, {}, N_("need at least {count} points, got {got}"),
                          {{"count", "2"}, {"got", std::to_string(points.size())}});
    std::vector<CurvePiece<P>> pieces;
    const std::size_t edges = closed ? points.size() : points.size() - 1;
    for (std::size_t i = 0; i < edges; ++i) {
        const P a = points[i], b = points[(i + 1) % points.size()];
        const double u0 = double(i);
        pieces.push_back({u0, u0 + 1.0, [a, b, u0](double u) {
                              return JointSide<P>{glm::mix(a, b, std::clamp(u - u0, 0.0, 1.0)), b - a, P(0.0)};
                          }});
    }
    return PiecewiseCurve<P>::from_pieces(std::move(pieces), closed);
}

#define SPLINELAB_INSTANTIATE(P)                                                             \
    template class PiecewiseCurve<P>;                                                        \
    template PiecewiseCurve<P> piecewise_from(const BezierCurve<P>&);                        \
    template PiecewiseCurve<P> piecewise_from(const BezierSpline<P>&);                       \
    template PiecewiseCurve<P> piecewise_from(const HermiteSpline<P>&, bool);                \
    template PiecewiseCurve<P> piecewise_from(const BSpline<P>&, bool);                      \
    template PiecewiseCurve<P> piecewise_from(const LagrangeCurve<P>&);                      \
    template Result<PiecewiseCurve<P>> piecewise_polyline(const std::vector<P>&, bool);
SPLINELAB_INSTANTIATE(glm::dvec2)
SPLINELAB_INSTANTIATE(glm::dvec3)
#undef SPLINELAB_INSTANTIATE

}  // namespace splinelab
