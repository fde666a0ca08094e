// The "bezier" family (docs/state-format.md, "bezier"): one curve of any
// degree, or a spline path of cubic segments with corner, aligned and smooth
// joints. Its fields, reader, writer and builders; curve_scene.cpp lists it.
#pragma once

#include <string>
#include <vector>

#include "math/bezier_spline.hpp"
#include "math/piecewise_curve.hpp"
#include "state/json_fields.hpp"

namespace splinelab::state {

template <class P>
struct BezierScene {
    std::vector<P> points;          // curve: the control points; spline: a0 h0+ h1- a1 h1+ ... (3k+1 points)
    bool spline = false;            // a piecewise cubic Bezier spline instead of one curve
    std::vector<JointType> joints;  // spline: one per anchor
    bool closed = false;            // spline only: 3k points, the last segment returns to a0
};

inline const std::vector<std::string> kBezierFields = {"points", "spline", "joints", "closed"};

template <class P>
Result<BezierScene<P>> parse_bezier(const Json& fields, std::size_t max_points = limits::kMaxPoints);
template <class P>
Json write_fields(const BezierScene<P>& scene);

// The Bezier spline of a scene with spline = true (points a0, out0, in1, a1,
// ...; "joints" empty or one per anchor; the ends of an open path are corners).
template <class P>
Result<BezierSpline<P>> make_bezier_spline(const BezierScene<P>& scene);
// The scene of a spline, in the same point layout. `joints` gives the types to
// store (the user's choice, also at open ends); missing entries take the
// spline's own.
template <class P>
BezierScene<P> bezier_scene_from_spline(const BezierSpline<P>& spline, const std::vector<JointType>& joints = {});

template <class P>
Result<PiecewiseCurve<P>> build_piecewise(const BezierScene<P>& scene);
template <class P>
bool closed_of(const BezierScene<P>& scene) {
    return scene.spline && scene.closed;
}
// Segment boundaries: 0, 1 for one curve, 0, 1, ..., k for a path.
template <class P>
Result<std::vector<double>> parameters_of(const BezierScene<P>& scene);

}  // namespace splinelab::state
