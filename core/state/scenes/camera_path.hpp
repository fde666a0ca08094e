// The camera-path scene as a value: keyed camera positions (a Catmull-Rom
// path), a keyed orientation (yaw, pitch, roll in degrees) at every key, the
// orientation rule to fly with, the timing along the path and the flight's
// progress t, read from and written to the state format's "camera-path"
// fields (docs/state-format.md). Self-contained: the demo, the app and the
// CLI all read it through here.
#pragma once

#include <tuple>
#include <vector>

#include <glm/glm.hpp>

#include "math/camera_path.hpp"
#include "state/json_fields.hpp"

namespace splinelab::state {

// How flight time maps to the path parameter (the keyframe demo's choices).
enum class FlightTiming { Uniform, ArcLength, Ease };

struct CameraPathScene {
    std::vector<glm::dvec3> points;
    std::vector<glm::dvec3> orientations;  // degrees: yaw, pitch, roll; one per point
    OrientationMode orientation = OrientationMode::RotationMinimizing;
    FlightTiming timing = FlightTiming::ArcLength;
};

inline auto tie_fields(const CameraPathScene& s) { return std::tie(s.points, s.orientations, s.orientation, s.timing); }
inline bool operator==(const CameraPathScene& a, const CameraPathScene& b) { return tie_fields(a) == tie_fields(b); }

struct CameraPathDoc {
    CameraPathScene scene;
    double t = 0.0;  // the fraction of the flight's time, 0 .. 1
};

// Missing "orientations" look along the path at every key, level (roll 0).
Result<CameraPathDoc> read_camera_path(const Json& fields);
Json write_camera_path(const CameraPathDoc& doc);

// The keys' orientations in radians, and the path they describe.
std::vector<EulerAngles> orientation_radians(const CameraPathScene& scene);
Result<CameraPath> build_camera_path(const CameraPathScene& scene);

const char* orientation_mode_name(OrientationMode mode);

}  // namespace splinelab::state
