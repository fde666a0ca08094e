// Tensor-product Bezier patches: corner and boundary interpolation, de
// Casteljau against a tensor Bernstein sum written here, partials against
// finite differences, normals (unit, perpendicular, constant on planes, finite
// on degenerate patches), isoparametric curves, tessellation, errors.
#include <doctest/doctest.h>

#include <cmath>

#include "math/bezier_surface.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::distance;
using splinelab::test::parameters;
using splinelab::test::random_points;

namespace {

using Net = std::vector<std::vector<glm::dvec3>>;

Net random_net(std::size_t rows, std::size_t cols, unsigned seed) {
    const auto pts = random_points<glm::dvec3>(rows * cols, seed);
    Net net(rows);
    for (std::size_t i = 0; i < rows; ++i) net[i].assign(pts.begin() + long(i * cols), pts.begin() + long((i + 1) * cols));
    return net;
}

BezierSurface make(const Net& net) {
    auto s = BezierSurface::from_net(net);
    REQUIRE_MESSAGE(s.ok(), s.error());
    return s.value();
}

// C(n,k) t^k (1-t)^(n-k), from binomials computed here.
double bernstein_closed_form(int n, int k, double t) {
    double binom = 1;
    for (int j = 1; j <= k; ++j) binom = binom * double(n - k + j) / double(j);
    return binom * std::pow(t, k) * std::pow(1 - t, n - k);
}

glm::dvec3 tensor_sum(const Net& net, double u, double v) {
    const int m = int(net.size()) - 1, n = int(net[0].size()) - 1;
    glm::dvec3 s(0.0);
    for (int i = 0; i <= m; ++i) {
        for (int j = 0; j <= n; ++j) {
            s += bernstein_closed_form(m, i, u) * bernstein_closed_form(n, j, v) * net[std::size_t(i)][std::size_t(j)];
        }
    }
    return s;
}

const std::pair<std::size_t, std::size_t> kShapes[] = {{2, 2}, {3, 4}, {4, 4}, {5, 3}, {6, 7}};

}  // namespace

TEST_CASE("corners are interpolated and the boundary curves are the boundary rows and columns") {
    for (const auto& [rows, cols] : kShapes) {
        const Net net = random_net(rows, cols, unsigned(rows * 10 + cols));
        const auto s = make(net);
        CHECK(s.degree_u() == int(rows) - 1);
        CHECK(s.degree_v() == int(cols) - 1);
        CHECK(distance(s.evaluate(0, 0), net.front().front()) < 1e-15);
        CHECK(distance(s.evaluate(0, 1), net.front().back()) < 1e-15);
        CHECK(distance(s.evaluate(1, 0), net.back().front()) < 1e-15);
        CHECK(distance(s.evaluate(1, 1), net.back().back()) < 1e-15);
        const auto first_row = BezierCurve<glm::dvec3>::from_points(net.front()).value();
        const auto last_row = BezierCurve<glm::dvec3>::from_points(net.back()).value();
        std::vector<glm::dvec3> c0, cn;
        for (const auto& row : net) c0.push_back(row.front()), cn.push_back(row.back());
        const auto first_col = BezierCurve<glm::dvec3>::from_points(c0).value();
        const auto last_col = BezierCurve<glm::dvec3>::from_points(cn).value();
        for (double t : parameters(13)) {
            CHECK(distance(s.evaluate(0, t), first_row.evaluate(t)) < 1e-14);
            CHECK(distance(s.evaluate(1, t), last_row.evaluate(t)) < 1e-14);
            CHECK(distance(s.evaluate(t, 0), first_col.evaluate(t)) < 1e-14);
            CHECK(distance(s.evaluate(t, 1), last_col.evaluate(t)) < 1e-14);
        }
    }
}

TEST_CASE("de Casteljau agrees with the tensor-product Bernstein sum") {
    for (const auto& [rows, cols] : kShapes) {
        const Net net = random_net(rows, cols, unsigned(rows + 7 * cols));
        const auto s = make(net);
        for (double u : parameters(9)) {
            for (double v : parameters(11)) {
                const auto expected = tensor_sum(net, u, v);
                CHECK(distance(s.evaluate(u, v), expected) < 1e-13);
                CHECK(distance(s.evaluate_bernstein(u, v), expected) < 1e-13);
            }
        }
    }
}

