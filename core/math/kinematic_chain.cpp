#include "kinematic_chain.hpp"

#include <algorithm>
#include <cmath>

namespace splinelab {
namespace {

glm::dvec2 perp(glm::dvec2 v) { return {-v.y, v.x}; }

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

constexpr double kTwoPi = 6.283185307179586476925;


// CCD: turn joint i (at p_i) so that the end effector e swings onto the ray
// from p_i to the goal.
std::vector<double> ccd_sweep(const KinematicChain& chain, std::vector<double> angles, glm::dvec2 goal) {
    for (std::size_t k = chain.links.size(); k-- > 0;) {
        const auto joints = forward_kinematics(chain, angles);
        const glm::dvec2 to_end = joints.back() - joints[k];
        const glm::dvec2 to_goal = goal - joints[k];
        if (glm::dot(to_end, to_end) < 1e-300 || glm::dot(to_goal, to_goal) < 1e-300) continue;
        const double turn = std::atan2(cross(to_end, to_goal), glm::dot(to_end, to_goal));
        angles[k] = limit_angle(chain.links[k], angles[k] + turn);
    }
    return angles;
}

// Damped least squares: the 2x2 system (J J^T + lambda^2 I) y = g - e,
// then da = J^T y. Damping keeps the step bounded near singular poses (a
// straight chain) where the plain pseudo-inverse blows up.
std::vector<double> dls_step(const KinematicChain& chain, std::vector<double> angles, glm::dvec2 goal,
                             double damping) {
    const auto jac = chain_jacobian(chain, angles);
    // A far goal is approached in bounded steps (Buss and Kim's clamped
    // target): the linearisation only holds near the current pose.
    const double max_step = 0.25 * chain_reach(chain);
    glm::dvec2 r = goal - end_effector(chain, angles);
    if (glm::length(r) > max_step) r *= max_step / glm::length(r);
    double a = damping * damping, b = 0.0, d = damping * damping;
    for (const auto& c : jac) {
        a += c.x * c.x;
        b += c.x * c.y;
        d += c.y * c.y;
    }
    const double det = a * d - b * b;
    if (!(std::abs(det) > 1e-300)) return angles;
    const glm::dvec2 y{(d * r.x - b * r.y) / det, (a * r.y - b * r.x) / det};
    for (std::size_t i = 0; i < angles.size(); ++i) {
        angles[i] = limit_angle(chain.links[i], angles[i] + glm::dot(jac[i], y));
    }
    return angles;
}

}  // namespace

double limit_angle(const ChainLink& link, double angle) {
    if (link.max_angle - link.min_angle < kTwoPi - 1e-9) return std::clamp(angle, link.min_angle, link.max_angle);
    // A free joint: the same pose, its angle brought back into the range.
    const double wrapped = link.min_angle + std::fmod(angle - link.min_angle, kTwoPi);
    return wrapped < link.min_angle ? wrapped + kTwoPi : wrapped;
}

std::vector<glm::dvec2> forward_kinematics(const KinematicChain& chain, const std::vector<double>& angles) {
    std::vector<glm::dvec2> joints{chain.base};
    joints.reserve(chain.links.size() + 1);
    double phi = 0.0;
    for (std::size_t i = 0; i < chain.links.size(); ++i) {
        phi += i < angles.size() ? angles[i] : 0.0;
        joints.push_back(joints.back() + chain.links[i].length * glm::dvec2(std::cos(phi), std::sin(phi)));
    }
    return joints;
}

glm::dvec2 end_effector(const KinematicChain& chain, const std::vector<double>& angles) {
    return forward_kinematics(chain, angles).back();
}

std::vector<glm::dvec2> chain_jacobian(const KinematicChain& chain, const std::vector<double>& angles) {
    const auto joints = forward_kinematics(chain, angles);
    std::vector<glm::dvec2> columns;
    columns.reserve(chain.links.size());
    for (std::size_t i = 0; i < chain.links.size(); ++i) columns.push_back(perp(joints.back() - joints[i]));
    return columns;
}

std::vector<double> clamp_to_limits(const KinematicChain& chain, std::vector<double> angles) {
    angles.resize(chain.links.size(), 0.0);
    for (std::size_t i = 0; i < angles.size(); ++i) angles[i] = limit_angle(chain.links[i], angles[i]);
    return angles;
}

double chain_reach(const KinematicChain& chain) {
    double sum = 0.0;
    for (const auto& l : chain.links) sum += l.length;
    return sum;
}

double aim_link(const KinematicChain& chain, const std::vector<double>& angles, std::size_t i, glm::dvec2 target) {
    const glm::dvec2 d = target - forward_kinematics(chain, angles)[i];
    double before = 0.0;
    for (std::size_t k = 0; k < i; ++k) before += angles[k];
    if (!(glm::dot(d, d) > 1e-300)) return angles[i];
    return limit_angle(chain.links[i], std::remainder(std::atan2(d.y, d.x) - before, kTwoPi));
}

std::vector<double> ik_iteration(const KinematicChain& chain, const std::vector<double>& angles, glm::dvec2 goal,
                                 const IkOptions& options) {
    auto start = clamp_to_limits(chain, angles);
    return options.method == IkMethod::CyclicCoordinateDescent ? ccd_sweep(chain, std::move(start), goal)
                                                               : dls_step(chain, std::move(start), goal, options.damping);
}

IkResult solve_ik(const KinematicChain& chain, const std::vector<double>& start, glm::dvec2 goal,
                  const IkOptions& options) {
    IkResult r;
    r.angles = clamp_to_limits(chain, start);
    r.residual = glm::length(goal - end_effector(chain, r.angles));
    r.residuals.push_back(r.residual);
    while (r.residual > options.tolerance && r.iterations < options.max_iterations) {
        r.angles = ik_iteration(chain, r.angles, goal, options);
        r.residual = glm::length(goal - end_effector(chain, r.angles));
        r.residuals.push_back(r.residual);
        ++r.iterations;
    }
    r.converged = r.residual <= options.tolerance;
    return r;
}

}  // namespace splinelab
