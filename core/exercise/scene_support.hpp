// What a build can grade. Reading a demo's scene for the checks, and the
// checks that measure it, come in one "scene support" per family of scenes
// (scene_support_table.hpp). A build carries the supports it registers: a
// demo file registers its own scene's, so a browser page module holds the
// exercise code of its demo and not the other sixteen demos' readers and
// math; a program that grades every demo without linking the demos (the
// CLI, the tests, the fuzz target, the bench) calls use_every_scene_support().
#pragma once

namespace splinelab::exercise {

struct SceneSupport;

// One per family, each in its *_support.cpp.
const SceneSupport& curve_scene_support();     // the nine curve demos in the plane, as their pages draw them
const SceneSupport& curve_3d_scene_support();  // and in space, as the CLI reads them
const SceneSupport& compare_scene_support();
const SceneSupport& animation_scene_support();
const SceneSupport& camera_path_scene_support();
const SceneSupport& inverse_kinematics_scene_support();
const SceneSupport& blend_shapes_scene_support();
const SceneSupport& skinning_scene_support();
const SceneSupport& forward_differencing_scene_support();
const SceneSupport& surface_scene_support();

// Registering a support twice is harmless (a demo file and
// use_every_scene_support() may both name it).
void use_scene_support(const SceneSupport& support);
// Every support, for a program that grades any demo's exercises.
void use_every_scene_support();

// Registers a support from a static object, as a demo registers itself.
struct SceneSupportUse {
    explicit SceneSupportUse(const SceneSupport& support) { use_scene_support(support); }
};

}  // namespace splinelab::exercise

// SPLINELAB_USE_EXERCISE_SUPPORT(curve_scene_support) beside a demo's
// SPLINELAB_REGISTER_DEMO: its module can grade that demo's exercises.
#define SPLINELAB_USE_EXERCISE_SUPPORT(support) \
    static const ::splinelab::exercise::SceneSupportUse support##_use(::splinelab::exercise::support())
