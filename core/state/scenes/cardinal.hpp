// The "catmull-rom" family (docs/state-format.md, "catmull-rom"): cardinal
// splines, whose tangents come from the neighbours (tension, knot exponent
// alpha, end mode, tangent rule, open or closed).
#pragma once

#include <string>
#include <vector>

#include "math/cardinal.hpp"
#include "math/piecewise_curve.hpp"
#include "state/json_fields.hpp"

namespace splinelab::state {

template <class P>
struct CardinalScene {
    std::vector<P> points;
    CardinalOptions options;
};

inline const std::vector<std::string> kCardinalFields = {"points", "tension", "alpha", "end", "tangent_rule", "closed"};

template <class P>
Result<CardinalScene<P>> parse_cardinal(const Json& fields, std::size_t max_points = limits::kMaxPoints);
template <class P>
Json write_fields(const CardinalScene<P>& scene);

template <class P>
Result<PiecewiseCurve<P>> build_piecewise(const CardinalScene<P>& scene);
template <class P>
bool closed_of(const CardinalScene<P>& scene) {
    return scene.options.closed;
}
template <class P>
Result<std::vector<double>> parameters_of(const CardinalScene<P>& scene);

}  // namespace splinelab::state
