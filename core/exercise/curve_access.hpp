// The curve a check measures (private to core/exercise): the curve demo's
// own, or the compare family its "family" field names; and the curve as the
// arc_length.hpp interface, whole or one piece, for closest points, lengths
// and extremes.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <glm/glm.hpp>

#include "check_fields.hpp"
#include "check_kinds.hpp"
#include "math/arc_length.hpp"
#include "scene_parts.hpp"
#include "scene_support.hpp"

namespace splinelab::exercise::checks {

// The scene's curve in the plane (glm::dvec2) or in space (dvec3).
// Errors: a demo without a curve ("\"tangent\" checks a curve scene, not
// skinning"), a compare scene without a known "family" (the compare
// support's SceneParts::family_curve), a curve that could not be built.
template <class P>
Result<const PiecewiseCurve<P>*> curve_of(const Json& check, const SceneParts& parts, const std::string& kind);

// `support` with the checks and measures of a curve added, which the curve
// and the compare supports share.
template <class P>
SceneSupport with_curve_kinds(SceneSupport support);

// Calls f(curve, dims) with the scene's curve and its points' dimension.
template <class P, class F>
auto with_curve(const Json& check, const SceneParts& parts, const std::string& kind, F&& f)
    -> decltype(f(std::declval<const PiecewiseCurve<P>&>(), 2)) {
    auto curve = curve_of<P>(check, parts, kind);
    if (!curve) return curve.failure();
    return f(*curve.value(), P::length());
}

template <class P>
auto whole_curve(const PiecewiseCurve<P>& c) {
    return function_curve([&c](double u) { return c.position(u); }, [&c](double u) { return c.evaluate(u).first; },
                          [&c](double u) { return c.evaluate(u).second; }, c.begin(), c.end());
}

// Piece i on its own closed interval, so a joint's one-sided values are exact.
template <class P>
auto piece_curve(const PiecewiseCurve<P>& c, std::size_t i) {
    return function_curve([&c, i](double u) { return c.evaluate_piece(i, u).position; },
                          [&c, i](double u) { return c.evaluate_piece(i, u).first; },
                          [&c, i](double u) { return c.evaluate_piece(i, u).second; }, c.piece_begin(i), c.piece_end(i));
}

template <class P>
glm::dvec3 as_3d(const P& p) {
    glm::dvec3 out(0.0);
    for (int i = 0; i < P::length(); ++i) out[i] = p[i];
    return out;
}

// "u" of the check, inside the curve's domain (an error names "u" if not).
Result<double> curve_parameter(const Json& check, double begin, double end, const char* field = "u");

// The largest value of f(point) over the curve: each piece sampled, the
// best sample refined by golden-section search between its neighbours.
struct CurveExtreme {
    double value = 0.0;
    double u = 0.0;
};
template <class P, class F>
CurveExtreme curve_maximum(const PiecewiseCurve<P>& c, F&& f) {
    const std::size_t pieces = c.piece_count();
    const std::size_t per_piece = std::clamp<std::size_t>(512 / pieces, 2, 32);
    CurveExtreme best{-std::numeric_limits<double>::infinity(), c.begin()};
    std::size_t best_piece = 0;
    double lo = c.begin(), hi = c.begin();
    for (std::size_t i = 0; i < pieces; ++i) {
        const CurvePiece<P>& piece = c.piece(i);
        const double h = (piece.end - piece.begin) / double(per_piece);
        for (std::size_t k = 0; k <= per_piece; ++k) {
            const double u = k == per_piece ? piece.end : piece.begin + h * double(k);
            const double value = f(piece.evaluate(u).position);
            if (value > best.value) {
                best = {value, u};
                best_piece = i;
                lo = std::max(piece.begin, u - h);
                hi = std::min(piece.end, u + h);
            }
        }
    }
    // Golden-section search for the maximum inside [lo, hi] (f is unimodal
    // there once the samples are finer than the curve's wiggles).
    const CurvePiece<P>& piece = c.piece(best_piece);
    const auto at = [&](double u) { return f(piece.evaluate(u).position); };
    constexpr double kInverseGolden = 0.6180339887498949;
    double a = lo, b = hi;
    double x1 = b - kInverseGolden * (b - a), x2 = a + kInverseGolden * (b - a);
    double f1 = at(x1), f2 = at(x2);
    for (int iteration = 0; iteration < 80 && b - a > 1e-15 * std::max(1.0, std::abs(b)); ++iteration) {
        if (f1 < f2) {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + kInverseGolden * (b - a);
            f2 = at(x2);
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - kInverseGolden * (b - a);
            f1 = at(x1);
        }
    }
    if (f1 > best.value) best = {f1, x1};
    if (f2 > best.value) best = {f2, x2};
    return best;
}

}  // namespace splinelab::exercise::checks
