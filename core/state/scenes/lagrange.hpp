// The "lagrange" family (docs/state-format.md, "lagrange"): one polynomial
// through all the points at equispaced, Chebyshev, chord-length or explicit
// parameters; and the page's "runge" switch, whose points are samples of
// Runge's function at the nodes.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "math/lagrange.hpp"
#include "math/piecewise_curve.hpp"
#include "state/json_fields.hpp"

namespace splinelab::state {

template <class P>
struct LagrangeScene {
    std::vector<P> points;
    NodeSpacing nodes = NodeSpacing::Equispaced;
    std::vector<double> params;  // explicit parameters; when set, "nodes" is not used
};

inline const std::vector<std::string> kLagrangeFields = {"points", "nodes", "params"};

template <class P>
Result<LagrangeScene<P>> parse_lagrange(const Json& fields);
template <class P>
Json write_fields(const LagrangeScene<P>& scene);

template <class P>
Result<LagrangeCurve<P>> make_lagrange(const LagrangeScene<P>& scene);
template <class P>
Result<PiecewiseCurve<P>> build_piecewise(const LagrangeScene<P>& scene);
template <class P>
bool closed_of(const LagrangeScene<P>&) {
    return false;
}
template <class P>
Result<std::vector<double>> parameters_of(const LagrangeScene<P>& scene);

// Runge's example f(x) = 1/(1 + 25x²): smooth and bounded, yet its
// equispaced interpolants diverge near ±1 as the degree grows.
double runge_function(double x);
// The samples (xᵢ, f(xᵢ)) at the nodes of `spacing` mapped from [0, 1] to
// x in [-1, 1]. Chord-length parameters come from the points themselves, so
// there the samples stay equispaced in x.
std::vector<glm::dvec2> runge_samples(std::size_t count, NodeSpacing spacing);
// The "runge" switch: when true the points are samples of f at the nodes, so
// only their count is read (2 to limits::kMaxRungeSamples) and `scene.points`
// is replaced by the samples; "params" must then be absent.
Result<bool> read_runge(const Json& fields, LagrangeScene<glm::dvec2>& scene);
// The same rules without the samples, for a reader of any dimension: the
// switch's value for a scene of `points` points, with or without "params".
Result<bool> check_runge(const Json& fields, std::size_t points, bool has_params);

}  // namespace splinelab::state
