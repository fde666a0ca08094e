// Equality of scene values, field by field, so a demo can cache what it
// builds from a scene and rebuild only when the scene changed. One tie() per
// type lists its fields; operator== compares the ties.
#pragma once

#include <tuple>

#include "curve_scene.hpp"

namespace splinelab {

inline auto tie_fields(const CardinalOptions& o) {
    return std::tie(o.tension, o.alpha, o.end_mode, o.closed, o.tangent_rule);
}
template <class P>
auto tie_fields(const SplineEnds<P>& e) {
    return std::tie(e.condition, e.start_tangent, e.end_tangent);
}
inline auto tie_fields(const SubdivisionRule& r) { return std::tie(r.scheme, r.degree, r.tension); }

inline bool operator==(const CardinalOptions& a, const CardinalOptions& b) { return tie_fields(a) == tie_fields(b); }
template <class P>
bool operator==(const SplineEnds<P>& a, const SplineEnds<P>& b) {
    return tie_fields(a) == tie_fields(b);
}
inline bool operator==(const SubdivisionRule& a, const SubdivisionRule& b) { return tie_fields(a) == tie_fields(b); }

}  // namespace splinelab

namespace splinelab::state {

template <class P>
auto tie_fields(const BezierScene<P>& s) {
    return std::tie(s.points, s.spline, s.joints, s.closed);
}
template <class P>
auto tie_fields(const LagrangeScene<P>& s) {
    return std::tie(s.points, s.nodes, s.params);
}
template <class P>
auto tie_fields(const HermiteScene<P>& s) {
    return std::tie(s.points, s.tangents, s.params);
}
template <class P>
auto tie_fields(const CardinalScene<P>& s) {
    return std::tie(s.points, s.options);
}
template <class P>
auto tie_fields(const NaturalCubicScene<P>& s) {
    return std::tie(s.points, s.ends, s.parameterization, s.params);
}
template <class P>
auto tie_fields(const BSplineScene<P>& s) {
    return std::tie(s.points, s.degree, s.knot_mode, s.knots, s.closed, s.weights, s.rational);
}
template <class P>
auto tie_fields(const SubdivisionScene<P>& s) {
    return std::tie(s.points, s.rule, s.levels, s.closed);
}

// For every scene type above (found by argument-dependent lookup).
template <class S>
auto operator==(const S& a, const S& b) -> decltype(tie_fields(a) == tie_fields(b)) {
    return tie_fields(a) == tie_fields(b);
}
template <class S>
auto operator!=(const S& a, const S& b) -> decltype(tie_fields(a) == tie_fields(b)) {
    return !(a == b);
}

}  // namespace splinelab::state
