// Every numeric bound of the state format, in one place (docs/state-format.md,
// "Limits", holds the same table; tests/unit/test_state_limits.cpp keeps the
// two in step). The readers in core/state enforce them, the demos read them
// from here, and inside them every number the math computes from a document
// (samples, derivatives, joints, arc length, curvature, figures) is finite.
//
// The bounds are far beyond what a lecture needs and far inside double range:
// products of a few bounded numbers (a weight times a coordinate, a tangent
// times a parameter interval, a cubic's coefficients) stay below about 1e30.
#pragma once

#include <cstddef>

#include "math/knots.hpp"
#include "math/orbit_camera.hpp"
#include "math/subdivision.hpp"

namespace splinelab::state::limits {

// A document is refused before parsing above this size: URLs, imports and
// embedding messages come from anywhere.
inline constexpr std::size_t kMaxStateBytes = std::size_t(1) << 20;
// Arrays inside arrays inside objects: the format itself nests 4 deep
// (surface nets); deeper input is refused before any field is read, so no
// recursive walk (a message quoting the value) can exhaust the stack.
inline constexpr int kMaxNestingDepth = 32;

// |x|, |y|, |z| of every point: a figure spans at most 2e6 units, so a
// distance squared (4e12), a weighted point (1e12) or a cubic's coefficient
// (~1e7) never approaches overflow.
inline constexpr double kMaxCoordinate = 1e6;
// Every component of a tangent vector ("tangents", "end_tangents"). Times a
// parameter interval (at most 2e6) it stays near 1e12.
inline constexpr double kMaxTangent = 1e6;
// Parameters, knots and the marker "t": the domain lies within +-1e6.
inline constexpr double kMaxParameter = 1e6;
// Two distinct neighbouring parameters or knots are at least this far apart:
// second derivatives divide by the gap squared (1e-18), which keeps them
// below about 1e25 for bounded points.
inline constexpr double kMinParameterGap = 1e-9;
// NURBS weights: positive, and within a ratio of 1e12 of each other, so the
// rational quotient and its derivatives keep full range.
inline constexpr double kMinWeight = 1e-6;
inline constexpr double kMaxWeight = 1e6;

// Points in "points" (the vectors "tangents", "weights", "params" and
// "knots" follow it): the piecewise families cost O(n) to build and sample,
// and a page must stay responsive whatever a link or a message holds.
inline constexpr std::size_t kMaxPoints = 100000;
// A local file the user names (the CLI making a figure) is nobody else's
// input, so it may be far larger: 256 MiB, and the points a figure of a
// measured curve might have (10^6 take about 33 MB and seconds to read).
inline constexpr std::size_t kMaxLocalFileBytes = std::size_t(256) << 20;
inline constexpr std::size_t kMaxLocalFilePoints = 2000000;

// What one source of documents may send: the byte limit is checked before
// parsing, the point limit by the readers of the piecewise families.
struct ReadLimits {
    std::size_t bytes;
    std::size_t points;
};
// URL state, file import and postMessage: documents from anywhere.
inline constexpr ReadLimits kSharedDocument{kMaxStateBytes, kMaxPoints};
inline constexpr ReadLimits kLocalFile{kMaxLocalFileBytes, kMaxLocalFilePoints};
// A single Bezier curve and a Lagrange polynomial have degree n - 1 and cost
// O(n^2) to evaluate (de Casteljau) or to build (barycentric weights).
inline constexpr std::size_t kMaxPolynomialPoints = 100;

// B-spline and NURBS degree, and Lane-Riesenfeld subdivision degree.
inline constexpr int kMinDegree = 1;
inline constexpr int kMaxDegree = splinelab::kMaxDegree;
static_assert(kMinDegree == min_lane_riesenfeld_degree && kMaxDegree == max_lane_riesenfeld_degree,
              "one degree range for B-splines and Lane-Riesenfeld subdivision");
// Subdivision: refinement steps; the refined polygon may hold at most
// splinelab::max_subdivision_points points over all levels (the math refuses more).
inline constexpr int kMaxSubdivisionLevels = 8;
// Four-point tension w: the scheme converges to a C1 limit for
// 0 <= w < (sqrt 5 - 1)/8 = 0.154508...; the bound is inclusive, so just below.
inline constexpr double kMaxFourPointTension = 0.1545;
static_assert(kMaxFourPointTension < splinelab::max_four_point_tension, "the math refuses the supremum itself");
// Cardinal-spline tension s: -4..4 covers every shape the slider shows
// (-0.5..1.5) with room; the tangents 2s(p+ - p-)/dt stay bounded.
inline constexpr double kMaxCardinalTension = 4.0;
// Cardinal knot exponent alpha: 0 uniform, 0.5 centripetal, 1 chordal.
inline constexpr double kMaxAlpha = 1.0;
// Keys of a camera path: its rotation-minimizing frame is rebuilt from 64
// samples per segment whenever a key moves, in the frame of a drag.
inline constexpr std::size_t kMaxCameraKeys = 1000;
// Yaw, pitch and roll of a keyed camera orientation, in degrees (absolute
// value): a turn each way, so angles may be written unwrapped.
inline constexpr double kMaxAngleDegrees = 360.0;

// [SECTION] the families with a format of their own (core/state/scenes)

// "duration" in seconds of every animated scene: "animation" and the
// animation lecture's "inverse-kinematics", "blend-shapes" and "skinning";
// "time" runs from 0 to it.
inline constexpr double kMinDuration = 0.5;
inline constexpr double kMaxDuration = 60.0;
// "animation" "key_times": neighbouring keys at least this many seconds
// apart, so a segment lasts a frame or more and u' = 1/gap stays bounded.
inline constexpr double kMinKeyTimeGap = 0.01;
// "surface": |x|, |y|, |z| of the net's points and the camera target (a
// patch the orbit camera frames from at most kMaxCameraDistance).
inline constexpr double kMaxSurfaceCoordinate = 100.0;
// "surface" camera: yaw in degrees (wraps), pitch short of the poles (the
// view's up vector is undefined there), distance to the target.
inline constexpr double kMaxCameraYaw = 180.0;
inline constexpr double kMaxCameraPitch = 85.0;
inline constexpr double kMinCameraDistance = 1.0;
inline constexpr double kMaxCameraDistance = 100.0;
static_assert(kMaxCameraPitch == OrbitCamera::kMaxPitch && kMinCameraDistance == OrbitCamera::kMinDistance &&
                  kMaxCameraDistance == OrbitCamera::kMaxDistance,
              "the camera accepts every document value and keeps its own moves within them");
// "surface": iso lines drawn per direction.
inline constexpr int kMinIsoLines = 2;
inline constexpr int kMaxIsoLines = 24;
// "lagrange" with "runge": true: the number of samples of Runge's function
// (degree 30 already swings by about 1e4 at equispaced nodes).
inline constexpr std::size_t kMaxRungeSamples = 31;
// "bspline" "bezier_step": the knot insertions the Bezier-segments overlay
// shows; a step past the last shows the last, so the bound only keeps the
// count a small integer.
inline constexpr int kMaxBezierStep = 1 << 20;
// "forward-differencing": steps N of the walk (h = 1/N); each is one drawn point.
inline constexpr int kMaxForwardSteps = 10000;
// "compare": one polynomial through many points says nothing new (Lagrange
// oscillates, Bezier shrinks to the centroid) and costs O(n) to O(n^2) per
// sample, so these families are built only up to this many points; the
// interpolation error (O(n) closest-point searches over O(n) pieces) is
// measured up to kMaxMeasuredPoints.
inline constexpr std::size_t kMaxCompareLagrangePoints = 25;
inline constexpr std::size_t kMaxCompareBezierPoints = 40;
inline constexpr std::size_t kMaxMeasuredPoints = 500;

// [SECTION] The animation lecture's 2D scenes (inverse-kinematics,
// blend-shapes, skinning: core/state/scenes/). Their "duration" has
// kMinDuration .. kMaxDuration above.
// Keys of one keyed curve or keyed poses: each evaluation searches them.
inline constexpr std::size_t kMaxAnimationKeys = 64;
// Joint and bone angles in degrees, relative to the previous link; limits
// spanning all 360 degrees make a free joint.
inline constexpr double kMaxJointAngle = 180.0;
// Links of a kinematic chain, and their lengths.
inline constexpr std::size_t kMinChainLinks = 2;
inline constexpr std::size_t kMaxChainLinks = 6;
inline constexpr double kMinLinkLength = 0.01;
inline constexpr double kMaxLinkLength = 1000.0;
// IK iterations per solve (a frame solves once), and the damping lambda of
// damped least squares (a length: 0 is the plain pseudo-inverse).
inline constexpr int kMaxIkIterations = 1000;
inline constexpr double kMaxIkDamping = 10.0;
// Blend shapes: targets, points per shape, strokes, and the weights keyed
// (beyond [0, 1] a target exaggerates or inverts).
inline constexpr std::size_t kMaxBlendTargets = 4;
inline constexpr std::size_t kMaxShapePoints = 2000;
inline constexpr std::size_t kMaxShapeStrokes = 64;
inline constexpr double kMinBlendWeight = -2.0;
inline constexpr double kMaxBlendWeight = 3.0;
// Skinning: bones of the arm, vertex rows along the strip, and the falloff
// (a blend half-width at each joint, as a fraction of the shorter bone).
inline constexpr std::size_t kMinSkinBones = 2;
inline constexpr std::size_t kMaxSkinBones = 3;
inline constexpr int kMinSkinRows = 4;
inline constexpr int kMaxSkinRows = 400;
inline constexpr double kMaxSkinFalloff = 0.5;

}  // namespace splinelab::state::limits
