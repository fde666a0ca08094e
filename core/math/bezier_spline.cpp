#include "bezier_spline.hpp"

#include <cmath>
#include <string>

#include "validate.hpp"

namespace splinelab {

namespace {

template <class P>
void enforce_joint(Anchor<P>& a) {
    a.handle_in = constrained_opposite_handle(a.joint, a.position, a.handle_out, a.handle_in);
}

}  // namespace

template <class P>
P constrained_opposite_handle(JointType joint, const P& anchor, const P& moved, const P& other) {
    switch (joint) {
        case JointType::Smooth:
            return 2.0 * anchor - moved;
        case JointType::Aligned: {
            const double moved_length = glm::length(moved - anchor);
            if (!(moved_length > 0.0)) return other;
            return anchor - (glm::length(other - anchor) / moved_length) * (moved - anchor);
        }
        case JointType::Corner:
            break;
    }
    return other;
}

template <class P>
Result<BezierSpline<P>> BezierSpline<P>::from_anchors(std::vector<Anchor<P>> anchors, bool closed) {
    if (auto e = check_count(anchors, 2, N_("need at least {count} anchors, got {got} (a segment joins two anchors)"))) return *e;
    for (std::size_t i = 0; i < anchors.size(); ++i) {
        const MessageArgs index = {{"index", std::to_string(i)}};
        if (!is_finite(anchors[i].position))
            return make_error(ErrorCode::invalid, {}, N_("anchor[{index}] position is not a finite number"), index);
        if (!is_finite(anchors[i].handle_in))
            return make_error(ErrorCode::invalid, {}, N_("anchor[{index}] in-handle is not a finite number"), index);
        if (!is_finite(anchors[i].handle_out))
            return make_error(ErrorCode::invalid, {}, N_("anchor[{index}] out-handle is not a finite number"), index);
    }
    for (std::size_t i = 0; i < anchors.size(); ++i) {
        enforce_joint(anchors[i]);
        if (!is_finite(anchors[i].handle_in)) {
            return make_error(ErrorCode::invalid, {},
                              N_("anchor[{index}] in-handle is out of double range after enforcing its joint"),
                              {{"index", std::to_string(i)}});
        }
    }
    return BezierSpline(std::move(anchors), closed);
}

template <class P>
std::array<P, 4> BezierSpline<P>::segment(std::size_t i) const {
    const Anchor<P>& a = anchors_[i];
    const Anchor<P>& b = anchors_[(i + 1) % anchors_.size()];
    return {a.position, a.handle_out, b.handle_in, b.position};
}

template <class P>
std::vector<std::array<P, 4>> BezierSpline<P>::segments() const {
    std::vector<std::array<P, 4>> out;
    out.reserve(segment_count());
    for (std::size_t i = 0; i < segment_count(); ++i) out.push_back(segment(i));
    return out;
}

template <class P>
std::pair<std::size_t, double> BezierSpline<P>::locate(double u) const {
    const double end = double(segment_count());
    if (!(u > 0.0)) return {0, 0.0};
    if (u >= end) return {segment_count() - 1, 1.0};
    const double index = std::floor(u);
    return {static_cast<std::size_t>(index), u - index};
}

// The cubic Bernstein form and its derivatives, inline so evaluation does not
// allocate (BezierCurve works on a vector of any degree).
template <class P>
P BezierSpline<P>::evaluate(double u) const {
    const auto [i, t] = locate(u);
    const auto b = segment(i);
    const double s = 1.0 - t;
    return (s * s * s) * b[0] + (3.0 * s * s * t) * b[1] + (3.0 * s * t * t) * b[2] + (t * t * t) * b[3];
}

template <class P>
P BezierSpline<P>::derivative(double u) const {
    const auto [i, t] = locate(u);
    const auto b = segment(i);
    const double s = 1.0 - t;
    return 3.0 * ((s * s) * (b[1] - b[0]) + (2.0 * s * t) * (b[2] - b[1]) + (t * t) * (b[3] - b[2]));
}

template <class P>
P BezierSpline<P>::second_derivative(double u) const {
    const auto [i, t] = locate(u);
    const auto b = segment(i);
    return 6.0 * ((1.0 - t) * (b[2] - 2.0 * b[1] + b[0]) + t * (b[3] - 2.0 * b[2] + b[1]));
}

template <class P>
bool BezierSpline<P>::move_handle(std::size_t anchor, HandleSide side, const P& q) {
    if (anchor >= anchors_.size() || !is_finite(q)) return false;
    Anchor<P> a = anchors_[anchor];
    P& moved = side == HandleSide::In ? a.handle_in : a.handle_out;
    P& other = side == HandleSide::In ? a.handle_out : a.handle_in;
    moved = q;
    other = constrained_opposite_handle(a.joint, a.position, moved, other);
    if (!is_finite(other)) return false;  // mirrored beyond double range
    anchors_[anchor] = a;
    return true;
}

template <class P>
bool BezierSpline<P>::move_anchor(std::size_t anchor, const P& q) {
    if (anchor >= anchors_.size() || !is_finite(q)) return false;
    Anchor<P> a = anchors_[anchor];
    const P shift = q - a.position;
    a.position = q;
    a.handle_in += shift;
    a.handle_out += shift;
    if (!is_finite(shift) || !is_finite(a.handle_in) || !is_finite(a.handle_out)) return false;
    anchors_[anchor] = a;
    return true;
}

template <class P>
bool BezierSpline<P>::set_joint(std::size_t anchor, JointType joint) {
    if (anchor >= anchors_.size()) return false;
    Anchor<P> a = anchors_[anchor];
    a.joint = joint;
    enforce_joint(a);
    if (!is_finite(a.handle_in)) return false;
    anchors_[anchor] = a;
    return true;
}

template class BezierSpline<glm::dvec2>;
template class BezierSpline<glm::dvec3>;
template glm::dvec2 constrained_opposite_handle(JointType, const glm::dvec2&, const glm::dvec2&, const glm::dvec2&);
template glm::dvec3 constrained_opposite_handle(JointType, const glm::dvec3&, const glm::dvec3&, const glm::dvec3&);

}  // namespace splinelab
