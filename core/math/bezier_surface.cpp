#include "bezier_surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "i18n/translate.hpp"
#include "number_text.hpp"
#include "validate.hpp"

namespace splinelab {

namespace {

double clamp_parameter(double t) {
    if (!(t >= 0.0)) return 0.0;  // also NaN
    return t > 1.0 ? 1.0 : t;
}

// The points are convex combinations of the validated net, hence finite, so
// the factory cannot fail here.
BezierCurve<glm::dvec3> curve_through(std::vector<glm::dvec3> points) {
    return BezierCurve<glm::dvec3>::from_points(std::move(points)).value();
}

// normalise(su x sv) when su and sv span a plane; the angle test on unit
// vectors keeps it independent of the patch's scale.
bool unit_normal(const glm::dvec3& su, const glm::dvec3& sv, glm::dvec3& normal) {
    const double lu = glm::length(su);
    const double lv = glm::length(sv);
    if (!(lu > 0.0) || !(lv > 0.0)) return false;
    const glm::dvec3 n = glm::cross(su / lu, sv / lv);
    const double ln = glm::length(n);
    if (!(ln > 1e-10)) return false;  // sine of the angle between su and sv
    normal = n / ln;
    return true;
}

// B_i^n'(t) = n (B_(i-1)^(n-1)(t) - B_i^(n-1)(t)), the weight of P_i in p'(t).
void bernstein_derivative_weights(int n, double t, double* out) {
    const std::vector<double> lower = bernstein_basis(n - 1, t);
    for (int i = 0; i <= n; ++i) {
        const double left = i >= 1 ? lower[static_cast<std::size_t>(i - 1)] : 0.0;
        const double right = i <= n - 1 ? lower[static_cast<std::size_t>(i)] : 0.0;
        out[i] = double(n) * (left - right);
    }
}

}  // namespace

Result<BezierSurface> BezierSurface::from_net(const std::vector<std::vector<glm::dvec3>>& net) {
    if (auto e = check_count(net, 2, N_("need at least {count} rows of control points, got {got}"))) return *e;
    if (auto e = check_count(net[0], 2, N_("need at least {count} control points per row, got {got}"))) return *e;
    for (std::size_t i = 0; i < net.size(); ++i) {
        if (net[i].size() != net[0].size()) {
            return make_error(ErrorCode::invalid, {}, N_("row {row} has {count} control points, row 0 has {first}"),
                              {{"row", std::to_string(i)}, {"count", std::to_string(net[i].size())},
                               {"first", std::to_string(net[0].size())}});
        }
        const std::string row = std::to_string(i);
        if (auto e = check_finite(net[i], N_("control point[{row}][{index}] is not a finite number"), {{"row", row}}))
            return *e;
        for (std::size_t j = 0; j < net[i].size(); ++j) {
            const glm::dvec3 a = glm::abs(net[i][j]);
            if (std::max({a.x, a.y, a.z}) > max_surface_coordinate) {
                return make_error(ErrorCode::invalid, {},
                                  N_("control point[{row}][{index}] is too large (a coordinate beyond {limit})"),
                                  {{"row", row}, {"index", std::to_string(j)}, {"limit", number_text(max_surface_coordinate)}});
            }
        }
    }
    std::vector<BezierCurve<glm::dvec3>> rows;
    rows.reserve(net.size());
    for (const auto& row : net) rows.push_back(curve_through(row));
    std::vector<BezierCurve<glm::dvec3>> columns;
    columns.reserve(net[0].size());
    for (std::size_t j = 0; j < net[0].size(); ++j) {
        std::vector<glm::dvec3> column;
        column.reserve(net.size());
        for (const auto& row : net) column.push_back(row[j]);
        columns.push_back(curve_through(std::move(column)));
    }
    return BezierSurface(std::move(rows), std::move(columns));
}

const glm::dvec3& BezierSurface::control(int i, int j) const {
    const auto r = static_cast<std::size_t>(std::clamp(i, 0, degree_u()));
    const auto c = static_cast<std::size_t>(std::clamp(j, 0, degree_v()));
    return rows_[r].control()[c];
}

BezierCurve<glm::dvec3> BezierSurface::isoparametric_u(double u0) const {
    const double u = clamp_parameter(u0);
    std::vector<glm::dvec3> points;
    points.reserve(columns_.size());
    for (const auto& column : columns_) points.push_back(column.evaluate(u));
    return curve_through(std::move(points));
}

BezierCurve<glm::dvec3> BezierSurface::isoparametric_v(double v0) const {
    const double v = clamp_parameter(v0);
    std::vector<glm::dvec3> points;
    points.reserve(rows_.size());
    for (const auto& row : rows_) points.push_back(row.evaluate(v));
    return curve_through(std::move(points));
}

glm::dvec3 BezierSurface::evaluate(double u, double v) const {
    return isoparametric_v(v).evaluate(clamp_parameter(u));
}

glm::dvec3 BezierSurface::evaluate_bernstein(double u, double v) const {
    const std::vector<double> bu = bernstein_basis(degree_u(), clamp_parameter(u));
    const std::vector<double> bv = bernstein_basis(degree_v(), clamp_parameter(v));
    glm::dvec3 sum(0.0);
    for (std::size_t i = 0; i < bu.size(); ++i) {
        for (std::size_t j = 0; j < bv.size(); ++j) sum += bu[i] * bv[j] * rows_[i].control()[j];
    }
    return sum;
}

glm::dvec3 BezierSurface::derivative_u(double u, double v) const {
    return isoparametric_v(v).tangent(clamp_parameter(u));
}

glm::dvec3 BezierSurface::derivative_v(double u, double v) const {
    return isoparametric_u(u).tangent(clamp_parameter(v));
}

glm::dvec3 BezierSurface::normal(double u, double v) const {
    glm::dvec3 n;
    if (unit_normal(derivative_u(u, v), derivative_v(u, v), n)) return n;
    return fallback_normal(clamp_parameter(u), clamp_parameter(v));
}

glm::dvec3 BezierSurface::fallback_normal(double u, double v) const {
    // Step towards the inside: the normal there tends to the one-sided limit
    // at a collapsed edge or corner as the step shrinks.
    for (double h : {1e-7, 1e-5, 1e-3, 1e-2, 0.1, 0.3}) {
        const double u2 = u < 0.5 ? u + h : u - h;
        const double v2 = v < 0.5 ? v + h : v - h;
        glm::dvec3 n;
        if (unit_normal(derivative_u(u2, v2), derivative_v(u2, v2), n)) return n;
    }
    // Degenerate everywhere: the surface is a curve or a point.
    glm::dvec3 along = derivative_u(u, v);
    if (!(glm::length(along) > 0.0)) along = derivative_v(u, v);
    if (!(glm::length(along) > 0.0)) along = control(degree_u(), degree_v()) - control(0, 0);
    if (!(glm::length(along) > 0.0)) return {0.0, 0.0, 1.0};
    const glm::dvec3 d = glm::normalize(along);
    const glm::dvec3 a = glm::abs(d);
    const glm::dvec3 axis = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0)
                            : a.y <= a.z             ? glm::dvec3(0, 1, 0)
                                                     : glm::dvec3(0, 0, 1);
    return glm::normalize(glm::cross(d, axis));
}

