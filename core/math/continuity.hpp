// Measured continuity at a joint between two curve pieces (lecture: parametric
// continuity C0/C1/C2 matches derivatives, geometric continuity G1/G2 matches
// only tangent direction and curvature, so it survives reparameterisation).
//
//   C0: p_left = p_right                 C1: C0 and p'_left = p'_right
//   C2: C1 and p''_left = p''_right
//   G1: C0 and p'_left, p'_right point the same way (lengths may differ)
//   G2: G1 and equal curvature vectors k = (p'' - (p''.T) T) / |p'|^2,
//       T = p'/|p'| (the curvature times the principal normal)
//
// Derivatives are w.r.t. each piece's own parameter, as evaluated at the joint.
// Tolerances are relative to the scale of what is compared, so the verdicts do
// not change when the whole picture is scaled or moved.
#pragma once

#include <glm/glm.hpp>

namespace splinelab {

// Position and first two derivatives of one piece at the joint.
template <class P>
struct JointSide {
    P position;
    P first;
    P second;
};

struct ContinuityTolerance {
    double relative = 1e-9;  // gaps relative to the compared magnitudes
    double angle = 1e-9;     // radians between the tangents
    // Length of the geometry, for the position gap. 0: use the speeds
    // max(|p'_left|, |p'_right|) (how far one unit of parameter moves); if
    // both are 0 as well, C0 then needs exactly equal positions.
    double length_scale = 0.0;
};

struct ContinuityReport {
    double position_gap;         // |p_right - p_left|
    double first_gap;            // |p'_right - p'_left|
    double second_gap;           // |p''_right - p''_left|
    double tangent_angle;        // radians in [0, pi]; pi when a side has no tangent (p' = 0)
    double speed_ratio;          // |p'_right| / |p'_left| (1 for C1; 0 or inf when a side stops)
    double curvature_left;       // 2D signed, 3D unsigned (see curvature.hpp)
    double curvature_right;
    double curvature_gap;        // |k_right - k_left| of the curvature vectors
    bool c0, c1, c2, g1, g2;
};

template <class P>
ContinuityReport analyze_joint(const JointSide<P>& left, const JointSide<P>& right,
                               const ContinuityTolerance& tolerance = {});

}  // namespace splinelab
