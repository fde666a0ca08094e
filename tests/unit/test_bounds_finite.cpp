// Documents at the limits of the state format (core/state/limits.hpp), for
// every family and variant: they build, and every number computed from them
// is finite: positions and both derivatives across the domain, the joints'
// continuity measures, arc length and curvature, the refined polygons.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "math/arc_length.hpp"
#include "math/curvature.hpp"
#include "state/curve_scene.hpp"
#include "state/limits.hpp"

using namespace splinelab;
using namespace splinelab::state;
using P = glm::dvec2;

namespace {

constexpr double X = limits::kMaxCoordinate;
constexpr double T = limits::kMaxTangent;
constexpr double U = limits::kMaxParameter;
constexpr double Gap = limits::kMinParameterGap;

bool finite(const P& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// n points jumping between the corners of the coordinate box.
Json extreme_points(std::size_t n) {
    Json pts = Json::array();
    for (std::size_t i = 0; i < n; ++i) pts.push_back({i % 2 ? X : -X, (i / 2) % 2 ? -X : X});
    return pts;
}

// Parameters from -U to U with the smallest allowed gap after the first.
std::vector<double> extreme_params(std::size_t n) {
    std::vector<double> u{-U, -U + Gap};
    for (std::size_t i = 2; i < n; ++i) u.push_back(-U + 2 * U * double(i - 1) / double(n - 2));
    u.resize(n);
    u.back() = U;
    return u;
}

Result<CurveScene<P>> parse(const std::string& demo, Json fields) {
    fields["version"] = 1;
    fields["demo"] = demo;
    auto doc = parse_scene_document(fields.dump());
    if (!doc) return make_error(doc.error());
    return parse_curve_scene<P>(doc.value());
}

void check_curve_finite(const PiecewiseCurve<P>& curve) {
    const double a = curve.begin(), b = curve.end();
    REQUIRE(std::isfinite(a));
    REQUIRE(std::isfinite(b));
    constexpr int kSamples = 400;
    for (int i = 0; i <= kSamples; ++i) {
        const double u = a * (1.0 - double(i) / kSamples) + b * (double(i) / kSamples);
        const JointSide<P> s = curve.evaluate(u);
        CAPTURE(u);
        REQUIRE(finite(s.position));
        REQUIRE(finite(s.first));
        REQUIRE(finite(s.second));
        REQUIRE(std::isfinite(curvature(s.first, s.second)));
    }
    for (const auto& j : curve.joints()) {
        CAPTURE(j.u);
        REQUIRE(std::isfinite(j.u));
        const ContinuityReport& c = j.continuity;
        for (double v : {c.position_gap, c.first_gap, c.second_gap, c.tangent_angle, c.curvature_left,
                         c.curvature_right, c.curvature_gap})
            REQUIRE(std::isfinite(v));
    }
    const auto path = function_curve([&](double u) { return curve.position(u); },
                                     [&](double u) { return curve.evaluate(u).first; }, a, b);
    const double length = arc_length(path, 1e-6);
    CHECK(std::isfinite(length));
    CHECK(length > 0.0);
}

void check_scene(const std::string& demo, const Json& fields) {
    CAPTURE(demo);
    CAPTURE(fields.dump().substr(0, 300));
    auto scene = parse(demo, fields);
    REQUIRE_MESSAGE(scene.ok(), scene.error());
    if (const auto* sub = std::get_if<SubdivisionScene<P>>(&scene.value())) {
        auto polygon = refine_subdivision_scene(*sub);
        REQUIRE_MESSAGE(polygon.ok(), polygon.error());
        for (const P& p : polygon.value()) REQUIRE(finite(p));
        return;
    }
    auto curve = build_curve(scene.value());
    REQUIRE_MESSAGE(curve.ok(), curve.error());
    check_curve_finite(curve.value());
    auto params = scene_parameters(scene.value());
    REQUIRE(params.ok());
    for (double u : params.value()) REQUIRE(std::isfinite(u));
}

}  // namespace

TEST_CASE("bezier at the bounds: one curve of the largest degree, open and closed splines") {
    check_scene("bezier", {{"points", extreme_points(limits::kMaxPolynomialPoints)}});
    check_scene("bezier", {{"points", extreme_points(3 * 200 + 1)}, {"spline", true}});
    check_scene("bezier", {{"points", extreme_points(3 * 200)}, {"spline", true}, {"closed", true},
                           {"joints", Json(std::vector<std::string>(200, "smooth"))}});
}

TEST_CASE("lagrange at the bounds: every node spacing, and explicit parameters at the limits") {
    for (const char* nodes : {"equispaced", "chebyshev", "chord-length"})
        check_scene("lagrange", {{"points", extreme_points(12)}, {"nodes", nodes}});
    check_scene("lagrange", {{"points", extreme_points(12)}, {"params", extreme_params(12)}});
}

TEST_CASE("hermite at the bounds: largest tangents over the widest and the narrowest intervals") {
    Json tangents = Json::array();
    for (int i = 0; i < 9; ++i) tangents.push_back({i % 2 ? T : -T, i % 3 ? -T : T});
    check_scene("hermite", {{"points", extreme_points(9)}, {"tangents", tangents}, {"params", extreme_params(9)}});
    check_scene("hermite", {{"points", extreme_points(9)}, {"tangents", tangents}});
}

TEST_CASE("catmull-rom at the bounds: tension and alpha at their ends, every end mode and tangent rule") {
    for (double tension : {-limits::kMaxCardinalTension, 0.0, 0.5, limits::kMaxCardinalTension})
        for (double alpha : {0.0, 0.5, limits::kMaxAlpha})
            for (const char* end : {"reflect", "duplicate", "tangent-guides"})
                for (const char* rule : {"chord-difference", "barry-goldman"})
                    check_scene("catmull-rom", {{"points", extreme_points(7)},
                                                {"tension", tension},
                                                {"alpha", alpha},
                                                {"end", end},
                                                {"tangent_rule", rule}});
    check_scene("catmull-rom", {{"points", extreme_points(7)}, {"alpha", 0.5}, {"closed", true}});
}

TEST_CASE("natural cubic at the bounds: every boundary with both parameterizations and explicit parameters") {
    for (const char* boundary : {"natural", "closed", "not-a-knot", "clamped"})
        for (const char* param : {"uniform", "chord-length"}) {
            Json f = {{"points", extreme_points(8)}, {"boundary", boundary}, {"parameterization", param}};
            if (std::string(boundary) == "clamped") f["end_tangents"] = {{T, -T}, {-T, T}};
            check_scene("natural-cubic", f);
        }
    check_scene("natural-cubic", {{"points", extreme_points(8)}, {"params", extreme_params(8)}});
    check_scene("natural-cubic-closed", {{"points", extreme_points(8)}, {"params", extreme_params(9)}});
}

TEST_CASE("bspline at the bounds: every degree, knots at the limits with the smallest gap, uniform and closed") {
    for (int p = limits::kMinDegree; p <= limits::kMaxDegree; ++p) {
        const std::size_t n = 12;
        std::vector<double> knots(std::size_t(p) + 1, -U);
        knots.push_back(-U + Gap);
        while (knots.size() < n) knots.push_back(-U + 2 * U * double(knots.size() - std::size_t(p)) / double(n - std::size_t(p)));
        knots.resize(n);
        for (int k = 0; k <= p; ++k) knots.push_back(U);
        check_scene("bspline", {{"points", extreme_points(n)}, {"degree", p}, {"knots", knots}});
        check_scene("bspline", {{"points", extreme_points(n)}, {"degree", p}, {"knots", "uniform"}});
        check_scene("bspline", {{"points", extreme_points(n)}, {"degree", p}, {"closed", true}});
    }
}

TEST_CASE("nurbs at the bounds: weights at both limits next to each other, on the widest points") {
    for (int p = limits::kMinDegree; p <= limits::kMaxDegree; ++p) {
        std::vector<double> w;
        for (int i = 0; i < 10; ++i) w.push_back(i % 2 ? limits::kMaxWeight : limits::kMinWeight);
        check_scene("nurbs", {{"points", extreme_points(10)}, {"degree", p}, {"weights", w}});
        check_scene("nurbs", {{"points", extreme_points(10)}, {"degree", p}, {"weights", w}, {"knots", "uniform"}});
    }
}

TEST_CASE("subdivision at the bounds: every scheme, deepest level, widest points, open and closed") {
    for (const char* scheme : {"chaikin", "cubic-bspline", "four-point", "lane-riesenfeld"})
        for (bool closed : {true, false}) {
            Json f = {{"points", extreme_points(9)}, {"scheme", scheme}, {"levels", limits::kMaxSubdivisionLevels},
                      {"closed", closed}};
            if (std::string(scheme) == "four-point") f["tension"] = limits::kMaxFourPointTension;
            if (std::string(scheme) == "lane-riesenfeld") f["degree"] = limits::kMaxDegree;
            check_scene("subdivision", f);
        }
}
