// A planar kinematic chain: links joined end to end at revolute joints, each
// angle measured from the previous link (the first from the +x axis), each
// kept between its limits. Forward kinematics composes the rotations down
// the chain; inverse kinematics searches the angles that bring the end
// effector to a goal, by cyclic coordinate descent or by damped least
// squares on the Jacobian.
//
//   joint i+1:  p_{i+1} = p_i + l_i (cos phi_i, sin phi_i),  phi_i = a_0 + ... + a_i
//   Jacobian:   de/da_i = perp(e - p_i),  perp(x, y) = (-y, x)
//               (turning joint i swings everything after it about p_i)
//   DLS step:   da = J^T (J J^T + lambda^2 I)^{-1} (g - e)
//   CCD:        from the last joint to the first, turn joint i so that
//               p_i, e and g line up, then clamp to the joint's limits.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

namespace splinelab {

struct ChainLink {
    double length = 1.0;
    double min_angle = -3.14159265358979323846;  // radians, relative to the previous link
    double max_angle = 3.14159265358979323846;
};

struct KinematicChain {
    glm::dvec2 base{0.0};
    std::vector<ChainLink> links;
};

enum class IkMethod { CyclicCoordinateDescent, DampedLeastSquares };

struct IkOptions {
    IkMethod method = IkMethod::DampedLeastSquares;
    double damping = 0.1;      // lambda of damped least squares
    int max_iterations = 100;
    double tolerance = 1e-10;  // stop when |g - e| is below this
};

struct IkResult {
    std::vector<double> angles;
    int iterations = 0;
    double residual = 0.0;     // |g - e| at the end
    bool converged = false;    // residual <= tolerance
    std::vector<double> residuals;  // at the start, then after each iteration
};

// The joint positions p_0 (the base) .. p_n (the end effector).
std::vector<glm::dvec2> forward_kinematics(const KinematicChain& chain, const std::vector<double>& angles);
glm::dvec2 end_effector(const KinematicChain& chain, const std::vector<double>& angles);

// Column i is de/da_i.
std::vector<glm::dvec2> chain_jacobian(const KinematicChain& chain, const std::vector<double>& angles);

// The angle within the link's limits: clamped, or, for a free joint whose
// limits span the whole circle, wrapped (the same pose).
double limit_angle(const ChainLink& link, double angle);
// Every angle within its link's limits.
std::vector<double> clamp_to_limits(const KinematicChain& chain, std::vector<double> angles);

double chain_reach(const KinematicChain& chain);

// The angle of link i (within its limits) that points it at `target`, the
// links before it kept: forward kinematics by dragging a joint.
double aim_link(const KinematicChain& chain, const std::vector<double>& angles, std::size_t i, glm::dvec2 target);

// One iteration of the method (the result within the limits).
std::vector<double> ik_iteration(const KinematicChain& chain, const std::vector<double>& angles, glm::dvec2 goal,
                                 const IkOptions& options);
// Iterations from `start` until the residual is within the tolerance or the
// iteration budget is spent.
IkResult solve_ik(const KinematicChain& chain, const std::vector<double>& start, glm::dvec2 goal,
                  const IkOptions& options);

}  // namespace splinelab
