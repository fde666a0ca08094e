// The "inverse-kinematics" scene (docs/state-format.md): a planar chain of
// 2 to 6 links with joint limits, its pose, the goal, the solver, and the
// animation: keyed joint angles over time, or a goal moving along a path.
// Angles are stored in degrees, as written in a document.
#pragma once

#include <tuple>
#include <vector>

#include <glm/glm.hpp>

#include "animation_fields.hpp"
#include "math/kinematic_chain.hpp"

namespace splinelab::state {

struct IkLinkField {
    double length = 1.0;
    double min_degrees = -180.0, max_degrees = 180.0;
};

enum class IkAnimation { off, keyed_angles, goal_path };

struct InverseKinematicsScene {
    glm::dvec2 base{0.0};
    std::vector<IkLinkField> links;
    std::vector<double> angles;  // degrees, one per link
    glm::dvec2 goal{0.0};
    IkMethod method = IkMethod::DampedLeastSquares;
    double damping = 0.5;
    int iterations = 50;
    bool follow = true;  // solve whenever the goal moves; else one step per press
    IkAnimation animation = IkAnimation::off;
    std::vector<KeyedPose> poses;   // degrees
    std::vector<glm::dvec2> path;   // the goal's path keys (goal_path)
};

using InverseKinematicsDoc = AnimatedDoc<InverseKinematicsScene>;

inline auto tie_fields(const IkLinkField& l) { return std::tie(l.length, l.min_degrees, l.max_degrees); }
inline bool operator==(const IkLinkField& a, const IkLinkField& b) { return tie_fields(a) == tie_fields(b); }

// The chain in radians, for the math.
KinematicChain make_chain(const InverseKinematicsScene& scene);

Result<InverseKinematicsDoc> read_inverse_kinematics(const Json& fields);
Json write_inverse_kinematics(const InverseKinematicsDoc& doc);

}  // namespace splinelab::state
