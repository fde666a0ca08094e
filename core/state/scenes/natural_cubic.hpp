// The "natural-cubic" and "natural-cubic-closed" families (docs/state-format.md,
// "natural-cubic"): the C2 interpolating cubic with natural, clamped,
// not-a-knot or closed ends, at uniform, chord-length or explicit parameters.
#pragma once

#include <string>
#include <vector>

#include "math/natural_cubic.hpp"
#include "math/piecewise_curve.hpp"
#include "state/json_fields.hpp"

namespace splinelab::state {

template <class P>
struct NaturalCubicScene {
    std::vector<P> points;
    SplineEnds<P> ends;
    Parameterization parameterization = Parameterization::Uniform;
    std::vector<double> params;  // optional explicit parameters (+1 for the seam when closed)
};

inline const std::vector<std::string> kNaturalCubicFields = {"points", "boundary", "end_tangents", "parameterization",
                                                             "params"};

// `default_boundary`: natural for "natural-cubic", closed for "natural-cubic-closed".
template <class P>
Result<NaturalCubicScene<P>> parse_natural_cubic(const Json& fields, EndCondition default_boundary,
                                                           std::size_t max_points = limits::kMaxPoints);
template <class P>
Json write_fields(const NaturalCubicScene<P>& scene);

template <class P>
Result<HermiteSpline<P>> make_natural_cubic(const NaturalCubicScene<P>& scene);
template <class P>
Result<PiecewiseCurve<P>> build_piecewise(const NaturalCubicScene<P>& scene);
template <class P>
bool closed_of(const NaturalCubicScene<P>& scene) {
    return scene.ends.condition == EndCondition::Closed;
}
template <class P>
Result<std::vector<double>> parameters_of(const NaturalCubicScene<P>& scene);

}  // namespace splinelab::state
