// A perspective camera that orbits a target point, as a value type: yaw and
// pitch (degrees) place the eye on a sphere of radius `distance` around the
// target, with z up. Dragging changes yaw and pitch, the wheel the distance.
//
// Projection goes to the image plane: the normalised device coordinates of a
// square (aspect 1) viewport, x right and y up, so |x|, |y| <= 1 is the field
// of view. A demo uses these image coordinates as its canvas's 2D world
// coordinates and lets View2D map them to pixels, so handles, picking and
// fit-to-view work exactly as for a 2D demo.
#pragma once

#include <glm/glm.hpp>

namespace splinelab {

struct OrbitCamera {
    double yaw = 0.0;       // degrees about +z, from the +x axis
    double pitch = 30.0;    // degrees above the xy plane
    double distance = 8.0;  // from the target
    glm::dvec3 target{0.0};

    static constexpr double kFovY = 35.0;  // degrees
    static constexpr double kNear = 0.05;
    static constexpr double kFar = 1000.0;
    static constexpr double kMaxPitch = 85.0;
    static constexpr double kMinDistance = 1.0;
    static constexpr double kMaxDistance = 100.0;

    glm::dvec3 eye() const;
    // Unit vectors of the view: forward (eye to target), right and up on screen.
    glm::dvec3 forward() const;
    glm::dvec3 right() const;
    glm::dvec3 up() const;

    glm::dmat4 view_matrix() const;        // glm::lookAt
    glm::dmat4 projection_matrix() const;  // glm::perspective, aspect 1

    // Yaw wraps to [-180, 180], pitch is clamped to +-kMaxPitch.
    void orbit(double delta_yaw, double delta_pitch);
    // distance *= factor, clamped to [kMinDistance, kMaxDistance].
    void zoom(double factor);

    struct Projected {
        glm::dvec2 image{0.0};  // image-plane (NDC) x, y
        double depth = 0.0;     // distance in front of the eye along forward()
        bool visible = false;   // in front of the near plane
    };
    // A point behind the near plane gets visible = false and an image
    // position pushed far out in its direction (finite, never NaN).
    Projected project(glm::dvec3 point) const;
    // The same for many points: the view and perspective matrices built once
    // (eye() costs four trigonometric calls, the perspective a tangent),
    // the arithmetic per point as in project().
    struct Projector {
        glm::dmat4 view, perspective;
        Projected operator()(glm::dvec3 point) const;
    };
    Projector projector() const { return {view_matrix(), projection_matrix()}; }

    // The unit direction of the ray from the eye through an image point.
    glm::dvec3 ray(glm::dvec2 image) const;
    // Where that ray meets the plane through `on_plane` parallel to the view
    // plane: the inverse of project() at that point's depth.
    glm::dvec3 unproject(glm::dvec2 image, glm::dvec3 on_plane) const;
    // The point of the line origin + s * direction closest to the ray through
    // `image`; `origin` itself when the line is (nearly) parallel to the ray.
    glm::dvec3 closest_on_line(glm::dvec2 image, glm::dvec3 origin, glm::dvec3 direction) const;
};

}  // namespace splinelab
