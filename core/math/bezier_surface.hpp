// Tensor-product Bezier patches of any degree (m, n) in 3D.
//
//   S(u,v) = sum_i sum_j B_i^m(u) B_j^n(v) P_ij,   (u,v) in [0,1]^2
//
// The control net has m+1 rows (index i, the u direction) of n+1 points each
// (index j, the v direction). Evaluation is de Casteljau in both directions:
// every row is a Bezier curve in v, and the points they give at v form a Bezier
// curve in u (the isoparametric curve v = const). The double Bernstein sum is
// kept as an independent second algorithm.
//
// Parameters are clamped to [0,1]; a NaN parameter is treated as 0.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "bezier.hpp"
#include "result.hpp"

namespace splinelab {

// Control coordinates are limited so that derivatives and their cross
// products stay finite for any degree a net can have in memory.
constexpr double max_surface_coordinate = 1e100;

// A grid of samples at u_a = a/(samples_u-1), v_b = b/(samples_v-1), stored
// row by row: index a * samples_v + b.
struct SurfaceTessellation {
    int samples_u = 0;
    int samples_v = 0;
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec3> normals;  // unit length
};

class BezierSurface {
public:
    // net[i][j]. Errors: fewer than 2 rows or 2 columns, rows of different
    // lengths, a non-finite or too large coordinate.
    static Result<BezierSurface> from_net(const std::vector<std::vector<glm::dvec3>>& net);

    int degree_u() const { return static_cast<int>(rows_.size()) - 1; }
    int degree_v() const { return static_cast<int>(columns_.size()) - 1; }
    const glm::dvec3& control(int i, int j) const;  // clamped indices
    // The rows as Bezier curves in v; rows().front() and .back() are the
    // boundary curves u = 0 and u = 1.
    const std::vector<BezierCurve<glm::dvec3>>& rows() const { return rows_; }
    // The columns as Bezier curves in u; the first and last are v = 0 and v = 1.
    const std::vector<BezierCurve<glm::dvec3>>& columns() const { return columns_; }

    glm::dvec3 evaluate(double u, double v) const;            // de Casteljau in v, then u
    glm::dvec3 evaluate_bernstein(double u, double v) const;  // the tensor-product sum

    glm::dvec3 derivative_u(double u, double v) const;  // dS/du
    glm::dvec3 derivative_v(double u, double v) const;  // dS/dv

    // normalise(dS/du x dS/dv). Where the cross product vanishes (a collapsed
    // edge, a cusp, a flat fold) the normal is taken at parameters moved
    // slightly into the patch, which converges to the one-sided limit normal;
    // a patch degenerate everywhere (all points on a line) gets a unit vector
    // perpendicular to that line, or +z. Never NaN.
    glm::dvec3 normal(double u, double v) const;

    // The isoparametric curves: v -> S(u0, v) and u -> S(u, v0), both exact
    // Bezier curves (degree n and m) with control points from de Casteljau
    // on the columns or rows.
    BezierCurve<glm::dvec3> isoparametric_u(double u0) const;
    BezierCurve<glm::dvec3> isoparametric_v(double v0) const;

    // Positions and normals on a samples_u x samples_v grid, for shaded
    // drawing. Uses precomputed Bernstein tables, so no allocation per sample.
    // Errors: fewer than 2 or more than 4096 samples in a direction.
    Result<SurfaceTessellation> tessellate(int samples_u, int samples_v) const;

private:
    BezierSurface(std::vector<BezierCurve<glm::dvec3>> rows, std::vector<BezierCurve<glm::dvec3>> columns)
        : rows_(std::move(rows)), columns_(std::move(columns)) {}
    glm::dvec3 fallback_normal(double u, double v) const;

    std::vector<BezierCurve<glm::dvec3>> rows_;     // m+1 curves of n+1 points
    std::vector<BezierCurve<glm::dvec3>> columns_;  // n+1 curves of m+1 points
};

// Two counter-clockwise triangles per grid cell of a samples_u x samples_v
// tessellation, as indices into its positions; empty outside 2..4096.
std::vector<std::uint32_t> grid_triangle_indices(int samples_u, int samples_v);

}  // namespace splinelab
