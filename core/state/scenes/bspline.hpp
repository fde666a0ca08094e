// The "bspline" and "nurbs" families (docs/state-format.md, "bspline",
// "nurbs"): degree, uniform, open-uniform or custom knots, open or periodic;
// NURBS add one weight per point.
#pragma once

#include <string>
#include <vector>

#include "math/bspline.hpp"
#include "math/piecewise_curve.hpp"
#include "state/json_fields.hpp"

namespace splinelab::state {

enum class KnotMode { Uniform, OpenUniform, Custom };

template <class P>
struct BSplineScene {
    std::vector<P> points;
    int degree = 3;
    KnotMode knot_mode = KnotMode::OpenUniform;
    std::vector<double> knots;    // Custom only
    bool closed = false;          // periodic; knots are then uniform
    std::vector<double> weights;  // NURBS only (one per point, > 0)
    bool rational = false;        // the "nurbs" demo
};

inline const std::vector<std::string> kBSplineFields = {"points", "degree", "knots", "closed"};
inline const std::vector<std::string> kNurbsFields = {"points", "degree", "knots", "closed", "weights"};

// `rational`: the "nurbs" family (degree 2 by default, "weights").
template <class P>
Result<BSplineScene<P>> parse_bspline(const Json& fields, bool rational, std::size_t max_points = limits::kMaxPoints);
template <class P>
Json write_fields(const BSplineScene<P>& scene);

// The non-rational curve (weights ignored).
template <class P>
Result<BSpline<P>> make_bspline(const BSplineScene<P>& scene);
template <class P>
Result<PiecewiseCurve<P>> build_piecewise(const BSplineScene<P>& scene);
template <class P>
bool closed_of(const BSplineScene<P>& scene) {
    return scene.closed;
}
// The knot vector's values.
template <class P>
Result<std::vector<double>> parameters_of(const BSplineScene<P>& scene);

}  // namespace splinelab::state
