// The fuzz regression corpus (tests/fuzz/regression/state_cli): documents that
// once crashed a reader or a build. Each must now be refused with a message,
// or build a curve whose every sampled position is finite.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "math/hermite.hpp"
#include "math/nurbs.hpp"
#include "state/curve_scene.hpp"

using namespace splinelab;

namespace {

template <class P>
std::string replay(const state::SceneDocument& doc) {
    auto scene = state::parse_curve_scene<P>(doc);
    if (!scene) return scene.error();
    if (std::holds_alternative<state::SubdivisionScene<P>>(scene.value())) {
        auto polygon = state::refine_subdivision_scene(std::get<state::SubdivisionScene<P>>(scene.value()));
        return polygon ? "" : polygon.error();
    }
    auto curve = state::build_curve(scene.value());
    if (!curve) return curve.error();
    for (int i = 0; i <= 64; ++i) {
        const P p = curve->position(curve->begin() + (curve->end() - curve->begin()) * i / 64.0);
        for (int k = 0; k < P::length(); ++k) REQUIRE(std::isfinite(p[k]));
    }
    return "";
}

}  // namespace

TEST_CASE("the fuzz regression corpus is refused with a message or builds a finite curve") {
    const std::filesystem::path dir = std::filesystem::path(SPLINELAB_FUZZ_REGRESSION_DIR) / "state_cli";
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        std::ifstream in(entry.path(), std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        CAPTURE(entry.path().filename().string());
        ++files;
        auto doc = state::parse_scene_document(text.str(), state::limits::kLocalFile);
        if (!doc) {
            CHECK(!doc.error().empty());
            continue;
        }
        if (!state::is_curve_demo(doc->demo)) continue;
        const std::string error = state::point_dimension(doc->body) == 3 ? replay<glm::dvec3>(doc.value())
                                                                          : replay<glm::dvec2>(doc.value());
        MESSAGE(error);
    }
    CHECK(files > 0);
}

TEST_CASE("a NURBS whose weighted points overflow is refused, not aborted") {
    auto doc = state::parse_scene_document(
        R"({"version": 1, "demo": "nurbs", "points": [[1e300, 0], [1e300, 1e300], [0, 1]], "degree": 2,
            "weights": [1e10, 1e10, 1]})");
    REQUIRE(doc);
    // The state format's bounds refuse it first; the math would refuse it too.
    auto scene = state::parse_curve_scene<glm::dvec2>(doc.value());
    REQUIRE_FALSE(scene);
    CHECK(scene.code() == ErrorCode::out_of_range);
    const auto knots = KnotVector::open_uniform(2, 3);
    REQUIRE(knots);
    const auto direct = NurbsCurve<glm::dvec2>::create({{1e300, 0}, {1e300, 1e300}, {0, 1}}, {1e10, 1e10, 1}, knots.value());
    CHECK_FALSE(direct);
}

TEST_CASE("a Hermite spline whose parameter interval overflows its Bezier points is refused, not aborted") {
    auto doc = state::parse_scene_document(
        R"({"version": 1, "demo": "hermite", "points": [[-3, 0], [0, 2], [3, 0]],
            "tangents": [[2, 4], [3, 0], [2, -4]], "params": [0, 1e308, 1.7e308]})");
    REQUIRE(doc);
    // The state format's bounds refuse it first; the math would refuse it too.
    auto scene = state::parse_curve_scene<glm::dvec2>(doc.value());
    REQUIRE_FALSE(scene);
    CHECK(scene.code() == ErrorCode::out_of_range);
    const auto direct = HermiteSpline<glm::dvec2>::from_tangents({{-3, 0}, {0, 2}, {3, 0}}, {{2, 4}, {3, 0}, {2, -4}},
                                                                 {0, 1e308, 1.7e308});
    CHECK_FALSE(direct);
}
