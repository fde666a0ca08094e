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
// {class} is a continuity class ("C1", "G2"), {joint} the joint's number.
std::string why_not(const ContinuityReport& r, const std::string& cls, int joint) {
    if (!r.c0)
        return say(N_("The pieces at joint {joint} do not meet: the gap is {gap}. {class} needs them to meet."),
                   {{"joint", joint}, {"gap", short_number(r.position_gap, 4)}, {"class", cls}});
    const bool geometric = cls == "G1" || cls == "G2";
    if (cls != "C0" && (geometric || !r.c1) && !r.g1) {
        const std::string angle = degrees_text(kDegreesPerRadian * r.tangent_angle);
        return geometric ? say(N_("The tangents at joint {joint} differ in direction by {angle}. {class} needs them parallel."),
                               {{"joint", joint}, {"angle", angle}, {"class", cls}})
                         : say(N_("The tangents at joint {joint} differ in direction by {angle}. {class} needs them equal."),
                               {{"joint", joint}, {"angle", angle}, {"class", cls}});
    }
    if ((cls == "C1" || cls == "C2") && !r.c1)
        // TRANSLATORS: {ratio} is how many times longer the right tangent is than the left one.
        return say(N_("The tangents at joint {joint} point the same way but differ in length (the right one is {ratio} "
                      "times the left). {class} needs equal tangent vectors."),
                   {{"joint", joint}, {"ratio", short_number(r.speed_ratio, 3)}, {"class", cls}});
    if (cls == "C2")
        return say(N_("The second derivatives at joint {joint} differ by {gap}. C2 needs them equal."),
                   {{"joint", joint}, {"gap", short_number(r.second_gap, 4)}});
    return say(N_("The curvatures at joint {joint} differ: {left} on the left, {right} on the right. G2 needs them equal."),
               {{"joint", joint}, {"left", short_number(r.curvature_left, 4)}, {"right", short_number(r.curvature_right, 4)}});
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
        return make_error(ErrorCode::invalid, N_("a continuity check takes one of \"at_least\", \"exactly\" or \"not\""),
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
    const std::string is = class_of(r);
    if (q.how == "not")
        // TRANSLATORS: {is} and {class} are continuity classes ("C2", "G1").
        return holds(r, q.cls) ? say(N_("Joint {joint} is {is}, so it is {class}. The goal needs it not to be {class}."),
                                     {{"joint", number}, {"is", is}, {"class", q.cls}})
                               : "";
    if (!holds(r, q.cls)) return why_not(r, q.cls, number);
    if (q.how == "exactly" && !next_up(q.cls).empty() && holds(r, next_up(q.cls)))
        // TRANSLATORS: {is}, {class} and {next} are continuity classes; {next} is the class above {class}.
        return say(N_("Joint {joint} is {is}, more than {class}. Exactly {class} needs it not to be {next}."),
                   {{"joint", number}, {"is", is}, {"class", q.cls}, {"next", next_up(q.cls)}});
    return "";
}

std::string requirement_text(const Requirement& q) {
    // TRANSLATORS: what a continuity goal needs; {class} is "C0", "G1", "C1", "G2" or "C2".
    if (q.how == "at_least") return say(N_("at least {class}"), {{"class", q.cls}});
    if (q.how == "exactly") return say(N_("exactly {class}"), {{"class", q.cls}});
    return say(N_("not {class}"), {{"class", q.cls}});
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
            r.feedback = r.pass ? say(N_("The curve is one polynomial piece, with no joints: it is C∞."), {})
                                : say(N_("The curve is one polynomial piece, with no joints: it is C∞. The goal needs "
                                         "{needed}."),
                                      {{"needed", requirement_text(requirement)}});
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
        const std::string needed = requirement_text(requirement);
        if (requirement.how == "not")
            // TRANSLATORS: {class} is a continuity class ("C1"), {needed} the goal's words ("at least G1").
            r.feedback = all ? say(N_("Every joint is not {class}, as the goal needs ({needed})."),
                                   {{"class", requirement.cls}, {"needed", needed}})
                             : say(N_("Joint {joint} is not {class}, as the goal needs ({needed})."),
                                   {{"joint", first}, {"class", requirement.cls}, {"needed", needed}});
        else
            r.feedback = all ? say(N_("Every joint is {class}, as the goal needs ({needed})."),
                                   {{"class", weakest}, {"needed", needed}})
                             : say(N_("Joint {joint} is {class}, as the goal needs ({needed})."),
                                   {{"joint", first}, {"class", weakest}, {"needed", needed}});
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
