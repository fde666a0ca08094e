// Malformed checks and checks that do not fit the scene are refused with
// an Error naming the field; every kind and measure of the docs' tables
// is one the core knows, and back.
#include <doctest/doctest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "exercise_check_helpers.hpp"

using namespace splinelab;
using namespace splinelab::test;

namespace {

const char* kCubic = R"({"version": 1, "demo": "bezier", "points": [[0, 0], [1, 2], [4, 1], [6, 0]]})";

// The first column of the markdown table under `heading`: `name` cells.
std::set<std::string> table_names(const std::string& heading) {
    std::ifstream in(SPLINELAB_EXERCISE_FORMAT_DOC);
    std::stringstream text;
    text << in.rdbuf();
    const std::string doc = text.str();
    std::set<std::string> names;
    std::size_t at = doc.find(heading);
    REQUIRE(at != std::string::npos);
    at = doc.find("\n|", at);
    for (std::size_t line = at + 1; line < doc.size() && doc[line] == '|';) {
        const std::size_t end = doc.find('\n', line);
        const std::string row = doc.substr(line, end - line);
        // The first cell; "`degree`, `point_count`, ..." names several.
        const std::string cell = row.substr(0, row.find('|', 1));
        for (std::size_t a = cell.find('`'); a != std::string::npos;) {
            const std::size_t b = cell.find('`', a + 1);
            if (b == std::string::npos) break;
            names.insert(cell.substr(a + 1, b - a - 1));
            a = cell.find('`', b + 1);
        }
        if (end == std::string::npos) break;
        line = end + 1;
    }
    return names;
}

}  // namespace

TEST_CASE("malformed checks name the field") {
    const auto scene = scene_of(kCubic);
    CHECK(check_error(scene, R"({"check": "tangnet", "u": 0})").field == "check");
    CHECK(check_error(scene, R"({"u": 0})").field == "check");
    CHECK(check_error(scene, R"({"check": "point_at", "u": 0.5, "target": [1, 1]})").field == "tolerance");
    CHECK(check_error(scene, R"({"check": "point_at", "u": 0.5, "target": "here", "tolerance": 1})").field == "target");
    CHECK(check_error(scene, R"({"check": "point_at", "u": 0.5, "target": [1, "y"], "tolerance": 1})").field == "target[1]");
    CHECK(check_error(scene, R"({"check": "point_at", "u": 0.5, "target": [1, 1], "tolerence": 1})").field == "tolerence");
    CHECK(check_error(scene, R"({"check": "point_at", "u": 1.5, "target": [1, 1], "tolerance": 1})").field == "u");
    CHECK(check_error(scene, R"({"check": "degree", "equals": 3, "at_least": 2})").field == "at_least");
    CHECK(check_error(scene, R"({"check": "degree"})").field == "equals");
    CHECK(check_error(scene, R"({"check": "arc_length", "equals": 3})").field == "tolerance");
    CHECK(check_error(scene, R"({"check": "degree", "at_least": 2, "tolerance": 1})").field == "tolerance");
    CHECK(check_error(scene, R"({"check": "tangent", "u": 0})").field == "direction");
    CHECK(check_error(scene, R"({"check": "tangent", "u": 0, "joint": 1, "direction": [1, 0]})").field == "u");
    CHECK(check_error(scene, R"({"check": "continuity", "joint": 1, "at_least": "C3"})").field == "at_least");
    CHECK(check_error(scene, R"({"check": "inside", "min": [1, 1], "max": [0, 2]})").field == "min");
}

TEST_CASE("a check that does not fit the demo says which demos it fits") {
    const auto hermite = scene_of(R"({"version": 1, "demo": "hermite", "points": [[0, 0], [1, 0], [2, 0]],
        "tangents": [[1, 0], [1, 0], [1, 0]]})");
    const auto knots = check_error(hermite, R"({"check": "knots", "property": "clamped"})");
    CHECK(knots.message == "\"knots\" checks a bspline or nurbs scene, not hermite");
    CHECK(check_error(hermite, R"({"check": "ik_reached", "tolerance": 1})").field == "check");
    CHECK(check_error(hermite, R"({"check": "tangent", "family": "natural", "u": 0, "direction": [1, 0]})").field == "family");
    const auto animation = scene_of(R"({"version": 1, "demo": "animation", "points": [[0, 0], [1, 0]]})");
    CHECK(check_error(animation, R"({"check": "continuity", "joint": 1, "at_least": "C0"})").message ==
          "\"continuity\" checks a curve scene, not animation");
}

TEST_CASE("joints and segments that do not exist") {
    const auto path = scene_of(R"({"version": 1, "demo": "bezier", "spline": true,
        "points": [[0, 0], [1, 1], [2, 1], [3, 0], [4, 1], [5, 1], [6, 0]]})");
    const auto joint = check_error(path, R"({"check": "continuity", "joint": 2, "at_least": "C0"})");
    CHECK(joint.field == "joint");
    CHECK(joint.message == "\"joint\" is 2, but the curve has 1 joint");
    CHECK(check_error(path, R"({"check": "no_self_loop", "segment": 3})").field == "segment");
    const auto one = scene_of(kCubic);
    CHECK(check_error(one, R"({"check": "continuity", "joint": 1, "at_least": "C0"})").message ==
          "\"joint\": the curve is one piece and has no joints");
}