TEST_CASE("partial derivatives agree with central finite differences") {
    const auto s = make(random_net(4, 5, 3));
    const double h = 1e-5;
    for (double u : {0.1, 0.37, 0.5, 0.82}) {
        for (double v : {0.05, 0.44, 0.9}) {
            const auto fu = (s.evaluate(u + h, v) - s.evaluate(u - h, v)) / (2 * h);
            const auto fv = (s.evaluate(u, v + h) - s.evaluate(u, v - h)) / (2 * h);
            CHECK(distance(s.derivative_u(u, v), fu) < 1e-8);
            CHECK(distance(s.derivative_v(u, v), fv) < 1e-8);
        }
    }
    // On the edges, the derivative across the edge is m (P_1j - P_0j) along the boundary.
    const auto net = random_net(3, 3, 4);
    const auto q = make(net);
    CHECK(distance(q.derivative_u(0, 0), 2.0 * (net[1][0] - net[0][0])) < 1e-14);
    CHECK(distance(q.derivative_v(1, 1), 2.0 * (net[2][2] - net[2][1])) < 1e-14);
}

TEST_CASE("normals are unit length and perpendicular to both partials") {
    const auto s = make(random_net(4, 4, 5));
    for (double u : parameters(9)) {
        for (double v : parameters(9)) {
            const auto n = s.normal(u, v);
            const auto su = s.derivative_u(u, v), sv = s.derivative_v(u, v);
            CHECK(std::abs(glm::length(n) - 1.0) < 1e-14);
            CHECK(std::abs(glm::dot(n, su)) < 1e-12 * glm::length(su));
            CHECK(std::abs(glm::dot(n, sv)) < 1e-12 * glm::length(sv));
            CHECK(glm::dot(n, glm::cross(su, sv)) > 0);  // the orientation su x sv
        }
    }
}

TEST_CASE("planar nets give planar patches with a constant normal") {
    // Points of the plane z = 0.3 x - 0.2 y + 1, the normal is +-(-0.3, 0.2, 1).
    const glm::dvec3 plane_normal = glm::normalize(glm::dvec3(-0.3, 0.2, 1.0));
    auto on_plane = [](double x, double y) { return glm::dvec3(x, y, 0.3 * x - 0.2 * y + 1); };
    const Net bilinear{{on_plane(0, 0), on_plane(0, 1.5)}, {on_plane(2, -0.5), on_plane(1.7, 1.2)}};
    Net cubic_net(4);
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) cubic_net[std::size_t(i)].push_back(on_plane(i + 0.3 * std::sin(j), j - 0.2 * i * i));
    }
    for (const Net* net : std::vector<const Net*>{&bilinear, &cubic_net}) {
        const auto s = make(*net);
        const auto n0 = s.normal(0.5, 0.5);
        CHECK(std::abs(std::abs(glm::dot(n0, plane_normal)) - 1.0) < 1e-12);
        for (double u : parameters(7)) {
            for (double v : parameters(7)) {
                const auto p = s.evaluate(u, v);
                CHECK(std::abs(p.z - (0.3 * p.x - 0.2 * p.y + 1)) < 1e-13);
                CHECK(distance(s.normal(u, v), n0) < 1e-12);
            }
        }
    }
}

TEST_CASE("degenerate patches give finite unit normals") {
    // A collapsed edge: row 0 is a single point (a triangular cap).
    Net cap = random_net(4, 4, 6);
    for (auto& p : cap[0]) p = glm::dvec3(0, 0, 2);
    const auto s = make(cap);
    for (double v : parameters(9)) {
        const auto n = s.normal(0.0, v);
        REQUIRE(std::isfinite(n.x));
        REQUIRE(std::isfinite(n.y));
        REQUIRE(std::isfinite(n.z));
        CHECK(std::abs(glm::length(n) - 1.0) < 1e-12);
        // It is the limit of the normals approaching the edge.
        CHECK(distance(n, s.normal(1e-4, v)) < 1e-2);
    }
    // Degenerate everywhere: a collinear net and a single point.
    Net line(3, std::vector<glm::dvec3>(3));
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) line[i][j] = glm::dvec3(double(i + j), 2.0 * double(i + j), 0.0);
    const Net point(2, std::vector<glm::dvec3>(2, glm::dvec3(1, 2, 3)));
    for (const Net* net : std::vector<const Net*>{&line, &point}) {
        const auto d = make(*net);
        for (double u : parameters(5)) {
            for (double v : parameters(5)) {
                const auto n = d.normal(u, v);
                CHECK(std::abs(glm::length(n) - 1.0) < 1e-12);
            }
        }
    }
    CHECK(std::abs(glm::dot(make(line).normal(0.3, 0.6), glm::normalize(glm::dvec3(1, 2, 0)))) < 1e-12);
    const auto tess = make(cap).tessellate(5, 5).value();
    for (const auto& n : tess.normals) CHECK(std::abs(glm::length(n) - 1.0) < 1e-12);
}

