// The surface demo's scene as a value: the 4×4 control net, the orbit
// camera, the render mode, the point (u, v) and the number of iso lines,
// read from and written to the state format's "surface" fields
// (docs/state-format.md); and the nets of its presets.
#pragma once

#include <array>
#include <tuple>
#include <vector>

#include <glm/glm.hpp>

#include "math/bezier_surface.hpp"
#include "math/result.hpp"
#include "state/json_fields.hpp"
#include "math/orbit_camera.hpp"

namespace splinelab::state::surface {

using Net = std::array<std::array<glm::dvec3, 4>, 4>;  // net[i][j]: row i (u), column j (v)

enum class Mode { Wireframe, Shaded };

struct SurfaceDoc {
    Net net{};
    OrbitCamera camera;
    Mode mode = Mode::Shaded;
    double u = 0.35, v = 0.6;
    int lines = 7;
};

inline auto tie_fields(const SurfaceDoc& d) {
    return std::tie(d.net, d.camera.yaw, d.camera.pitch, d.camera.distance, d.camera.target, d.mode, d.u, d.v,
                    d.lines);
}
inline bool operator==(const SurfaceDoc& a, const SurfaceDoc& b) { return tie_fields(a) == tie_fields(b); }

// Missing "camera" fields keep those of `current`.
Result<SurfaceDoc> read_surface(const state::Json& fields, const OrbitCamera& current);
state::Json write_surface(const SurfaceDoc& doc);
state::Json net_json(const Net& net);

// [SECTION] the net's geometry

Result<BezierSurface> surface_of(const Net& net);
// The corners (lo, hi) of the box around the net, and its diagonal's length (>= 1e-3).
std::pair<glm::dvec3, glm::dvec3> net_box(const Net& net);
double net_size(const Net& net);
// "u = 0", "u = 1", "v = 0" or "v = 1" for a boundary row or column of the
// net whose points coincide, else nullptr.
const char* collapsed_edge(const Net& net);

Net flat_net();
Net saddle_net();
Net bump_net();
Net wave_net();
// Row 0 shrinks to one point: the boundary curve u = 0 is a single point,
// so ∂S/∂v vanishes along it and the patch becomes a curved triangle.
Net collapsed_net();

}  // namespace splinelab::state::surface
