// One-sided values of a piecewise curve (private to core/exercise): at a
// joint numbered from 1 as the continuity inspector shows it, or at a
// parameter from the left or the right piece.
#pragma once

#include <string>

#include "check_fields.hpp"
#include "math/piecewise_curve.hpp"

namespace splinelab::exercise::checks {

template <class P>
struct JointSides {
    double u = 0.0;
    JointSide<P> left, right;
};

// "joint" of the check: 1 .. the curve's joint count (a closed curve's seam
// is its last joint). The error says how many joints there are.
template <class P>
Result<int> read_joint(const Json& check, const PiecewiseCurve<P>& curve);
template <class P>
JointSides<P> joint_sides(const PiecewiseCurve<P>& curve, int joint);
// At u: the piece that ends there (left) or starts there (right); at the
// domain's ends the one piece there.
template <class P>
JointSide<P> side_at(const PiecewiseCurve<P>& curve, double u, bool left);

// A tangent C'(u) or C'(joint) as a check names it ("u" or "joint", "side"),
// with words for where: "at u = 0.5", "at joint 1 (left side)".
struct TangentPlace {
    glm::dvec3 vector{0.0};
    std::string where;
};
template <class P>
Result<TangentPlace> read_tangent(const Json& check, const PiecewiseCurve<P>& curve);

}  // namespace splinelab::exercise::checks