TEST_CASE("isoparametric curves are Bezier curves of the right degree on the surface") {
    const auto s = make(random_net(4, 6, 7));
    for (double c : parameters(5)) {
        const auto along_v = s.isoparametric_u(c);
        const auto along_u = s.isoparametric_v(c);
        CHECK(along_v.degree() == 5);
        CHECK(along_u.degree() == 3);
        for (double t : parameters(9)) {
            CHECK(distance(along_v.evaluate(t), s.evaluate(c, t)) < 1e-14);
            CHECK(distance(along_u.evaluate(t), s.evaluate(t, c)) < 1e-14);
        }
    }
    CHECK(s.rows().size() == 4);
    CHECK(s.columns().size() == 6);
    CHECK(s.control(99, -3) == s.rows().back().control().front());
}

TEST_CASE("parameters are clamped and NaN is treated as 0") {
    const auto s = make(random_net(3, 3, 8));
    CHECK(s.evaluate(2.0, -1.0) == s.evaluate(1.0, 0.0));
    CHECK(s.evaluate(std::nan(""), 0.5) == s.evaluate(0.0, 0.5));
    const auto n = s.normal(std::nan(""), std::nan(""));
    CHECK(std::abs(glm::length(n) - 1.0) < 1e-12);
}

TEST_CASE("tessellation matches evaluation, and its triangles face the normals") {
    // A height field over a grid, so that the patch does not fold over.
    Net net = random_net(4, 3, 9);
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 3; ++j) net[i][j] = glm::dvec3(double(i), double(j), 0.5 * net[i][j].z);
    const auto s = make(net);
    const auto t = s.tessellate(9, 7).value();
    REQUIRE(t.positions.size() == 63);
    REQUIRE(t.normals.size() == 63);
    for (int a = 0; a < 9; ++a) {
        for (int b = 0; b < 7; ++b) {
            const std::size_t k = std::size_t(a * 7 + b);
            CHECK(distance(t.positions[k], s.evaluate(a / 8.0, b / 6.0)) < 1e-13);
            CHECK(distance(t.normals[k], s.normal(a / 8.0, b / 6.0)) < 1e-10);
        }
    }
    const auto idx = grid_triangle_indices(9, 7);
    REQUIRE(idx.size() == 8 * 6 * 6);
    for (std::size_t k = 0; k < idx.size(); k += 3) {
        const auto& p0 = t.positions[idx[k]];
        const auto face = glm::cross(t.positions[idx[k + 1]] - p0, t.positions[idx[k + 2]] - p0);
        CHECK(glm::dot(face, t.normals[idx[k]]) > 0);
        CHECK(t.normals[idx[k]].z > 0);  // su x sv = +x cross +y
    }
    CHECK(grid_triangle_indices(1, 5).empty());
}

TEST_CASE("invalid nets and tessellation sizes are rejected with a message") {
    CHECK(BezierSurface::from_net({}).error() == "need at least 2 rows of control points, got 0");
    CHECK(BezierSurface::from_net({{{0, 0, 0}, {1, 0, 0}}}).error() == "need at least 2 rows of control points, got 1");
    CHECK(BezierSurface::from_net({{{0, 0, 0}}, {{1, 0, 0}}}).error() == "need at least 2 control points per row, got 1");
    Net ragged = random_net(3, 4, 10);
    ragged[2].pop_back();
    CHECK(BezierSurface::from_net(ragged).error() == "row 2 has 3 control points, row 0 has 4");
    Net bad = random_net(3, 3, 11);
    bad[1][2].y = std::nan("");
    CHECK(BezierSurface::from_net(bad).error() == "control point[1][2] is not a finite number");
    bad[1][2].y = HUGE_VAL;
    CHECK_FALSE(BezierSurface::from_net(bad).ok());
    bad[1][2].y = 1e101;
    CHECK(BezierSurface::from_net(bad).error() == "control point[1][2] is too large (a coordinate beyond 1e+100)");
    bad[1][2].y = 1e99;
    CHECK(BezierSurface::from_net(bad).ok());

    const auto s = make(random_net(2, 2, 12));
    CHECK(s.tessellate(1, 5).error() == "tessellation samples must lie in 2..4096 per direction, got 1");
    CHECK(s.tessellate(5, 4097).error() == "tessellation samples must lie in 2..4096 per direction, got 4097");
}
