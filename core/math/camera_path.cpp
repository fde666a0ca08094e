#include "camera_path.hpp"

#include <algorithm>
#include <cmath>

#include "cardinal.hpp"
#include "i18n/translate.hpp"

namespace splinelab {
namespace {

constexpr glm::dvec3 kWorldUp{0, 0, 1};

// The segment of u and the fraction along it.
std::pair<std::size_t, double> locate(double u, std::size_t segments) {
    const double c = std::clamp(std::isnan(u) ? 0.0 : u, 0.0, double(segments));
    const std::size_t i = std::min(std::size_t(c), segments - 1);
    return {i, c - double(i)};
}

// A unit tangent even where p' = 0 (coincident keys): the chord ahead, or behind.
glm::dvec3 unit_tangent(const PiecewiseCurve<glm::dvec3>& path, double u, const glm::dvec3& previous) {
    const glm::dvec3 d = path.evaluate(u).first;
    if (glm::length(d) > 0.0) return glm::normalize(d);
    const glm::dvec3 chord = path.position(std::min(u + 1e-3, path.end())) - path.position(std::max(u - 1e-3, 0.0));
    return glm::length(chord) > 0.0 ? glm::normalize(chord) : previous;
}

}  // namespace

CameraPose pose_from(const glm::dvec3& position, const Quat& orientation, bool defined) {
    const glm::dmat3 m = matrix_from_quat(orientation);
    return {position, orientation, m[0], m[2], -m[1], defined};
}

Quat look_orientation(const glm::dvec3& forward, const glm::dvec3& up) {
    const glm::dvec3 f = glm::normalize(forward), u = perpendicular_to(f, up);
    return quat_from_matrix(glm::dmat3(f, glm::cross(u, f), u));
}

Result<CameraPath> CameraPath::build(const std::vector<glm::dvec3>& keys, const std::vector<EulerAngles>& orientations,
                                     int samples_per_segment) {
    if (orientations.size() != keys.size())
        return make_error(ErrorCode::invalid, {}, N_("need one orientation per key: {keys} keys, {count} orientations"),
                          {{"keys", std::to_string(keys.size())}, {"count", std::to_string(orientations.size())}});
    if (samples_per_segment < 1) return make_error(ErrorCode::out_of_range, N_("need at least 1 sample per segment"));
    for (const EulerAngles& e : orientations)
        if (!std::isfinite(e.yaw) || !std::isfinite(e.pitch) || !std::isfinite(e.roll))
            return make_error(ErrorCode::not_finite, N_("an orientation is not finite"));
    auto spline = catmull_rom_spline(keys, alpha_uniform, EndMode::Reflect);
    if (!spline) return spline.failure();
    CameraPath c(piecewise_from(spline.value()));
    c.angles_ = orientations;
    c.samples_per_segment_ = samples_per_segment;
    std::vector<Quat> q;
    for (const EulerAngles& e : orientations) q.push_back(quat_from_matrix(matrix_from_euler(e)));
    c.keys_ = same_hemisphere(q);
    const std::size_t n = c.keys_.size();
    for (std::size_t i = 0; i < n; ++i)  // the end keys are their own control points
        c.controls_.push_back(i == 0 || i + 1 == n ? c.keys_[i]
                                                   : squad_control(c.keys_[i - 1], c.keys_[i], c.keys_[i + 1]));
    // The rotation-minimizing frame, sampled; its normal is the camera's up.
    const std::size_t count = c.segments() * std::size_t(samples_per_segment) + 1;
    std::vector<glm::dvec3> points(count), tangents(count);
    glm::dvec3 previous = glm::dvec3(1, 0, 0);
    for (std::size_t k = 0; k < count; ++k) {
        const double u = double(k) / samples_per_segment;
        points[k] = c.path_.position(u);
        tangents[k] = previous = unit_tangent(c.path_, u, previous);
    }
    for (const Frame& f : rotation_minimizing_frames(points, tangents, kWorldUp))
        c.rmf_.push_back(look_orientation(f.tangent, f.normal));
    c.rmf_ = same_hemisphere(c.rmf_);
    return c;
}

EulerAngles CameraPath::euler_at(double u) const {
    const auto [i, t] = locate(u, segments());
    return lerp_angles(angles_[i], angles_[i + 1], t);
}

Quat CameraPath::keyed(double u, OrientationMode mode) const {
    const auto [i, t] = locate(u, segments());
    switch (mode) {
        case OrientationMode::Squad: return squad(keys_[i], keys_[i + 1], controls_[i], controls_[i + 1], t);
        case OrientationMode::EulerAngles: return quat_from_matrix(matrix_from_euler(euler_at(u)));
        default: return quat_normalize(slerp(keys_[i], keys_[i + 1], t));
    }
}

CameraPose CameraPath::pose(double u, OrientationMode mode) const {
    const double c = std::clamp(std::isnan(u) ? 0.0 : u, begin(), end());
    const JointSide<glm::dvec3> d = path_.evaluate(c);
    switch (mode) {
        case OrientationMode::Frenet: {
            const Frame f = frenet_frame(d.first, d.second, kWorldUp);
            // Up is the binormal, so the camera banks into the turn's plane.
            return pose_from(d.position, look_orientation(f.tangent, f.defined ? f.binormal : f.normal), f.defined);
        }
        case OrientationMode::RotationMinimizing: {
            const double s = c * samples_per_segment_;
            const std::size_t k = std::min(std::size_t(s), rmf_.size() - 2);
            // Between samples: the up of the blended neighbours, on the exact tangent.
            const Quat q = slerp(rmf_[k], rmf_[k + 1], s - double(k));
            const glm::dvec3 t = unit_tangent(path_, c, matrix_from_quat(q)[0]);
            return pose_from(d.position, look_orientation(t, matrix_from_quat(q)[2]));
        }
        default: return pose_from(d.position, keyed(c, mode));
    }
}

}  // namespace splinelab
