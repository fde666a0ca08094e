// The animation lecture's scene supports, one per demo so that a page
// carries only its own demo's math: each reads its scene with its core/state
// reader, builds what its check measures (the keyframe motion, the camera
// path) and gives that check and its count of points.
#include "scene_support_table.hpp"

namespace splinelab::exercise {
namespace {

using state::Json;

Result<Json> load_animation(const std::string&, const Json& d, SceneParts& parts) {
    SPLINELAB_TRY(fields, read_with(d, state::read_animation, state::write_animation, parts.animation));
    const state::AnimationScene& s = parts.animation->scene;
    parts.motion = anim::KeyframeMotion::build(s.keys, s.interpolation, s.timing, s.duration, s.key_times);
    return fields;
}

Result<Json> load_camera_path(const std::string&, const Json& d, SceneParts& parts) {
    SPLINELAB_TRY(fields, read_with(d, state::read_camera_path, state::write_camera_path, parts.camera));
    parts.camera_path = state::build_camera_path(parts.camera->scene);
    return fields;
}

Result<Json> load_inverse_kinematics(const std::string&, const Json& d, SceneParts& parts) {
    return read_with(d, state::read_inverse_kinematics, state::write_inverse_kinematics, parts.ik);
}

Result<Json> load_blend_shapes(const std::string&, const Json& d, SceneParts& parts) {
    return read_with(d, state::read_blend_shapes, state::write_blend_shapes, parts.blend);
}

Result<Json> load_skinning(const std::string&, const Json& d, SceneParts& parts) {
    return read_with(d, state::read_skinning, state::write_skinning, parts.skinning);
}

Result<double> key_count(const Json&, const SceneParts& p) { return double(p.animation->scene.keys.size()); }
Result<double> camera_point_count(const Json&, const SceneParts& p) { return double(p.camera->scene.points.size()); }
Result<double> link_count(const Json&, const SceneParts& p) { return double(p.ik->scene.links.size()); }
Result<double> vertex_count(const Json&, const SceneParts& p) { return double(p.blend->scene.neutral.size()); }
Result<double> pose_count(const Json&, const SceneParts& p) { return double(p.skinning->scene.keys.size()); }

}  // namespace

// Each support: its demo, its reader, its checks, its numbers (a
// SceneSupport's fields in order).
const SceneSupport& animation_scene_support() {
    static const SceneSupport support{
        {"animation"}, load_animation, {{"speed_variation", checks::speed_variation}}, {{"point_count", key_count}}, {}};
    return support;
}

const SceneSupport& camera_path_scene_support() {
    static const SceneSupport support{
        {"camera-path"}, load_camera_path, {{"camera_up", checks::camera_up}}, {{"point_count", camera_point_count}}, {}};
    return support;
}

const SceneSupport& inverse_kinematics_scene_support() {
    static const SceneSupport support{{"inverse-kinematics"}, load_inverse_kinematics,
                                      {{"ik_reached", checks::ik_reached}}, {{"point_count", link_count}}, {}};
    return support;
}

const SceneSupport& blend_shapes_scene_support() {
    static const SceneSupport support{
        {"blend-shapes"}, load_blend_shapes, {}, {{"point_count", vertex_count}, {"blend_weight", checks::blend_weight_of}}, {}};
    return support;
}

const SceneSupport& skinning_scene_support() {
    static const SceneSupport support{
        {"skinning"}, load_skinning, {{"area_kept", checks::area_kept}}, {{"point_count", pose_count}}, {}};
    return support;
}

}  // namespace splinelab::exercise
