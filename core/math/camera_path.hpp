// A camera flying along a spline: the position follows a Catmull-Rom curve
// through keyed points (one unit of u per segment), and the orientation
// comes from one of five rules, to compare them:
//   Frenet               forward T, up B: flips at inflections, undefined
//                        where the path is straight;
//   rotation-minimizing  forward T, up carried by double reflection from
//                        the world's up at the start: no needless roll;
//   slerp / squad        keyed orientations (yaw, pitch, roll at every key)
//                        as unit quaternions, by the short arcs;
//   Euler angles         the same keys' three angles, each interpolated on
//                        its own: the camera wobbles, and near pitch ±90°
//                        (gimbal lock) it spins.
// The camera's axes are x forward, y left, z up (euler_angles.hpp); its
// orientation q rotates them onto forward, left and up in the world.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "curve_frames.hpp"
#include "euler_angles.hpp"
#include "piecewise_curve.hpp"
#include "quaternion.hpp"
#include "result.hpp"

namespace splinelab {

enum class OrientationMode { Frenet, RotationMinimizing, Slerp, Squad, EulerAngles };
inline constexpr int kOrientationModeCount = 5;

struct CameraPose {
    glm::dvec3 position{0.0};
    Quat orientation{1, 0, 0, 0};
    glm::dvec3 forward{1, 0, 0}, up{0, 0, 1}, right{0, -1, 0};
    // false where the Frenet frame is undefined: the pose then uses the
    // world's up, made perpendicular to the tangent.
    bool defined = true;
};

// The pose of an orientation q: forward, up and right from its matrix.
CameraPose pose_from(const glm::dvec3& position, const Quat& orientation, bool defined = true);
// The orientation looking along `forward` with `up` (made perpendicular).
Quat look_orientation(const glm::dvec3& forward, const glm::dvec3& up);

class CameraPath {
public:
    // Needs >= 2 finite keys and one orientation per key. The
    // rotation-minimizing frame is sampled `samples_per_segment` times per
    // segment (>= 1).
    static Result<CameraPath> build(const std::vector<glm::dvec3>& keys, const std::vector<EulerAngles>& orientations,
                                    int samples_per_segment = 64);

    const PiecewiseCurve<glm::dvec3>& path() const { return path_; }
    double begin() const { return 0.0; }
    double end() const { return double(path_.piece_count()); }
    std::size_t segments() const { return path_.piece_count(); }

    // The pose at u (clamped to [0, segments()]).
    CameraPose pose(double u, OrientationMode mode) const;
    // The keys' orientations as quaternions, in one hemisphere.
    const std::vector<Quat>& key_orientations() const { return keys_; }
    // The keys' Euler angles at u, interpolated componentwise.
    EulerAngles euler_at(double u) const;

private:
    CameraPath(PiecewiseCurve<glm::dvec3> path) : path_(std::move(path)) {}
    Quat keyed(double u, OrientationMode mode) const;

    PiecewiseCurve<glm::dvec3> path_;
    std::vector<EulerAngles> angles_;
    std::vector<Quat> keys_, controls_;  // squad's inner control points, one per key
    int samples_per_segment_ = 64;
    std::vector<Quat> rmf_;  // at u = k / samples_per_segment_
};

}  // namespace splinelab
