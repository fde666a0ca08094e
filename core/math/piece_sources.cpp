// The adapters of piecewise_curve.hpp: one PieceSource per family, holding the
// family's own arrays and evaluating a piece on demand. Every polynomial
// piece goes through its Bezier form with the arithmetic the lectures use:
// derivative control points n (c_(i+1) - c_i), de Casteljau, and the chain
// rule's factor 1/(end - begin) per derivative for the global parameter.
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>

#include "bspline_refine.hpp"
#include "i18n/translate.hpp"
#include "lagrange_derivatives.hpp"
#include "piecewise_curve.hpp"

namespace splinelab {
namespace {

// de Casteljau in place on level[0..count-1].
template <class P>
P de_casteljau(P* level, std::size_t count, double t) {
    for (std::size_t k = count; k > 1; --k) {
        for (std::size_t i = 0; i + 1 < k; ++i) level[i] = glm::mix(level[i], level[i + 1], t);
    }
    return level[0];
}

// The derivative's control points in place, n (c_(i+1) - c_i); a constant's
// derivative is the single point 0. Returns the new count.
template <class P>
std::size_t differentiate(P* c, std::size_t count) {
    if (count <= 1) {
        c[0] = P(0.0);
        return 1;
    }
    const double n = double(count - 1);
    for (std::size_t i = 0; i + 1 < count; ++i) c[i] = n * (c[i + 1] - c[i]);
    return count - 1;
}

// p, p', p'' of the Bezier piece with these control points, mapped from
// [begin, begin + 1/inv] to [0, 1].
template <class P>
JointSide<P> bezier_jet(const P* control, std::size_t count, double begin, double inv, double u) {
    constexpr std::size_t kStack = static_cast<std::size_t>(kMaxDegree) + 1;
    std::array<P, kStack> level_store, deriv_store;
    std::vector<P> heap;  // only a single Bezier curve of high degree needs it
    P* level = level_store.data();
    P* deriv = deriv_store.data();
    if (count > kStack) {
        heap.resize(2 * count);
        level = heap.data();
        deriv = level + count;
    }
    const double s = std::clamp((u - begin) * inv, 0.0, 1.0);
    std::copy(control, control + count, level);
    std::copy(control, control + count, deriv);
    const P position = de_casteljau(level, count, s);
    std::size_t m = differentiate(deriv, count);
    std::copy(deriv, deriv + m, level);
    const P first = de_casteljau(level, m, s) * inv;
    m = differentiate(deriv, m);
    const P second = de_casteljau(deriv, m, s) * (inv * inv);
    return {position, first, second};
}

template <class P>
class SingleBezier final : public PieceSource<P> {
public:
    explicit SingleBezier(const BezierCurve<P>& curve) : curve_(curve) {}
    JointSide<P> evaluate(std::size_t, double u) const override {
        return bezier_jet(curve_.control().data(), curve_.control().size(), 0.0, 1.0, u);  // on [0, 1]
    }

private:
    BezierCurve<P> curve_;
};

template <class P>
class BezierSplinePieces final : public PieceSource<P> {
public:
    explicit BezierSplinePieces(const BezierSpline<P>& spline) : spline_(spline) {}
    JointSide<P> evaluate(std::size_t i, double u) const override {
        const std::array<P, 4> c = spline_.segment(i);
        const double begin = double(i), end = double(i + 1);
        return bezier_jet(c.data(), c.size(), begin, 1.0 / (end - begin), u);
    }

private:
    BezierSpline<P> spline_;
};

template <class P>
class HermitePieces final : public PieceSource<P> {
public:
    explicit HermitePieces(HermiteSpline<P> spline) : spline_(std::move(spline)) {}
    JointSide<P> evaluate(std::size_t i, double u) const override {
        const std::array<P, 4> c = spline_.segment(i).to_bezier();
        const std::vector<double>& t = spline_.params();
        return bezier_jet(c.data(), c.size(), t[i], 1.0 / (t[i + 1] - t[i]), u);
    }

private:
    HermiteSpline<P> spline_;
};

// A B-spline's pieces are its non-empty spans; each is extracted into Bezier
// form on demand (span_bezier_points), so neither clamped copies of the curve
// nor per-piece control points are kept.
template <class P>
class SpanPieces {
public:
    // Appends each piece's start, then the domain end, to breaks.
    SpanPieces(BSpline<P> curve, std::vector<double>& breaks) : curve_(std::move(curve)) {
        const std::vector<double>& t = curve_.knots().values();
        const auto p = static_cast<std::size_t>(curve_.degree());
        const std::size_t n = curve_.control().size();
        std::size_t count = 0;
        for (std::size_t a = p; a < n; ++a)
            if (t[a] < t[a + 1]) ++count;
        spans_.reserve(count);
        breaks.reserve(count + 1);
        for (std::size_t a = p; a < n; ++a) {
            if (!(t[a] < t[a + 1])) continue;
            spans_.push_back(static_cast<std::uint32_t>(a));
            breaks.push_back(t[a]);
        }
        breaks.push_back(t[n]);
    }
    // In coordinates relative to P_a: derivatives do not depend on the
    // origin, and the rounding stays at the span's size (span_bezier_points).
    JointSide<P> evaluate(std::size_t i, double u) const {
        const std::size_t a = spans_[i];
        const std::vector<double>& t = curve_.knots().values();
        const P origin = curve_.control()[a];
        std::array<P, static_cast<std::size_t>(kMaxDegree) + 1> c;
        span_bezier_points(curve_, a, origin, c.data());
        JointSide<P> jet =
            bezier_jet(c.data(), static_cast<std::size_t>(curve_.degree()) + 1, t[a], 1.0 / (t[a + 1] - t[a]), u);
        jet.position += origin;
        return jet;
    }

private:
    BSpline<P> curve_;
    std::vector<std::uint32_t> spans_;  // the knot index a of each piece's span [t_a, t_(a+1)]
};

template <class P>
class BSplinePieces final : public PieceSource<P> {
public:
    BSplinePieces(BSpline<P> curve, std::vector<double>& breaks) : spans_(std::move(curve), breaks) {}
    JointSide<P> evaluate(std::size_t i, double u) const override { return spans_.evaluate(i, u); }

private:
    SpanPieces<P> spans_;
};

// The homogeneous curve A(u) = (w C, w) is a B-spline; the quotient rule on
// each of its pieces is exact:
//   C = a / w,  C' = (a' - w' C) / w,  C'' = (a'' - 2 w' C' - w'' C) / w.
class NurbsPieces final : public PieceSource<glm::dvec2> {
public:
    using P = glm::dvec2;
    using H = NurbsCurve<P>::Homogeneous;
    NurbsPieces(BSpline<H> homogeneous, std::vector<double>& breaks) : spans_(std::move(homogeneous), breaks) {}
    JointSide<P> evaluate(std::size_t i, double u) const override {
        constexpr int d = P::length();
        const JointSide<H> a = spans_.evaluate(i, u);
        const double w = a.position[d], w1 = a.first[d], w2 = a.second[d];
        P c, c1, c2;
        for (int k = 0; k < d; ++k) c[k] = a.position[k] / w;
        for (int k = 0; k < d; ++k) c1[k] = (a.first[k] - w1 * c[k]) / w;
        for (int k = 0; k < d; ++k) c2[k] = (a.second[k] - 2 * w1 * c1[k] - w2 * c[k]) / w;
        return {c, c1, c2};
    }

private:
    SpanPieces<H> spans_;
};

template <class P>
class LagrangePiece final : public PieceSource<P> {
public:
    explicit LagrangePiece(const LagrangeCurve<P>& curve) : curve_(curve) {}
    // Exact derivatives: central differences would step outside the domain at both ends.
    JointSide<P> evaluate(std::size_t, double u) const override {
        const LagrangeJet<P> jet = lagrange_derivatives(curve_, u);
        return {jet.point, jet.first, jet.second};
    }

private:
    LagrangeCurve<P> curve_;
};

template <class P>
class PolylinePieces final : public PieceSource<P> {
public:
    explicit PolylinePieces(std::vector<P> points) : points_(std::move(points)) {}
    JointSide<P> evaluate(std::size_t i, double u) const override {
        const P a = points_[i], b = points_[(i + 1) % points_.size()];
        const double u0 = double(i);
        return {glm::mix(a, b, std::clamp(u - u0, 0.0, 1.0)), b - a, P(0.0)};
    }

private:
    std::vector<P> points_;
};

// Breakpoints 0, 1, ..., count.
std::vector<double> unit_breaks(std::size_t count) {
    std::vector<double> breaks(count + 1);
    for (std::size_t i = 0; i <= count; ++i) breaks[i] = double(i);
    return breaks;
}

template <class P>
PiecewiseCurve<P> curve_of(std::vector<double> breaks, std::shared_ptr<const PieceSource<P>> source, bool closed) {
    return PiecewiseCurve<P>::from_source(std::move(breaks), std::move(source), closed).value();
}

}  // namespace

template <class P>
PiecewiseCurve<P> piecewise_from(const BezierCurve<P>& curve) {
    return curve_of<P>({0.0, 1.0}, std::make_shared<const SingleBezier<P>>(curve), false);
}

template <class P>
PiecewiseCurve<P> piecewise_from(const BezierSpline<P>& spline) {
    return curve_of<P>(unit_breaks(spline.segment_count()), std::make_shared<const BezierSplinePieces<P>>(spline),
                       spline.closed());
}

template <class P>
PiecewiseCurve<P> piecewise_from(HermiteSpline<P> spline, bool closed) {
    std::vector<double> breaks = spline.params();
    return curve_of<P>(std::move(breaks), std::make_shared<const HermitePieces<P>>(std::move(spline)), closed);
}

template <class P>
PiecewiseCurve<P> piecewise_from(BSpline<P> curve, bool closed) {
    std::vector<double> breaks;
    auto source = std::make_shared<const BSplinePieces<P>>(std::move(curve), breaks);
    return curve_of<P>(std::move(breaks), std::move(source), closed);
}

PiecewiseCurve<glm::dvec2> piecewise_from(NurbsCurve<glm::dvec2> curve) {
    using P = glm::dvec2;
    using H = NurbsCurve<P>::Homogeneous;
    const P start = curve.evaluate(0.0);
    auto [control, knots] = std::move(curve).take_homogeneous();
    auto homog = BSpline<H>::create(std::move(control), std::move(knots));
    if (!homog) return piecewise_from(BezierCurve<P>::from_points({start}).value());
    std::vector<double> breaks;
    auto source = std::make_shared<const NurbsPieces>(std::move(homog).value(), breaks);
    return curve_of<P>(std::move(breaks), std::move(source), false);
}

template <class P>
PiecewiseCurve<P> piecewise_from(const LagrangeCurve<P>& curve) {
    return curve_of<P>({curve.domain_start(), curve.domain_end()}, std::make_shared<const LagrangePiece<P>>(curve), false);
}

template <class P>
Result<PiecewiseCurve<P>> piecewise_polyline(std::vector<P> points, bool closed) {
    if (points.size() < 2)
        return make_error(ErrorCode::invalid, {}, N_("need at least {count} points, got {got}"),
                          {{"count", "2"}, {"got", std::to_string(points.size())}});
    const std::size_t edges = closed ? points.size() : points.size() - 1;
    return PiecewiseCurve<P>::from_source(unit_breaks(edges), std::make_shared<const PolylinePieces<P>>(std::move(points)),
                                          closed);
}

#define SPLINELAB_INSTANTIATE(P)                                                      \
    template PiecewiseCurve<P> piecewise_from(const BezierCurve<P>&);                 \
    template PiecewiseCurve<P> piecewise_from(const BezierSpline<P>&);                \
    template PiecewiseCurve<P> piecewise_from(HermiteSpline<P>, bool);                \
    template PiecewiseCurve<P> piecewise_from(BSpline<P>, bool);                      \
    template PiecewiseCurve<P> piecewise_from(const LagrangeCurve<P>&);               \
    template Result<PiecewiseCurve<P>> piecewise_polyline(std::vector<P>, bool);
SPLINELAB_INSTANTIATE(glm::dvec2)
SPLINELAB_INSTANTIATE(glm::dvec3)
#undef SPLINELAB_INSTANTIATE

}  // namespace splinelab
