// What a SceneModel holds (private to core/exercise): the demo's scene as
// the core/state reader gives it, and what the checks measure built from it
// once: the curve, the keyframe motion, the camera path, the patch. The
// scene's support (scene_support_table.hpp) fills the slots of its family.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <type_traits>

#include <glm/glm.hpp>

#include "math/bezier_surface.hpp"
#include "math/camera_path.hpp"
#include "math/keyframe_motion.hpp"
#include "math/piecewise_curve.hpp"
#include "scene_model.hpp"
#include "state/curve_scene.hpp"
#include "state/scenes/animation.hpp"
#include "state/scenes/blend_shapes.hpp"
#include "state/scenes/camera_path.hpp"
#include "state/scenes/compare.hpp"
#include "state/scenes/compare_measure.hpp"
#include "state/scenes/forward_differencing.hpp"
#include "state/scenes/inverse_kinematics.hpp"
#include "state/scenes/skinning.hpp"
#include "state/scenes/surface.hpp"

namespace splinelab::exercise {

// A curve demo's scene and its curve (an error when the scene has no curve,
// e.g. fewer points than its degree needs: checks of the curve report it).
template <class P>
struct CurveParts {
    state::CurveScene<P> scene;
    Result<PiecewiseCurve<P>> curve;
};

struct SceneSupport;

struct SceneParts {
    std::string demo;
    const SceneSupport* support = nullptr;  // the support that read the scene
    state::Json normalized;

    std::optional<CurveParts<glm::dvec2>> curve2;
    std::optional<CurveParts<glm::dvec3>> curve3;

    std::optional<state::compare::CompareScene> compare;
    // The compare family that the check's "family" names, for the curve
    // checks (set by the compare support, so a build without it carries none
    // of the families' math); its curves are built when a check first names one.
    Result<const PiecewiseCurve<glm::dvec2>*> (*family_curve)(const state::Json& check, const SceneParts& parts) = nullptr;
    mutable std::map<state::compare::Family, Result<PiecewiseCurve<glm::dvec2>>> compare_curves;

    std::optional<state::AnimationDoc> animation;
    std::optional<Result<anim::KeyframeMotion>> motion;
    std::optional<state::CameraPathDoc> camera;
    std::optional<Result<CameraPath>> camera_path;
    std::optional<state::InverseKinematicsDoc> ik;
    std::optional<state::BlendShapesDoc> blend;
    std::optional<state::SkinningDoc> skinning;
    std::optional<state::ForwardDifferencingScene> forward;
    std::optional<state::surface::SurfaceDoc> surface;
    std::optional<Result<BezierSurface>> patch;
};

// The curve demo's slot for points of type P: curve2 or curve3.
template <class P, class Parts>
auto& curve_slot(Parts& parts) {
    if constexpr (std::is_same_v<P, glm::dvec3>) return parts.curve3;
    else return parts.curve2;
}

}  // namespace splinelab::exercise
