// Cardinal splines and their best-known member, the Catmull-Rom spline.
//
// Names, precisely:
//   - A (cubic) Hermite spline interpolates given points AND given tangents.
//   - A cardinal spline is a Hermite spline whose tangents are derived from
//     the neighbouring points, scaled by a tension s:
//         m_i = 2s (p_(i+1) - p_(i-1)) / (t_(i+1) - t_(i-1)).
//   - The Catmull-Rom spline is the cardinal spline with s = 1/2, the
//     lecture's "difference of neighbours" tangent
//         m_i = (p_(i+1) - p_(i-1)) / (t_(i+1) - t_(i-1)).
//
// Tangents are derivatives w.r.t. the global parameter t. The knots are
//     t_0 = 0,  t_(i+1) = t_i + |p_(i+1) - p_i|^alpha
// with alpha = 0 uniform, 1/2 centripetal, 1 chordal. In the uniform case
// every segment has unit length, t_(i+1) - t_(i-1) = 2, and the tangent
// reduces to the lecture's m_i = s (p_(i+1) - p_(i-1)); Catmull-Rom's Bezier
// handles are then p_i +- (p_(i+1) - p_(i-1)) / 6.
//
// With non-uniform knots the lecture's difference quotient above is one
// choice (TangentRule::ChordDifference). The other (TangentRule::BarryGoldman)
// is the tangent of the Barry-Goldman pyramid, the construction behind the
// non-uniform Catmull-Rom of Yuksel et al. 2011, "Parameterization and
// applications of Catmull-Rom curves": with d = t_i - t_(i-1), e = t_(i+1) - t_i,
//     m_i = 2s [ (p_i - p_(i-1))/d - (p_(i+1) - p_(i-1))/(d+e) + (p_(i+1) - p_i)/e ].
// Only with it does centripetal alpha provably rule out cusps and
// self-intersections within a segment. For uniform knots (d = e = 1) both
// rules give s (p_(i+1) - p_(i-1)).
//
// Every point except the ends has neighbours on both sides; EndMode says what
// stands in for the missing one. A closed curve wraps the neighbours around.
// The result is a HermiteSpline, so evaluation, derivatives and the exact
// Bezier segments come from hermite.hpp.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "hermite.hpp"
#include "result.hpp"

namespace splinelab {

enum class EndMode {
    TangentGuides,  // p_0 and p_(n-1) only steer the end tangents; the curve runs p_1 .. p_(n-2)
    Duplicate,      // phantom p_(-1) = p_0 and p_n = p_(n-1)
    Reflect,        // phantom p_(-1) = 2 p_0 - p_1 and p_n = 2 p_(n-1) - p_(n-2)
};

enum class TangentRule {
    ChordDifference,  // 2s (p_(i+1) - p_(i-1)) / (t_(i+1) - t_(i-1)), the lecture's
    BarryGoldman,     // the non-uniform Catmull-Rom tangent (see above)
};

inline constexpr double alpha_uniform = 0.0;
inline constexpr double alpha_centripetal = 0.5;
inline constexpr double alpha_chordal = 1.0;

struct CardinalOptions {
    double tension = 0.5;  // s; 0.5 is Catmull-Rom, 0 gives zero tangents
    double alpha = alpha_uniform;
    EndMode end_mode = EndMode::Reflect;  // ignored for closed curves
    bool closed = false;
    TangentRule tangent_rule = TangentRule::ChordDifference;  // matters only for alpha > 0
};

// Needs all points and the tension finite, alpha finite and >= 0, and
// >= 2 points (>= 4 with TangentGuides, >= 3 when closed). With alpha > 0 two
// consecutive points on the curve must not coincide (their knot interval
// would be zero). The parameter starts at 0 at the first point on the curve;
// a closed curve ends at the first point again.
template <class P>
Result<HermiteSpline<P>> cardinal_spline(const std::vector<P>& points, const CardinalOptions& options = {});

// cardinal_spline with tension 1/2.
template <class P>
Result<HermiteSpline<P>> catmull_rom_spline(const std::vector<P>& points, double alpha = alpha_uniform,
                                            EndMode end_mode = EndMode::Reflect, bool closed = false);

// The knots t_0 = 0, t_(i+1) = t_i + |p_(i+1) - p_i|^alpha of the given
// points (no phantoms); closed adds the interval back to p_0. 0^0 counts as 1,
// so uniform knots are unit-spaced even where points coincide.
template <class P>
std::vector<double> cardinal_knots(const std::vector<P>& points, double alpha, bool closed = false);

}  // namespace splinelab
