// The compare demo's scene as a value: its points and which families are
// switched on, read from and written to the state format's "compare" fields
// ("points", "families": docs/state-format.md).
#pragma once

#include <tuple>
#include <vector>

#include <glm/glm.hpp>

#include "math/result.hpp"
#include "state/json_fields.hpp"

namespace splinelab::state::compare {

struct CompareScene {
    std::vector<glm::dvec2> points;
    std::vector<bool> enabled;  // one per all_families() entry
};

inline auto tie_fields(const CompareScene& s) { return std::tie(s.points, s.enabled); }
inline bool operator==(const CompareScene& a, const CompareScene& b) { return tie_fields(a) == tie_fields(b); }

// The wave through seven points with every family but centripetal on.
CompareScene default_scene();
// Absent "families" means the default families; each listed once.
Result<CompareScene> read_scene(const state::Json& fields);
state::Json write_scene(const CompareScene& scene);

}  // namespace splinelab::state::compare
