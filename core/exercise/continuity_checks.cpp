// The continuity class at a joint, from PiecewiseCurve::joints(): the same
// one-sided derivatives the continuity inspector shows (continuity.hpp:
// C0 meets, C1 equal tangents, C2 equal second derivatives, G1 parallel
// tangents, G2 equal curvature vectors).
#include <algorithm>
#include <cmath>

#include "check_kinds.hpp"
#include "curve_access.hpp"
#include "curve_joints.hpp"

namespace splinelab::exercise::checks {
namespace {

constexpr double kDegreesPerRadian = 57.29577951308232;
const std::vector<std::string> kClasses = {"C0", "G1", "C1", "G2", "C2"};

bool holds(const ContinuityReport& r, const std::string& cls) {
    if (cls == "C0") return r.c0;
    if (cls == "G1") return r.c0 && r.g1;
    if (cls == "C1") return r.c0 && r.c1;
    if (cls == "G2") return r.c0 && r.g1 && r.g2;
    return r.c0 && r.c1 && r.c2;
}

// The strongest class that holds, in the order the lecture ranks them.
std::string class_of(const ContinuityReport& r) {
    for (const char* cls : {"C2", "C1", "G2", "G1", "C0"})
        if (holds(r, cls)) return cls;
    return "none";
}

// The next class up, which "exactly" must not reach: C0 < G1 < C1 < C2, G2 < C2.
std::string next_up(const std::string& cls) {
    if (cls == "C0") return "G1";
    if (cls == "G1") return "C1";
    if (cls == "C1" || cls == "G2") return "C2";
    return "";
}

// Why `cls` fails at the joint: its first requirement that does not hold.
std::string why_not(const ContinuityReport& r, const std::string& cls, const std::string& joint) {
    if (!r.c0)
        return "The pieces at " + joint + " do not meet: the gap is " + short_number(r.position_gap, 4) + ". " + cls +
               " needs them to meet.";
    const bool geometric = cls == "G1" || cls == "G2";
    if (cls != "C0" && (geometric || !r.c1) && !r.g1)
        return "The tangents at " + joint + " differ in direction by " + degrees_text(kDegreesPerRadian * r.tangent_angle) +
               ". " + cls + (geometric ? " needs them parallel." : " needs them equal.");
    if ((cls == "C1" || cls == "C2") && !r.c1)
        return "The tangents at " + joint + " point the same way but differ in length (the right one is " +
               short_number(r.speed_ratio, 3) + " times the left). " + cls + " needs equal tangent vectors.";
    if (cls == "C2")
        return "The second derivatives at " + joint + " differ by " + short_number(r.second_gap, 4) +
               ". C2 needs them equal.";
    return "The curvatures at " + joint + " differ: " + short_number(r.curvature_left, 4) + " on the left, " +
           short_number(r.curvature_right, 4) + " on the right. G2 needs them equal.";
}

struct Requirement {
    std::string how;  // "at_least", "exactly", "not"
    std::string cls;
};

Result<Requirement> read_requirement(const Json& c) {
    Requirement out;
    int given = 0;
    for (const char* how : {"at_least", "exactly", "not"}) {
        if (!c.contains(how)) continue;
        ++given;
        out.how = how;
        SPLINELAB_TRY(cls, optional_string(c, how, "", kClasses));
        out.cls = cls;
    }
    if (given != 1)
        return make_error(ErrorCode::invalid, "a continuity check takes one of \"at_least\", \"exactly\" or \"not\"",
                          "at_least");
    return out;
}

Result<ContinuityTolerance> read_tolerance(const Json& c) {
    SPLINELAB_TRY(relative, optional_number(c, "tolerance", 1e-6, 0.0, 1.0));
    SPLINELAB_TRY(angle, optional_number(c, "angle_tolerance", 0.05, 0.0, 90.0));
    ContinuityTolerance t;
    t.relative = relative;
    t.angle = angle / kDegreesPerRadian;
    return t;
}

// The verdict at one joint: "" when it passes, else why not.
std::string verdict(const ContinuityReport& r, const Requirement& q, int number) {
    const std::string joint = "joint " + std::to_string(number), Joint = "Joint " + std::to_string(number);
    const std::string is = class_of(r);
    if (q.how == "not")
        return holds(r, q.cls) ? Joint + " is " + is + ", so it is " + q.cls +
                                     ". The goal needs it not to be " + q.cls + "."
                               : "";
    if (!holds(r, q.cls)) return why_not(r, q.cls, joint);
    if (q.how == "exactly" && !next_up(q.cls).empty() && holds(r, next_up(q.cls)))
        return Joint + " is " + is + ", more than " + q.cls + ". Exactly " + q.cls +
               " needs it not to be " + next_up(q.cls) + ".";
    return "";
}

std::string requirement_text(const Requirement& q) {
    return (q.how == "at_least" ? "at least " : q.how == "exactly" ? "exactly " : "not ") + q.cls;
}

}  // namespace

template <class P>
Result<CheckResult> continuity(const Json& c, const SceneParts& parts) {
    return with_curve<P>(c, parts, "continuity", [&](const auto& curve, int) -> Result<CheckResult> {
        SPLINELAB_TRY(requirement, read_requirement(c));
        SPLINELAB_TRY(tolerance, read_tolerance(c));
        const auto joints = curve.joints(tolerance);
        CheckResult r;
        const bool all = c.contains("joint") && c["joint"].is_string() && c["joint"].get<std::string>() == "all";
        if (all && joints.empty()) {
            // One polynomial piece: infinitely smooth, so every class holds.
            r.pass = requirement.how == "at_least";
            r.measured_text = "C\u221e";
            r.feedback = "The curve is one polynomial piece, with no joints: it is C\u221e." +
                         std::string(r.pass ? "" : " The goal needs " + requirement_text(requirement) + ".");
            return r;
        }
        int first = 1, last = int(joints.size());
        if (!all) {
            SPLINELAB_TRY(joint, read_joint(c, curve));
            first = last = joint;
        }
        r.pass = true;
        std::string weakest = "C2";
        for (int j = first; j <= last; ++j) {
            const ContinuityReport& report = joints[std::size_t(j - 1)].continuity;
            const std::string why = verdict(report, requirement, j);
            if (!why.empty()) {
                r.pass = false;
                r.measured = kDegreesPerRadian * report.tangent_angle;
                r.measured_text = class_of(report);
                r.feedback = why;
                return r;
            }
            const std::string cls = class_of(report);
            if (std::find(kClasses.begin(), kClasses.end(), cls) < std::find(kClasses.begin(), kClasses.end(), weakest))
                weakest = cls;
            r.measured = std::max(r.measured, kDegreesPerRadian * report.tangent_angle);
        }
        r.measured_text = weakest;
        r.feedback = (all ? "Every joint is " : "Joint " + std::to_string(first) + " is ") +
                     (requirement.how == "not" ? "not " + requirement.cls : weakest) + ", as the goal needs (" +
                     requirement_text(requirement) + ").";
        return r;
    });
}

template <class P>
Result<Json> measure_joint_class(const Json& c, const SceneParts& parts) {
    return with_curve<P>(c, parts, "joint_class", [&](const auto& curve, int) -> Result<Json> {
        SPLINELAB_TRY(tolerance, read_tolerance(c));
        SPLINELAB_TRY(joint, read_joint(c, curve));
        return Json(class_of(curve.joints(tolerance)[std::size_t(joint - 1)].continuity));
    });
}

SPLINELAB_CURVE_KIND(Result<CheckResult>, continuity);
SPLINELAB_CURVE_KIND(Result<Json>, measure_joint_class);

}  // namespace splinelab::exercise::checks
