// Piecewise cubic Bezier paths as drawn in vector tools (Illustrator,
// Inkscape, SVG): anchors on the curve, each with an in- and an out-handle.
// Segment i is the cubic Bezier
//
//   (anchor_i, out-handle_i, in-handle_(i+1), anchor_(i+1))
//
// on the global parameter u in [i, i+1], so every segment has unit length.
// At a joint the one-sided derivatives are 3 (out_i - a_i) and 3 (a_i - in_i)
// (the lecture's p'(0) = 3(P2 - P1), p'(1) = 3(P4 - P3)), which gives the
// three joint types of the lecture's continuity conditions:
//   Corner  - handles free: C0 only, a visible kink.
//   Aligned - handles collinear on opposite sides, lengths free: G1
//             (same tangent direction) but not C1 unless the lengths agree.
//   Smooth  - handles mirrored (in = 2a - out): C1.
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "result.hpp"

namespace splinelab {

enum class JointType { Corner, Aligned, Smooth };
enum class HandleSide { In, Out };

template <class P>
struct Anchor {
    P position;
    P handle_in;   // absolute position of the handle before the anchor
    P handle_out;  // absolute position of the handle after the anchor
    JointType joint = JointType::Corner;
};

template <class P>
class BezierSpline {
public:
    // Needs >= 2 anchors, all coordinates finite. Each joint's constraint is
    // enforced on the way in: the out-handle is kept and the in-handle is
    // mirrored (Smooth) or turned opposite at its own length (Aligned).
    // For an open path the first in-handle and last out-handle are unused.
    static Result<BezierSpline> from_anchors(std::vector<Anchor<P>> anchors, bool closed = false);

    const std::vector<Anchor<P>>& anchors() const { return anchors_; }
    bool closed() const { return closed_; }
    std::size_t segment_count() const { return closed_ ? anchors_.size() : anchors_.size() - 1; }

    // Segment i's control points. Precondition: i < segment_count().
    std::array<P, 4> segment(std::size_t i) const;
    std::vector<std::array<P, 4>> segments() const;

    // u in [0, segment_count()], clamped; NaN maps to 0. An integer u belongs
    // to the segment that starts there. Derivatives are w.r.t. u.
    P evaluate(double u) const;
    P derivative(double u) const;
    P second_derivative(double u) const;

    // Editing, as when a user drags. Each returns false and changes nothing
    // for an index out of range, a non-finite position, or a result that
    // would leave double range.
    //
    // Move one handle to q and restore the joint: Smooth mirrors the other
    // handle through the anchor; Aligned turns the other handle to point
    // opposite, keeping its length; Corner leaves it alone. A handle dragged
    // onto its anchor has no direction, so the other one then stays put.
    bool move_handle(std::size_t anchor, HandleSide side, const P& q);
    // Move an anchor to q; its handles move with it.
    bool move_anchor(std::size_t anchor, const P& q);
    // Change the joint type and enforce it as from_anchors does.
    bool set_joint(std::size_t anchor, JointType joint);

private:
    BezierSpline(std::vector<Anchor<P>> anchors, bool closed) : anchors_(std::move(anchors)), closed_(closed) {}
    // Segment index and local t in [0,1] for u.
    std::pair<std::size_t, double> locate(double u) const;

    std::vector<Anchor<P>> anchors_;
    bool closed_;
};

// The handle opposite to `moved` that satisfies the joint: the mirror image
// for Smooth, the same length as `other` in the opposite direction for
// Aligned, `other` itself for Corner (or when moved == anchor).
template <class P>
P constrained_opposite_handle(JointType joint, const P& anchor, const P& moved, const P& other);

extern template class BezierSpline<glm::dvec2>;
extern template class BezierSpline<glm::dvec3>;

}  // namespace splinelab
