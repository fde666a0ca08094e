#include "inverse_kinematics.hpp"

#include <cmath>
#include <string>

#include "i18n/translate.hpp"
#include "state/overlay_names.hpp"

namespace splinelab::state {
namespace {

constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;

const std::vector<std::pair<const char*, IkMethod>> kMethods = {{"ccd", IkMethod::CyclicCoordinateDescent},
                                                                {"dls", IkMethod::DampedLeastSquares}};
const std::vector<std::pair<const char*, IkAnimation>> kAnimations = {
    {"off", IkAnimation::off}, {"keyed-angles", IkAnimation::keyed_angles}, {"goal-path", IkAnimation::goal_path}};

Result<std::vector<IkLinkField>> read_links(const Json& fields) {
    if (!fields.contains("links")) return make_error(ErrorCode::invalid, "links", N_("missing field {field}"), {{"field", "\"links\""}});
    const Json& arr = fields["links"];
    if (!arr.is_array()) return make_error(ErrorCode::wrong_type, N_("\"links\" must be an array of links"), "links");
    if (arr.size() < limits::kMinChainLinks || arr.size() > limits::kMaxChainLinks)
        return make_error(ErrorCode::out_of_range, "links", N_("\"links\" must have {low} to {high} links, got {got}"),
                          {{"low", std::to_string(limits::kMinChainLinks)}, {"high", std::to_string(limits::kMaxChainLinks)},
                           {"got", std::to_string(arr.size())}});
    std::vector<IkLinkField> links;
    for (std::size_t i = 0; i < arr.size(); ++i) {
        const std::string where = "\"links\"[" + std::to_string(i) + "]";
        const auto fail = [&](const Error& e) {
            return within_error(e, "links[" + std::to_string(i) + "]", N_("{place}: {message}"), {{"place", where}});
        };
        const Json& l = arr[i];
        if (auto ok = check_known_fields(l, {"length", "min", "max"}); !ok) return fail(ok.failure());
        auto length = read_number(l, "length", 1.0, limits::kMinLinkLength, limits::kMaxLinkLength);
        if (!length) return fail(length.failure());
        auto lo = read_number(l, "min", -180.0, -limits::kMaxJointAngle, limits::kMaxJointAngle);
        if (!lo) return fail(lo.failure());
        auto hi = read_number(l, "max", 180.0, -limits::kMaxJointAngle, limits::kMaxJointAngle);
        if (!hi) return fail(hi.failure());
        if (lo.value() > hi.value())
            return make_error(ErrorCode::out_of_range, "links", N_("{place}: \"min\" is above \"max\""), {{"place", where}});
        links.push_back({length.value(), lo.value(), hi.value()});
    }
    return links;
}

}  // namespace

KinematicChain make_chain(const InverseKinematicsScene& scene) {
    KinematicChain chain{scene.base, {}};
    for (const auto& l : scene.links)
        chain.links.push_back({l.length, l.min_degrees * kRadiansPerDegree, l.max_degrees * kRadiansPerDegree});
    return chain;
}

Result<InverseKinematicsDoc> read_inverse_kinematics(const Json& fields) {
    const auto known = known_fields({"base", "links", "angles", "goal", "method", "damping", "iterations", "follow",
                                     "animation", "poses", "path", "duration"});
    if (auto ok = check_known_fields(fields, known); !ok) return ok.failure();
    if (auto ok = check_overlays("inverse-kinematics", fields); !ok) return ok.failure();
    InverseKinematicsDoc doc;
    InverseKinematicsScene& s = doc.scene;
    auto base = read_point(fields, "base", {0.0, 0.0});
    if (!base) return base.failure();
    auto links = read_links(fields);
    if (!links) return links.failure();
    s.base = base.value();
    s.links = links.value();
    s.angles.assign(s.links.size(), 0.0);
    if (fields.contains("angles")) {
        auto angles = read_numbers(fields, "angles", -limits::kMaxJointAngle, limits::kMaxJointAngle, s.links.size());
        if (!angles) return angles.failure();
        if (angles->size() != s.links.size())
            return make_error(ErrorCode::invalid, "angles", N_("\"angles\" needs one angle per link ({links}), got {got}"),
                              {{"links", std::to_string(s.links.size())}, {"got", std::to_string(angles->size())}});
        for (std::size_t i = 0; i < s.links.size(); ++i)
            if ((*angles)[i] < s.links[i].min_degrees || (*angles)[i] > s.links[i].max_degrees)
                return make_error(ErrorCode::out_of_range, "angles",
                                  N_("\"angles\"[{index}] is outside the limits of \"links\"[{index}]"),
                                  {{"index", std::to_string(i)}});
        s.angles = angles.value();
    }
    auto goal = read_point(fields, "goal", end_effector(make_chain(s), to_radians(s.angles)));
    if (!goal) return goal.failure();
    s.goal = goal.value();
    auto method = read_choice(fields, "method", IkMethod::DampedLeastSquares, kMethods);
    if (!method) return method.failure();
    auto damping = read_number(fields, "damping", 0.5, 0.0, limits::kMaxIkDamping);
    if (!damping) return damping.failure();
    auto iterations = read_int(fields, "iterations", 50, 1, limits::kMaxIkIterations);
    if (!iterations) return iterations.failure();
    auto follow = read_bool(fields, "follow", true);
    if (!follow) return follow.failure();
    s.follow = follow.value();
    auto animation = read_choice(fields, "animation", IkAnimation::off, kAnimations);
    if (!animation) return animation.failure();
    s.method = method.value();
    s.damping = damping.value();
    s.iterations = iterations.value();
    s.animation = animation.value();
    auto clock = read_clock(fields, 4.0);
    if (!clock) return clock.failure();
    doc.duration = clock->duration;
    doc.time = clock->time;
    auto poses = read_keyed_poses(fields, "poses", s.links.size(), -limits::kMaxJointAngle, limits::kMaxJointAngle,
                                  doc.duration);
    if (!poses) return poses.failure();
    s.poses = poses.value();
    if (fields.contains("path")) {
        auto path = read_points<glm::dvec2>(fields, "path", limits::kMaxCoordinate, limits::kMaxAnimationKeys);
        if (!path) return path.failure();
        s.path = path.value();
    }
    if (s.animation == IkAnimation::keyed_angles && s.poses.empty())
        return make_error(ErrorCode::too_few_points, N_("\"animation\": \"keyed-angles\" needs \"poses\""), "poses");
    if (s.animation == IkAnimation::goal_path && s.path.size() < 2)
        return make_error(ErrorCode::too_few_points, N_("\"animation\": \"goal-path\" needs a \"path\" of 2 points or more"),
                          "path");
    return doc;
}

Json write_inverse_kinematics(const InverseKinematicsDoc& doc) {
    const InverseKinematicsScene& s = doc.scene;
    Json links = Json::array();
    for (const auto& l : s.links) links.push_back({{"length", l.length}, {"min", l.min_degrees}, {"max", l.max_degrees}});
    Json fields = {{"base", write_point(s.base)},
                   {"links", links},
                   {"angles", s.angles},
                   {"goal", write_point(s.goal)},
                   {"method", choice_name(s.method, kMethods)},
                   {"damping", s.damping},
                   {"iterations", s.iterations},
                   {"follow", s.follow},
                   {"animation", choice_name(s.animation, kAnimations)}};
    if (!s.poses.empty()) fields["poses"] = write_keyed_poses(s.poses);
    if (!s.path.empty()) fields["path"] = write_points(s.path);
    write_clock(fields, {doc.duration, doc.time});
    return fields;
}

}  // namespace splinelab::state
