// The animation lecture's checks, each with the math its demo draws with:
// the particle's speed under its timing (keyframe_motion.hpp), the camera's
// up vector along the flight (camera_path.hpp), the IK chain's end effector
// (kinematic_chain.hpp), the skinned strip's area (skinning.hpp) and a
// blend target's keyed weight (key_curve.hpp).
#include <cmath>
#include <limits>

#include "check_kinds.hpp"
#include "math/key_curve.hpp"
#include "math/kinematic_chain.hpp"

namespace splinelab::exercise::checks {
namespace {

constexpr double kDegreesPerRadian = 57.29577951308232;
// Samples over the motion: the camera-path demo's table measures 400 steps too.
constexpr int kSteps = 400;

std::string percent_text(double share) { return decimal_text(100.0 * share, 1) + "%"; }

}  // namespace

Result<CheckResult> speed_variation(const Json& c, const SceneParts& parts) {
    if (!parts.motion) return wrong_demo("speed_variation", N_("an animation scene"), parts.demo);
    if (!*parts.motion)
        return compose_error(ErrorCode::invalid, "points", N_("the scene's motion cannot be built: {error}"), {},
                             {error_arg("error", parts.motion->failure())});
    const anim::KeyframeMotion& motion = parts.motion->value();
    SPLINELAB_TRY(tolerance, required_number(c, "tolerance", 0.0, 10.0));
    // The mean speed of the whole motion: the path's length over its duration.
    const double mean = motion.length() / motion.duration();
    CheckResult r;
    double worst_time = 0.0;
    if (mean > 0.0) {
        for (int k = 0; k <= kSteps; ++k) {
            const double time = motion.duration() * double(k) / kSteps;
            const double deviation = std::abs(glm::length(motion.exact_at(time).velocity) - mean) / mean;
            if (deviation > r.measured) {
                r.measured = deviation;
                worst_time = time;
            }
        }
    }
    r.pass = r.measured <= tolerance + 1e-12;
    r.measured_text = percent_text(r.measured);
    const std::string mean_text = short_number(mean, 3);
    // TRANSLATORS: {mean} is the mean speed in scene units per second, {share} and {tolerance} percentages.
    r.feedback = r.pass ? say(N_("The speed stays within {tolerance} of its mean {mean} per second."),
                              {{"tolerance", percent_text(tolerance)}, {"mean", mean_text}})
                        : say(N_("The speed differs from its mean {mean} per second by {share} at t = {time} s (tolerance "
                                 "{tolerance}). A constant speed needs time spread over the path by arc length."),
                              {{"mean", mean_text}, {"share", percent_text(r.measured)},
                               {"time", short_number(worst_time, 2)}, {"tolerance", percent_text(tolerance)}});
    return r;
}

Result<CheckResult> camera_up(const Json& c, const SceneParts& parts) {
    if (!parts.camera_path) return wrong_demo("camera_up", N_("a camera-path scene"), parts.demo);
    if (!*parts.camera_path)
        return compose_error(ErrorCode::invalid, "points", N_("the scene's camera path cannot be built: {error}"), {},
                             {error_arg("error", parts.camera_path->failure())});
    const CameraPath& path = parts.camera_path->value();
    const OrientationMode mode = parts.camera->scene.orientation;
    SPLINELAB_TRY(max_step, optional_number(c, "max_step", 20.0, 0.0, 180.0));
    CheckResult r;
    double at = 0.0;
    const double du = path.end() / kSteps;
    glm::dvec3 before = path.pose(0.0, mode).up;
    for (int k = 1; k <= kSteps; ++k) {
        const glm::dvec3 after = path.pose(du * k, mode).up;
        const double turn = kDegreesPerRadian * std::acos(std::clamp(glm::dot(before, after), -1.0, 1.0));
        if (turn > r.measured) {
            r.measured = turn;
            at = du * (k - 0.5);
        }
        before = after;
    }
    r.pass = r.measured <= max_step + 1e-9;
    r.measured_text = degrees_text(r.measured);
    const std::string rule = state::orientation_mode_name(mode);
    const std::string turn = degrees_text(r.measured), u = short_number(at, 2), allowed = degrees_text(max_step);
    // TRANSLATORS: {rule} is the scene's orientation rule as its document names it ("frenet", "fixed-up").
    r.feedback = r.pass ? say(N_("The camera's up vector turns at most {angle} between neighbouring samples."), {{"angle", turn}})
                 : r.measured > 90.0
                     ? say(N_("With {rule} the camera's up vector turns by {angle} near u = {u}: it flips (at most {allowed} "
                              "allowed). An up vector that never flips needs a frame that turns smoothly along the path."),
                           {{"rule", rule}, {"angle", turn}, {"u", u}, {"allowed", allowed}})
                     : say(N_("With {rule} the camera's up vector turns by {angle} near u = {u} (at most {allowed} allowed). "
                              "An up vector that never flips needs a frame that turns smoothly along the path."),
                           {{"rule", rule}, {"angle", turn}, {"u", u}, {"allowed", allowed}});
    return r;
}

Result<CheckResult> ik_reached(const Json& c, const SceneParts& parts) {
    if (!parts.ik) return wrong_demo("ik_reached", N_("an inverse-kinematics scene"), parts.demo);
    SPLINELAB_TRY(tolerance, required_number(c, "tolerance", 0.0));
    const state::InverseKinematicsScene& s = parts.ik->scene;
    const KinematicChain chain = state::make_chain(s);
    const glm::dvec2 effector = end_effector(chain, state::to_radians(s.angles));
    CheckResult r;
    r.measured = glm::length(s.goal - effector);
    r.measured_text = short_number(r.measured, 4);
    for (std::size_t i = 0; i < s.links.size() && i < s.angles.size(); ++i) {
        const state::IkLinkField& link = s.links[i];
        if (s.angles[i] < link.min_degrees - 1e-9 || s.angles[i] > link.max_degrees + 1e-9) {
            r.feedback = say(N_("Joint {joint}'s angle is {angle}, outside its limits from {min} to {max}. The pose must "
                                "keep every joint within its limits."),
                             {{"joint", i + 1}, {"angle", degrees_text(s.angles[i])}, {"min", degrees_text(link.min_degrees)},
                              {"max", degrees_text(link.max_degrees)}});
            return r;
        }
    }
    r.pass = r.measured <= tolerance * (1.0 + 1e-12);
    if (r.pass) {
        r.feedback = say(N_("The end effector is {distance} from the goal, within {tolerance}, and every joint is within "
                            "its limits."),
                         {{"distance", short_number(r.measured, 4)}, {"tolerance", short_number(tolerance, 6)}});
        return r;
    }
    r.feedback = say(N_("The end effector is {distance} from the goal (tolerance {tolerance})."),
                     {{"distance", short_number(r.measured, 4)}, {"tolerance", short_number(tolerance, 6)}});
    const double distance = glm::length(s.goal - s.base), reach = chain_reach(chain);
    if (distance > reach)
        r.feedback += " " + say(N_("The goal is {distance} from the base, beyond the chain's reach of {reach}: no pose "
                                   "reaches it."),
                                {{"distance", short_number(distance, 3)}, {"reach", short_number(reach, 3)}});
    return r;
}

Result<CheckResult> area_kept(const Json& c, const SceneParts& parts) {
    if (!parts.skinning) return wrong_demo("area_kept", N_("a skinning scene"), parts.demo);
    const state::SkinningDoc& doc = *parts.skinning;
    const state::SkinningScene& s = doc.scene;
    SPLINELAB_TRY(share, required_number(c, "share", 0.0, 10.0));
    std::vector<double> times;
    if (c.contains("time")) {
        SPLINELAB_TRY(time, required_number(c, "time", 0.0, doc.duration));
        times.push_back(time);
    } else {
        for (int k = 0; k <= 50; ++k) times.push_back(doc.duration * k / 50.0);
        for (const KeyedPose& key : s.keys) times.push_back(key.time);
    }
    const state::SkinnedStrip strip = state::skinned_strip(s);
    CheckResult r;
    r.measured = std::numeric_limits<double>::infinity();
    double worst_time = 0.0;
    for (double time : times) {
        const double kept = state::area_share_at(s, strip, time);
        if (kept < r.measured) {
            r.measured = kept;
            worst_time = time;
        }
    }
    r.pass = r.measured >= share * (1.0 - 1e-12);
    r.measured_text = percent_text(r.measured);
    const std::string time = short_number(worst_time, 2), kept = percent_text(r.measured), needed = percent_text(share);
    const bool once = times.size() == 1;
    // TRANSLATORS: {time} is in seconds; {kept} and {share} are percentages of the strip's rest area.
    r.feedback = once ? (r.pass ? say(N_("At {time} s, the strip keeps {kept} of its rest area, at least {share}."),
                                      {{"time", time}, {"kept", kept}, {"share", needed}})
                                : say(N_("At {time} s, the strip keeps {kept} of its rest area; the goal is at least {share}."),
                                      {{"time", time}, {"kept", kept}, {"share", needed}}))
                      : (r.pass ? say(N_("At its smallest, at {time} s, the strip keeps {kept} of its rest area, at least "
                                         "{share}."),
                                      {{"time", time}, {"kept", kept}, {"share", needed}})
                                : say(N_("At its smallest, at {time} s, the strip keeps {kept} of its rest area; the goal is "
                                         "at least {share}."),
                                      {{"time", time}, {"kept", kept}, {"share", needed}}));
    if (!r.pass && s.method == SkinningMethod::LinearBlend)
        r.feedback += " " + say(N_("Linear blending averages the bones' positions, so a bent joint collapses; dual "
                                   "quaternions blend the rotations and keep the area."),
                                {});
    return r;
}

Result<double> blend_weight_of(const Json& c, const SceneParts& parts) {
    if (!parts.blend) return wrong_demo("blend_weight", N_("a blend-shapes scene"), parts.demo);
    const auto& targets = parts.blend->scene.targets;
    if (!c.contains("target"))
        return make_error(ErrorCode::invalid, "target", N_("missing field \"{field}\""), {{"field", "target"}});
    const Json& t = c["target"];
    const state::BlendTarget* target = nullptr;
    if (t.is_string()) {
        for (const auto& candidate : targets)
            if (candidate.name == t.get<std::string>()) target = &candidate;
    } else if (t.is_number_integer() && t.get<long long>() >= 0 && t.get<long long>() < (long long)targets.size()) {
        target = &targets[std::size_t(t.get<long long>())];
    }
    if (!target) {
        std::string names;
        for (const auto& candidate : targets) names += (names.empty() ? "\"" : ", \"") + candidate.name + "\"";
        return make_error(ErrorCode::out_of_range, "target",
                          N_("\"target\" {target} is not a target of the scene ({names}, or an index from 0)"),
                          {{"target", state::describe(t)}, {"names", names}});
    }
    SPLINELAB_TRY(time, required_number(c, "time", 0.0, parts.blend->duration));
    return evaluate_key_curve(target->keys, time);
}

}  // namespace splinelab::exercise::checks
