// Skeletal animation in the plane: bones drive a strip mesh (an arm), each
// vertex with a weight per bone.
//
// The bones lie end to end along +x in the rest pose, bone j starting at
// s_j = l_0 + ... + l_{j-1}. Posed, bone j turns by the sum phi_j of the
// angles up to it and starts at the posed joint p_j, so it maps a rest
// point x by the rigid motion  T_j(x) = p_j + R(phi_j) (x - (s_j, 0)).
//
// Weights: at each inner joint k a smoothstep b_k rises from 0 to 1 across
// [s_k - f, s_k + f]; bone j gets b_j - b_{j+1} (b_0 = 1, b_n = 0), which
// telescopes to a partition of unity, and is >= 0 while the falloff f is at
// most half of every bone.
//
// Linear blend skinning averages the moved points: x' = sum_j w_j T_j(x).
// At a strong bend the average of two rotations is not a rotation, and the
// elbow's inner side collapses (the strip loses area). Dual-quaternion
// blending averages the motions instead: in the plane a rigid motion is the
// dual quaternion (c, s, d_x, d_y) with (c, s) = (cos phi/2, sin phi/2) and
// d = t (x) r / 2; the weighted sum, normalised by |(c, s)|, is again a rigid
// motion (Kavan et al. 2008), so every vertex moves rigidly.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

namespace splinelab {

struct RigidMotion2 {
    double angle = 0.0;       // radians
    glm::dvec2 translation{0.0};
    glm::dvec2 apply(glm::dvec2 x) const;
};

// Bone j's motion from the rest pose to the pose with relative `angles`.
std::vector<RigidMotion2> bone_motions(const std::vector<double>& lengths, const std::vector<double>& angles);
// The posed joints p_0 .. p_n (p_n: the tip of the last bone).
std::vector<glm::dvec2> posed_joints(const std::vector<double>& lengths, const std::vector<double>& angles);

struct StripMesh {
    std::vector<glm::dvec2> rest;  // rows x 3 vertices: bottom edge, centre line, top edge
    std::vector<std::array<std::size_t, 3>> triangles;
    std::size_t rows = 0;
};

// A strip of half-width `half_width` over [0, length] with `rows` >= 2 rows.
StripMesh make_strip(double length, double half_width, std::size_t rows);

// The strip's boundary in `vertices` (rest or posed): the bottom edge out,
// the top edge back, and the first point again.
std::vector<glm::dvec2> strip_outline(const StripMesh& strip, const std::vector<glm::dvec2>& vertices);

// One weight per bone for every vertex (falloff f clamped to [0, half the shortest bone]).
std::vector<std::vector<double>> falloff_weights(const std::vector<glm::dvec2>& rest, const std::vector<double>& lengths,
                                                 double falloff);

enum class SkinningMethod { LinearBlend, DualQuaternion };

glm::dvec2 linear_blend(const std::vector<RigidMotion2>& motions, const std::vector<double>& weights, glm::dvec2 x);
// The blended rigid motion of dual-quaternion skinning for one vertex's weights.
RigidMotion2 dual_quaternion_blend(const std::vector<RigidMotion2>& motions, const std::vector<double>& weights);

std::vector<glm::dvec2> skin_vertices(const std::vector<glm::dvec2>& rest, const std::vector<std::vector<double>>& weights,
                                      const std::vector<RigidMotion2>& motions, SkinningMethod method);

// The sum of the triangles' signed areas (counter-clockwise positive).
double mesh_area(const std::vector<glm::dvec2>& vertices, const std::vector<std::array<std::size_t, 3>>& triangles);

}  // namespace splinelab
