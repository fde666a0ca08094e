#include "state/scenes/camera_path.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "i18n/translate.hpp"
#include "state/overlay_names.hpp"
#include "state/curve_scene.hpp"

namespace splinelab::state {
namespace {

const std::vector<std::pair<const char*, OrientationMode>> kModes = {
    {"frenet", OrientationMode::Frenet},
    {"rotation-minimizing", OrientationMode::RotationMinimizing},
    {"slerp", OrientationMode::Slerp},
    {"squad", OrientationMode::Squad},
    {"euler", OrientationMode::EulerAngles}};
const std::vector<std::pair<const char*, FlightTiming>> kTimings = {
    {"uniform", FlightTiming::Uniform}, {"arc-length", FlightTiming::ArcLength}, {"ease", FlightTiming::Ease}};

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

// Level looks along the path at each key: yaw and pitch of the unit tangent.
std::vector<glm::dvec3> looks_along(const CameraPath& path) {
    std::vector<glm::dvec3> out;
    for (std::size_t i = 0; i <= path.segments(); ++i) {
        const glm::dvec3 f = path.pose(double(i), OrientationMode::RotationMinimizing).forward;
        out.push_back({std::atan2(f.y, f.x) * kDegrees, std::asin(std::clamp(f.z, -1.0, 1.0)) * kDegrees, 0.0});
    }
    return out;
}

}  // namespace

const char* orientation_mode_name(OrientationMode mode) { return choice_name(mode, kModes); }

std::vector<EulerAngles> orientation_radians(const CameraPathScene& scene) {
    std::vector<EulerAngles> out;
    for (const glm::dvec3& a : scene.orientations) out.push_back({a.x / kDegrees, a.y / kDegrees, a.z / kDegrees});
    return out;
}

Result<CameraPath> build_camera_path(const CameraPathScene& scene) {
    return CameraPath::build(scene.points, orientation_radians(scene));
}

Result<CameraPathDoc> read_camera_path(const Json& fields) {
    std::vector<std::string> known = {"points", "orientations", "orientation", "timing"};
    known.insert(known.end(), kCommonFields.begin(), kCommonFields.end());
    if (auto ok = check_known_fields(fields, known); !ok) return ok.failure();
    if (auto ok = check_overlays("camera-path", fields); !ok) return ok.failure();
    auto points = read_points<glm::dvec3>(fields, "points", limits::kMaxCoordinate, limits::kMaxCameraKeys);
    if (!points) return points.failure();
    if (points->size() < 2)
        return make_error(ErrorCode::too_few_points, "points", N_("\"points\" needs at least {count} keys, got {got}"),
                          {{"count", "2"}, {"got", std::to_string(points->size())}});
    CameraPathDoc doc;
    doc.scene.points = points.value();
    if (fields.contains("orientations")) {
        auto looks = read_points<glm::dvec3>(fields, "orientations", limits::kMaxAngleDegrees, limits::kMaxCameraKeys);
        if (!looks) return looks.failure();
        if (looks->size() != points->size())
            return make_error(ErrorCode::invalid, "orientations",
                              N_("\"orientations\" must have one [yaw, pitch, roll] per point ({points}), got {got}"),
                              {{"points", std::to_string(points->size())}, {"got", std::to_string(looks->size())}});
        doc.scene.orientations = looks.value();
    } else {
        doc.scene.orientations.assign(points->size(), glm::dvec3(0.0));
    }
    auto mode = read_choice(fields, "orientation", OrientationMode::RotationMinimizing, kModes);
    if (!mode) return recoded_error(mode.failure(), ErrorCode::invalid, "orientation");
    auto timing = read_choice(fields, "timing", FlightTiming::ArcLength, kTimings);
    if (!timing) return recoded_error(timing.failure(), ErrorCode::invalid, "timing");
    auto t = read_number(fields, "t", 0.0, 0.0, 1.0);
    if (!t) return t.failure();
    doc.scene.orientation = mode.value();
    doc.scene.timing = timing.value();
    doc.t = t.value();
    auto path = build_camera_path(doc.scene);
    if (!path) return path.failure();
    if (!fields.contains("orientations")) doc.scene.orientations = looks_along(path.value());
    return doc;
}

Json write_camera_path(const CameraPathDoc& doc) {
    const CameraPathScene& s = doc.scene;
    return {{"points", write_points(s.points)},
            {"orientations", write_points(s.orientations)},
            {"orientation", orientation_mode_name(s.orientation)},
            {"timing", choice_name(s.timing, kTimings)},
            {"t", doc.t}};
}

}  // namespace splinelab::state
