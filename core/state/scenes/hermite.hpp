// The "hermite" family (docs/state-format.md, "hermite"): cubic segments
// from points and one tangent per point, at optional explicit parameters.
#pragma once

#include <string>
#include <vector>

#include "math/hermite.hpp"
#include "math/piecewise_curve.hpp"
#include "state/json_fields.hpp"

namespace splinelab::state {

template <class P>
struct HermiteScene {
    std::vector<P> points;
    std::vector<P> tangents;     // one per point, w.r.t. the curve parameter
    std::vector<double> params;  // optional; default 0, 1, ..., n-1
};

inline const std::vector<std::string> kHermiteFields = {"points", "tangents", "params"};

template <class P>
Result<HermiteScene<P>> parse_hermite(const Json& fields, std::size_t max_points = limits::kMaxPoints);
template <class P>
Json write_fields(const HermiteScene<P>& scene);

template <class P>
Result<HermiteSpline<P>> make_hermite(const HermiteScene<P>& scene);
template <class P>
Result<PiecewiseCurve<P>> build_piecewise(const HermiteScene<P>& scene);
template <class P>
bool closed_of(const HermiteScene<P>&) {
    return false;
}
template <class P>
Result<std::vector<double>> parameters_of(const HermiteScene<P>& scene);

}  // namespace splinelab::state
