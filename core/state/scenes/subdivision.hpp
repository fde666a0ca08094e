// The "subdivision" family (docs/state-format.md, "subdivision"): a control
// polygon refined by Chaikin, the cubic B-spline rule, the four-point scheme
// or Lane-Riesenfeld, a number of levels, open or closed.
#pragma once

#include <string>
#include <vector>

#include "math/piecewise_curve.hpp"
#include "math/subdivision.hpp"
#include "state/json_fields.hpp"

namespace splinelab::state {

template <class P>
struct SubdivisionScene {
    std::vector<P> points;
    SubdivisionRule rule;
    int levels = 3;
    bool closed = true;
};

// Degree and tension only mean something for their own scheme; fixing the
// others at their defaults keeps save -> load -> save identical.
void normalize_rule(SubdivisionRule& rule);

inline const std::vector<std::string> kSubdivisionFields = {"points", "scheme", "degree", "tension", "levels", "closed"};

template <class P>
Result<SubdivisionScene<P>> parse_subdivision(const Json& fields, std::size_t max_points = limits::kMaxPoints);
template <class P>
Json write_fields(const SubdivisionScene<P>& scene);

// The polygon after `levels` refinements.
template <class P>
Result<std::vector<P>> refine_subdivision_scene(const SubdivisionScene<P>& scene);
// The same from a scene given up: its points become the curve's, and each
// level is freed once the next is made (the CLI's 10^6-point documents).
template <class P>
Result<std::vector<P>> refine_subdivision_scene(SubdivisionScene<P>&& scene);
// The refined polygon as a piecewise-linear curve.
template <class P>
Result<PiecewiseCurve<P>> build_piecewise(const SubdivisionScene<P>& scene);
template <class P>
bool closed_of(const SubdivisionScene<P>& scene) {
    return scene.closed;
}
// A polygon has no parameters.
template <class P>
Result<std::vector<double>> parameters_of(const SubdivisionScene<P>&) {
    return std::vector<double>{};
}

}  // namespace splinelab::state
