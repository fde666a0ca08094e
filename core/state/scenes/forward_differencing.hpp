// The forward-differencing demo's scene: one cubic Bezier segment, the
// number of steps N, the precision the walk adds in and how far it has
// walked, read from and written to the state format's "forward-differencing"
// fields (docs/state-format.md). The walk's position k is saved as t = k/N.
#pragma once

#include <array>
#include <tuple>

#include <glm/glm.hpp>

#include "math/forward_difference.hpp"
#include "state/json_fields.hpp"

namespace splinelab::state {

struct ForwardDifferencingScene {
    std::array<glm::dvec2, 4> points{};
    int steps = 10;
    Precision precision = Precision::Double;
    int step = 0;  // k of the walk, 0..steps
};

inline auto tie_fields(const ForwardDifferencingScene& s) { return std::tie(s.points, s.steps, s.precision, s.step); }
inline bool operator==(const ForwardDifferencingScene& a, const ForwardDifferencingScene& b) {
    return tie_fields(a) == tie_fields(b);
}

Result<ForwardDifferencingScene> read_forward_differencing(const Json& fields);
Json write_forward_differencing(const ForwardDifferencingScene& scene);

}  // namespace splinelab::state
