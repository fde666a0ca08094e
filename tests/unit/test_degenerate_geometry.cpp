// Degenerate geometry for every family, through the state reader and
// build_curve as a document would go: coincident and collinear points, zero
// tangents, knots at full multiplicity, points 1e-12 apart, and 1e5 points.
// Each case either builds a curve whose every sampled number is finite, or
// is refused with a message; none crashes.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "math/bspline.hpp"
#include "math/curvature.hpp"
#include "state/curve_scene.hpp"

using namespace splinelab;
using namespace splinelab::state;
using P = glm::dvec2;

namespace {

bool finite(const P& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

enum class Outcome { Curve, Error };

// Parses and builds the document; a built curve is sampled (position, both
// derivatives, curvature) and its joints measured, all of which must be finite.
Outcome build_and_sample(const std::string& demo, Json fields, int samples = 300) {
    fields["version"] = 1;
    fields["demo"] = demo;
    CAPTURE(demo);
    CAPTURE(fields.dump().substr(0, 240));
    auto doc = parse_scene_document(fields.dump());
    REQUIRE(doc.ok());
    auto scene = parse_curve_scene<P>(doc.value());
    if (!scene) {
        CHECK(!scene.error().empty());
        return Outcome::Error;
    }
    if (const auto* sub = std::get_if<SubdivisionScene<P>>(&scene.value())) {
        auto polygon = refine_subdivision_scene(*sub);
        if (!polygon) {
            CHECK(!polygon.error().empty());
            return Outcome::Error;
        }
        for (const P& p : polygon.value()) REQUIRE(finite(p));
        return Outcome::Curve;
    }
    auto curve = build_curve(scene.value());
    if (!curve) {
        CHECK(!curve.error().empty());
        return Outcome::Error;
    }
    const double a = curve->begin(), b = curve->end();
    for (int i = 0; i <= samples; ++i) {
        const double s = double(i) / samples;
        const JointSide<P> side = curve->evaluate(a * (1 - s) + b * s);
        REQUIRE(finite(side.position));
        REQUIRE(finite(side.first));
        REQUIRE(finite(side.second));
        REQUIRE(std::isfinite(curvature(side.first, side.second)));
    }
    for (const auto& j : curve->joints()) {
        REQUIRE(std::isfinite(j.continuity.position_gap));
        REQUIRE(std::isfinite(j.continuity.tangent_angle));
    }
    return Outcome::Curve;
}

Json repeated(P p, std::size_t n) {
    Json pts = Json::array();
    for (std::size_t i = 0; i < n; ++i) pts.push_back({p.x, p.y});
    return pts;
}

Json on_line(std::size_t n, double step) {
    Json pts = Json::array();
    for (std::size_t i = 0; i < n; ++i) pts.push_back({double(i) * step, 2.0 * double(i) * step});
    return pts;
}

// Points that coincide in pairs: p0 p0 p1 p1 ...
Json doubled(std::size_t n) {
    Json pts = Json::array();
    for (std::size_t i = 0; i < n; ++i) pts.push_back({double(i / 2), double((i / 2) % 2)});
    return pts;
}

// Every curve-document variant over the given points (each family's fields
// that change how points are used).
std::vector<std::pair<std::string, Json>> every_variant(const Json& pts) {
    std::vector<std::pair<std::string, Json>> out;
    out.push_back({"bezier", {{"points", pts}}});
    if (pts.size() % 3 == 1) out.push_back({"bezier", {{"points", pts}, {"spline", true}}});
    for (const char* nodes : {"equispaced", "chebyshev", "chord-length"})
        out.push_back({"lagrange", {{"points", pts}, {"nodes", nodes}}});
    out.push_back({"hermite", {{"points", pts}, {"tangents", repeated({1, -1}, pts.size())}}});
    for (double alpha : {0.0, 0.5, 1.0})
        for (const char* end : {"reflect", "duplicate", "tangent-guides"})
            out.push_back({"catmull-rom", {{"points", pts}, {"alpha", alpha}, {"end", end}, {"tangent_rule", "barry-goldman"}}});
    out.push_back({"catmull-rom", {{"points", pts}, {"closed", true}}});
    for (const char* boundary : {"natural", "closed", "not-a-knot"})
        for (const char* param : {"uniform", "chord-length"})
            out.push_back({"natural-cubic", {{"points", pts}, {"boundary", boundary}, {"parameterization", param}}});
    for (int p : {1, 2, 3, 5})
        for (const char* knots : {"open-uniform", "uniform"}) {
            out.push_back({"bspline", {{"points", pts}, {"degree", p}, {"knots", knots}}});
            out.push_back({"nurbs", {{"points", pts}, {"degree", p}, {"knots", knots}}});
        }
    out.push_back({"bspline", {{"points", pts}, {"closed", true}}});
    for (const char* scheme : {"chaikin", "cubic-bspline", "four-point", "lane-riesenfeld"})
        for (bool closed : {true, false})
            out.push_back({"subdivision", {{"points", pts}, {"scheme", scheme}, {"closed", closed}, {"levels", 6}}});
    return out;
}

}  // namespace

TEST_CASE("coincident points: all at one place, and in coincident pairs") {
    for (std::size_t n : {1u, 2u, 4u, 7u})
        for (const auto& [demo, fields] : every_variant(repeated({0.5, -2}, n))) build_and_sample(demo, fields);
    for (const auto& [demo, fields] : every_variant(doubled(10))) build_and_sample(demo, fields);
    // Chord-length parameters need distinct neighbours: a clear refusal.
    CHECK(build_and_sample("natural-cubic", {{"points", doubled(6)}, {"parameterization", "chord-length"}}) ==
          Outcome::Error);
}

TEST_CASE("collinear points: every family builds a finite curve on the line") {
    for (const auto& [demo, fields] : every_variant(on_line(7, 0.75))) CHECK(build_and_sample(demo, fields) == Outcome::Curve);
}

TEST_CASE("points 1e-12 apart") {
    for (const auto& [demo, fields] : every_variant(on_line(7, 1e-12))) build_and_sample(demo, fields);
    // Two tight clusters far apart.
    Json pts = {{0, 0}, {1e-12, 0}, {5, 5}, {5, 5 + 1e-12}, {10, 0}, {10 + 1e-12, 1e-12}, {20, 3}};
    for (const auto& [demo, fields] : every_variant(pts)) build_and_sample(demo, fields);
}

TEST_CASE("zero tangents: hermite and clamped ends with zero vectors, cardinal tension 0") {
    const Json pts = {{0, 0}, {1, 2}, {3, 1}, {4, 3}};
    CHECK(build_and_sample("hermite", {{"points", pts}, {"tangents", repeated({0, 0}, 4)}}) == Outcome::Curve);
    CHECK(build_and_sample("hermite", {{"points", repeated({1, 1}, 4)}, {"tangents", repeated({0, 0}, 4)}}) ==
          Outcome::Curve);
    CHECK(build_and_sample("natural-cubic", {{"points", pts}, {"boundary", "clamped"}, {"end_tangents", repeated({0, 0}, 2)}}) ==
          Outcome::Curve);
    CHECK(build_and_sample("catmull-rom", {{"points", pts}, {"tension", 0}}) == Outcome::Curve);
    // A Bezier curve whose end handles sit on the end points has zero end tangents.
    CHECK(build_and_sample("bezier", {{"points", {{0, 0}, {0, 0}, {1, 1}, {1, 1}}}}) == Outcome::Curve);
}

TEST_CASE("knots at full multiplicity: interior knots repeated p and p+1 times") {
    const Json pts = {{0, 0}, {1, 2}, {2, -1}, {3, 2}, {4, 0}, {5, 1}, {6, -1}, {7, 0}};
    for (int p = 1; p <= 3; ++p) {
        CAPTURE(p);
        for (int m : {p, p + 1}) {
            // p+1 clamped ends, one interior knot of multiplicity m, then filled evenly.
            std::vector<double> knots(std::size_t(p) + 1, 0.0);
            for (int k = 0; k < m; ++k) knots.push_back(0.5);
            const std::size_t total = pts.size() + std::size_t(p) + 1;
            const std::size_t fill = total - knots.size() - std::size_t(p) - 1;
            for (std::size_t k = 0; k < fill; ++k) knots.push_back(0.5 + 0.5 * double(k + 1) / double(fill + 1));
            for (int k = 0; k <= p; ++k) knots.push_back(1.0);
            CHECK(build_and_sample("bspline", {{"points", pts}, {"degree", p}, {"knots", knots}}) == Outcome::Curve);
            CHECK(build_and_sample("nurbs", {{"points", pts}, {"degree", p}, {"knots", knots}}) == Outcome::Curve);
        }
        // Every knot at one value: an empty domain, refused.
        CHECK(build_and_sample("bspline", {{"points", pts}, {"degree", p},
                                           {"knots", std::vector<double>(pts.size() + std::size_t(p) + 1, 0.0)}}) ==
              Outcome::Error);
    }
}

TEST_CASE("1e5 points build and sample for the piecewise families") {
    // Small whole coordinates, so that 1e5 points fit in one document (1 MiB).
    const std::size_t n = 100000;
    Json pts = Json::array();
    for (std::size_t i = 0; i < n; ++i) pts.push_back({int(i % 100), int(i % 7)});
    CHECK(build_and_sample("catmull-rom", {{"points", pts}, {"alpha", 0.5}}, 1000) == Outcome::Curve);
    CHECK(build_and_sample("natural-cubic", {{"points", pts}, {"parameterization", "chord-length"}}, 1000) ==
          Outcome::Curve);
    CHECK(build_and_sample("natural-cubic-closed", {{"points", pts}}, 1000) == Outcome::Curve);
    // Hermite carries a tangent per point: half as many fit in 1 MiB.
    Json half = Json::array(), tangents = Json::array();
    for (std::size_t i = 0; i < n / 2; ++i) {
        half.push_back(pts[i]);
        tangents.push_back({1, int(i % 3) - 1});
    }
    CHECK(build_and_sample("hermite", {{"points", half}, {"tangents", tangents}}, 1000) == Outcome::Curve);
    Json path = pts;
    path.erase(path.end() - 3, path.end());  // 3k+1 points
    CHECK(build_and_sample("bezier", {{"points", path}, {"spline", true}}, 1000) == Outcome::Curve);
    CHECK(build_and_sample("subdivision", {{"points", pts}, {"scheme", "cubic-bspline"}, {"levels", 2}}) ==
          Outcome::Curve);
    // B-splines through de Boor directly: build_curve's Bezier decomposition
    // of 1e5 points is the linear-cost issue's (its benchmarks cover it).
    std::vector<P> control;
    for (const auto& p : pts) control.push_back({p[0].get<double>(), p[1].get<double>()});
    auto b = BSpline<P>::open_uniform(control, 3);
    REQUIRE(b.ok());
    for (int i = 0; i <= 1000; ++i) REQUIRE(finite(b->evaluate(double(i) / 1000)));
}