TEST_CASE("a compare scene's check names its family") {
    const auto compare = scene_of(R"({"version": 1, "demo": "compare", "points": [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]]})");
    CHECK(check_error(compare, R"({"check": "arc_length", "at_least": 1})").field == "family");
    CHECK(check_error(compare, R"({"check": "arc_length", "family": "hermite", "at_least": 1})").field == "family");
    // The natural cubic interpolates: it passes through every point.
    CHECK(check_on(compare, R"({"check": "passes_through", "family": "natural", "target": [3, 1], "tolerance": 1e-9})").pass);
    CHECK(check_on(compare, R"({"check": "continuity", "family": "natural", "joint": "all", "at_least": "C2"})").pass);
}

TEST_CASE("measures: unknown kinds and fields are refused") {
    const auto scene = scene_of(kCubic);
    CHECK_FALSE(exercise::run_measure(json(R"({"measure": "curvature", "u": 0})"), scene).ok());
    CHECK(exercise::run_measure(json(R"({"measure": "point", "u": 0, "component": "w"})"), scene).failure().field == "component");
    CHECK(exercise::run_measure(json(R"({"measure": "point", "u": 0.5, "component": "y"})"), scene).value() ==
          doctest::Approx(1.125));
}

TEST_CASE("the docs' tables list exactly the kinds the core knows") {
    const auto& kinds = exercise::check_kinds();
    CHECK(table_names("### The kinds of check") == std::set<std::string>(kinds.begin(), kinds.end()));
    const auto& measures = exercise::measure_kinds();
    CHECK(table_names("| measure |") == std::set<std::string>(measures.begin(), measures.end()));
}

TEST_CASE("default labels say the check in words") {
    CHECK(exercise::default_label(json(R"({"check": "continuity", "joint": 1, "at_least": "G1"})")) == "Joint 1 is at least G1");
    CHECK(exercise::default_label(json(R"({"check": "tangent", "u": 0, "equals": ["= tx", "= ty"], "tolerance": 0.1})")) ==
          "The tangent at u = 0 is (tx, ty)");
    for (const auto& kind : exercise::check_kinds())
        CHECK_FALSE(exercise::default_label(json(R"({"check": ")" + kind + "\"}")).empty());
}

TEST_CASE("every kind on every demo, with fields missing or of the wrong type, gives a result or an error") {
    const char* scenes[] = {
        R"({"version": 1, "demo": "bezier", "spline": true, "points": [[0, 0], [1, 1], [2, 1], [3, 0], [4, 1], [5, 1], [6, 0]]})",
        R"({"version": 1, "demo": "bspline", "points": [[0, 0], [1, 2], [2, -1], [3, 2]], "closed": true})",
        R"({"version": 1, "demo": "subdivision", "points": [[0, 0], [1, 2], [2, -1]]})",
        R"({"version": 1, "demo": "compare", "points": [[0, 0], [1, 2], [2, -1]]})",
        R"({"version": 1, "demo": "animation", "points": [[0, 0], [1, 2]]})",
        R"({"version": 1, "demo": "camera-path", "points": [[0, 0, 0], [1, 2, 0]]})",
        R"({"version": 1, "demo": "inverse-kinematics", "links": [{"length": 1}, {"length": 1}]})",
        R"({"version": 1, "demo": "skinning", "lengths": [2, 2], "keys": [{"time": 0, "angles": [0, 90]}]})",
        R"({"version": 1, "demo": "blend-shapes", "neutral": [[0, 0]], "targets": [{"name": "a", "points": [[1, 1]], "keys": [[0, 1]]}]})",
        R"({"version": 1, "demo": "forward-differencing", "points": [[0, 0], [1, 1], [2, 1], [3, 0]]})",
        R"({"version": 1, "demo": "surface", "net": [[[0, 0, 0], [0, 1, 0], [0, 2, 0], [0, 3, 0]],
            [[1, 0, 0], [1, 1, 1], [1, 2, 1], [1, 3, 0]], [[2, 0, 0], [2, 1, 1], [2, 2, 1], [2, 3, 0]],
            [[3, 0, 0], [3, 1, 0], [3, 2, 0], [3, 3, 0]]]})",
    };
    const char* extras[] = {
        "", R"(, "u": "half")", R"(, "joint": -1, "at_least": 2)", R"(, "target": [], "tolerance": -1)",
        R"(, "family": 3, "equals": [1])", R"(, "property": "uniform", "knot": null, "segment": 0)",
        R"(, "u": 0.5, "v": 0.5, "target": [0, 0, 0], "tolerance": 1, "time": 0, "share": 0.5, "at_most": 1)",
    };
    int results = 0, errors = 0;
    for (const char* text : scenes) {
        const auto scene = scene_of(text);
        for (const auto& kind : exercise::check_kinds())
            for (const char* extra : extras) {
                const auto r = exercise::run_check(json(R"({"check": ")" + kind + "\"" + extra + "}"), scene);
                CAPTURE(text);
                CAPTURE(kind);
                CAPTURE(extra);
                if (r.ok()) {
                    ++results;
                    CHECK_FALSE(r->feedback.empty());
                } else {
                    ++errors;
                    CHECK_FALSE(r.error().empty());
                }
            }
        for (const auto& kind : exercise::measure_kinds())
            for (const char* extra : extras) {
                const auto r = exercise::run_measure(json(R"({"measure": ")" + kind + "\"" + extra + "}"), scene);
                CHECK((r.ok() || !r.error().empty()));
            }
    }
    CHECK(results > 0);
    CHECK(errors > results);
}
