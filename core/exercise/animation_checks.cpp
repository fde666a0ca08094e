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
    if (!parts.motion) return wrong_demo("speed_variation", "an animation scene", parts.demo);
    if (!*parts.motion) return make_error(ErrorCode::invalid, "the scene's motion cannot be built: " + parts.motion->error(), "points");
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
    const std::string mean_text = "its mean " + short_number(mean, 3) + " per second";
    r.feedback = r.pass ? "The speed stays within " + percent_text(tolerance) + " of " + mean_text + "."
                        : "The speed differs from " + mean_text + " by " + percent_text(r.measured) + " at t = " +
                              short_number(worst_time, 2) + " s (tolerance " + percent_text(tolerance) +
                              "). A constant speed needs time spread over the path by arc length.";
    return r;
}

Result<CheckResult> camera_up(const Json& c, const SceneParts& parts) {
    if (!parts.camera_path) return wrong_demo("camera_up", "a camera-path scene", parts.demo);
    if (!*parts.camera_path)
        return make_error(ErrorCode::invalid, "the scene's camera path cannot be built: " + parts.camera_path->error(), "points");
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
    r.feedback = r.pass ? "The camera's up vector turns at most " + degrees_text(r.measured) + " between neighbouring samples."
                        : "With " + rule + " the camera's up vector turns by " + degrees_text(r.measured) + " near u = " +
                              short_number(at, 2) + (r.measured > 90.0 ? ": it flips" : "") + " (at most " +
                              degrees_text(max_step) + " allowed). An up vector that never flips needs a frame that "
                              "turns smoothly along the path.";
    return r;
}

Result<CheckResult> ik_reached(const Json& c, const SceneParts& parts) {
    if (!parts.ik) return wrong_demo("ik_reached", "an inverse-kinematics scene", parts.demo);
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
            r.feedback = "Joint " + std::to_string(i + 1) + "'s angle is " + degrees_text(s.angles[i]) +
                         ", outside its limits from " + degrees_text(link.min_degrees) + " to " +
                         degrees_text(link.max_degrees) + ". The pose must keep every joint within its limits.";
            return r;
        }
    }
    r.pass = r.measured <= tolerance * (1.0 + 1e-12);
    if (r.pass) {
        r.feedback = "The end effector is " + short_number(r.measured, 4) + " from the goal, within " +
                     short_number(tolerance, 6) + ", and every joint is within its limits.";
        return r;
    }
    r.feedback = "The end effector is " + short_number(r.measured, 4) + " from the goal (tolerance " +
                 short_number(tolerance, 6) + ").";
    const double distance = glm::length(s.goal - s.base), reach = chain_reach(chain);
    if (distance > reach)
        r.feedback += " The goal is " + short_number(distance, 3) + " from the base, beyond the chain's reach of " +
                      short_number(reach, 3) + ": no pose reaches it.";
    return r;
}

Result<CheckResult> area_kept(const Json& c, const SceneParts& parts) {
    if (!parts.skinning) return wrong_demo("area_kept", "a skinning scene", parts.demo);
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
    const std::string when = times.size() == 1 ? "At " : "At its smallest, at ";
    r.feedback = when + short_number(worst_time, 2) + " s, the strip keeps " + percent_text(r.measured) +
                 " of its rest area" + (r.pass ? ", at least " + percent_text(share) + "."
                                               : "; the goal is at least " + percent_text(share) + ".");
    if (!r.pass && s.method == SkinningMethod::LinearBlend)
        r.feedback += " Linear blending averages the bones' positions, so a bent joint collapses; dual quaternions "
                      "blend the rotations and keep the area.";
    return r;
}

Result<double> blend_weight_of(const Json& c, const SceneParts& parts) {
    if (!parts.blend) return wrong_demo("blend_weight", "a blend-shapes scene", parts.demo);
    const auto& targets = parts.blend->scene.targets;
    if (!c.contains("target")) return make_error(ErrorCode::invalid, "missing field \"target\"", "target");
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
        return make_error(ErrorCode::out_of_range,
                          "\"target\" " + state::describe(t) + " is not a target of the scene (" + names +
                              ", or an index from 0)",
                          "target");
    }
    SPLINELAB_TRY(time, required_number(c, "time", 0.0, parts.blend->duration));
    return evaluate_key_curve(target->keys, time);
}

}  // namespace splinelab::exercise::checks