Result<SurfaceTessellation> BezierSurface::tessellate(int samples_u, int samples_v) const {
    for (int s : {samples_u, samples_v}) {
        if (s < 2 || s > 4096) {
            return make_error(ErrorCode::invalid, {}, N_("tessellation samples must lie in 2..4096 per direction, got {got}"),
                              {{"got", std::to_string(s)}});
        }
    }
    const int m = degree_u();
    const int n = degree_v();
    const auto mu = static_cast<std::size_t>(m + 1);
    const auto nv = static_cast<std::size_t>(n + 1);
    const auto su = static_cast<std::size_t>(samples_u);
    const auto sv = static_cast<std::size_t>(samples_v);

    // Bernstein values and derivative weights at every grid parameter.
    std::vector<double> bu(su * mu), du(su * mu), bv(sv * nv), dv(sv * nv);
    for (std::size_t a = 0; a < su; ++a) {
        const double u = double(a) / double(su - 1);
        const std::vector<double> b = bernstein_basis(m, u);
        std::copy(b.begin(), b.end(), bu.begin() + static_cast<std::ptrdiff_t>(a * mu));
        bernstein_derivative_weights(m, u, &du[a * mu]);
    }
    for (std::size_t b = 0; b < sv; ++b) {
        const double v = double(b) / double(sv - 1);
        const std::vector<double> w = bernstein_basis(n, v);
        std::copy(w.begin(), w.end(), bv.begin() + static_cast<std::ptrdiff_t>(b * nv));
        bernstein_derivative_weights(n, v, &dv[b * nv]);
    }

    SurfaceTessellation t;
    t.samples_u = samples_u;
    t.samples_v = samples_v;
    t.positions.resize(su * sv);
    t.normals.resize(su * sv);
    // For one u: the net collapsed to a curve in v (S and dS/du at that u).
    std::vector<glm::dvec3> at_u(nv), du_at_u(nv);
    for (std::size_t a = 0; a < su; ++a) {
        for (std::size_t j = 0; j < nv; ++j) {
            glm::dvec3 s(0.0), d(0.0);
            for (std::size_t i = 0; i < mu; ++i) {
                const glm::dvec3& p = rows_[i].control()[j];
                s += bu[a * mu + i] * p;
                d += du[a * mu + i] * p;
            }
            at_u[j] = s;
            du_at_u[j] = d;
        }
        for (std::size_t b = 0; b < sv; ++b) {
            glm::dvec3 s(0.0), dsu(0.0), dsv(0.0);
            for (std::size_t j = 0; j < nv; ++j) {
                s += bv[b * nv + j] * at_u[j];
                dsu += bv[b * nv + j] * du_at_u[j];
                dsv += dv[b * nv + j] * at_u[j];
            }
            const std::size_t k = a * sv + b;
            t.positions[k] = s;
            if (!unit_normal(dsu, dsv, t.normals[k])) {
                t.normals[k] = normal(double(a) / double(su - 1), double(b) / double(sv - 1));  // rare
            }
        }
    }
    return t;
}

std::vector<std::uint32_t> grid_triangle_indices(int samples_u, int samples_v) {
    if (samples_u < 2 || samples_v < 2 || samples_u > 4096 || samples_v > 4096) return {};
    const auto su = static_cast<std::uint32_t>(samples_u);
    const auto sv = static_cast<std::uint32_t>(samples_v);
    std::vector<std::uint32_t> idx;
    idx.reserve(std::size_t(su - 1) * std::size_t(sv - 1) * 6);
    for (std::uint32_t a = 0; a + 1 < su; ++a) {
        for (std::uint32_t b = 0; b + 1 < sv; ++b) {
            const std::uint32_t p = a * sv + b;
            // Counter-clockwise seen from the side dS/du x dS/dv points to.
            idx.insert(idx.end(), {p, p + sv, p + 1, p + sv, p + sv + 1, p + 1});
        }
    }
    return idx;
}

}  // namespace splinelab
