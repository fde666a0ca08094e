// The limits of the state format: docs/state-format.md's table says what
// core/state/limits.hpp holds (names and values), and the readers accept a
// document at each bound and refuse it just past, naming the field and the
// bound.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "state/curve_scene.hpp"
#include "state/limits.hpp"
#include "state/scenes/animation.hpp"
#include "state/scenes/forward_differencing.hpp"
#include "state/scenes/surface.hpp"
#include "limits_table.hpp"

using namespace splinelab;
using namespace splinelab::state;
using splinelab::test::read_text;

namespace {

// The values of limits.hpp by name, as the compiler sees them.
const std::map<std::string, double>& limit_values() {
    static const std::map<std::string, double> values = {
        {"kMaxStateBytes", double(limits::kMaxStateBytes)},
        {"kMaxNestingDepth", limits::kMaxNestingDepth},
        {"kMaxCoordinate", limits::kMaxCoordinate},
        {"kMaxTangent", limits::kMaxTangent},
        {"kMaxParameter", limits::kMaxParameter},
        {"kMinParameterGap", limits::kMinParameterGap},
        {"kMinWeight", limits::kMinWeight},
        {"kMaxWeight", limits::kMaxWeight},
        {"kMaxPoints", double(limits::kMaxPoints)},
        {"kMaxLocalFileBytes", double(limits::kMaxLocalFileBytes)},
        {"kMaxLocalFilePoints", double(limits::kMaxLocalFilePoints)},
        {"kMaxPolynomialPoints", double(limits::kMaxPolynomialPoints)},
        {"kMinDegree", limits::kMinDegree},
        {"kMaxDegree", limits::kMaxDegree},
        {"kMaxSubdivisionLevels", limits::kMaxSubdivisionLevels},
        {"kMaxFourPointTension", limits::kMaxFourPointTension},
        {"kMaxCardinalTension", limits::kMaxCardinalTension},
        {"kMaxAlpha", limits::kMaxAlpha},
        {"kMinDuration", limits::kMinDuration},
        {"kMaxDuration", limits::kMaxDuration},
        {"kMinKeyTimeGap", limits::kMinKeyTimeGap},
        {"kMaxSurfaceCoordinate", limits::kMaxSurfaceCoordinate},
        {"kMaxCameraYaw", limits::kMaxCameraYaw},
        {"kMaxCameraPitch", limits::kMaxCameraPitch},
        {"kMinCameraDistance", limits::kMinCameraDistance},
        {"kMaxCameraDistance", limits::kMaxCameraDistance},
        {"kMinIsoLines", limits::kMinIsoLines},
        {"kMaxIsoLines", limits::kMaxIsoLines},
        {"kMaxRungeSamples", double(limits::kMaxRungeSamples)},
        {"kMaxBezierStep", limits::kMaxBezierStep},
        {"kMaxForwardSteps", limits::kMaxForwardSteps},
        {"kMaxCompareLagrangePoints", double(limits::kMaxCompareLagrangePoints)},
        {"kMaxCompareBezierPoints", double(limits::kMaxCompareBezierPoints)},
        {"kMaxMeasuredPoints", double(limits::kMaxMeasuredPoints)},
        {"kMaxAnimationKeys", double(limits::kMaxAnimationKeys)},
        {"kMaxJointAngle", limits::kMaxJointAngle},
        {"kMinChainLinks", double(limits::kMinChainLinks)},
        {"kMaxChainLinks", double(limits::kMaxChainLinks)},
        {"kMinLinkLength", limits::kMinLinkLength},
        {"kMaxLinkLength", limits::kMaxLinkLength},
        {"kMaxIkIterations", limits::kMaxIkIterations},
        {"kMaxIkDamping", limits::kMaxIkDamping},
        {"kMaxBlendTargets", double(limits::kMaxBlendTargets)},
        {"kMaxShapePoints", double(limits::kMaxShapePoints)},
        {"kMaxShapeStrokes", double(limits::kMaxShapeStrokes)},
        {"kMinBlendWeight", limits::kMinBlendWeight},
        {"kMaxBlendWeight", limits::kMaxBlendWeight},
        {"kMinSkinBones", double(limits::kMinSkinBones)},
        {"kMaxSkinBones", double(limits::kMaxSkinBones)},
        {"kMinSkinRows", limits::kMinSkinRows},
        {"kMaxSkinRows", limits::kMaxSkinRows},
        {"kMaxSkinFalloff", limits::kMaxSkinFalloff},
        {"kMaxCameraKeys", double(limits::kMaxCameraKeys)},
        {"kMaxAngleDegrees", limits::kMaxAngleDegrees}};
    return values;
}

std::string parse_error(const std::string& text, const limits::ReadLimits& source = limits::kSharedDocument) {
    auto doc = parse_scene_document(text, source);
    if (!doc) return doc.error();
    if (!is_curve_demo(doc->demo)) return "";
    auto scene = parse_curve_scene<glm::dvec2>(doc.value());
    return scene ? std::string() : scene.error();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// n points on a zigzag of amplitude a, as JSON.
std::string zigzag(std::size_t n, double a) {
    std::string s = "[";
    for (std::size_t i = 0; i < n; ++i) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%s[%.17g, %.17g]", i ? ", " : "", i % 2 ? a : -a, i % 3 ? -a : a);
        s += buf;
    }
    return s + "]";
}

}  // namespace

TEST_CASE("docs/state-format.md's limits table lists exactly the constants of limits.hpp, with their values") {
    const std::string doc = read_text(SPLINELAB_STATE_FORMAT_DOC);
    const std::string header = read_text(SPLINELAB_LIMITS_HEADER);
    test::check_limits_table(doc, header, limit_values());
}

TEST_CASE("coordinates, tangents, parameters and knots: accepted at the bound, refused past it") {
    const std::string p = R"("points": [[-1000000, 1000000], [1000000, -1000000], [0, 1000000]])";
    CHECK(parse_error(R"({"version": 1, "demo": "catmull-rom", )" + p + "}") == "");
    CHECK(contains(parse_error(R"({"version": 1, "demo": "catmull-rom", "points": [[0, 0], [1, 1000000.5]]})"),
                   "\"points\"[1][1] is 1e+06, outside the limit of 1e+06 in absolute value"));

    const std::string hermite = R"({"version": 1, "demo": "hermite", )" + p + R"(, "params": [-1000000, 0, 1000000], )";
    CHECK(parse_error(hermite + R"("tangents": [[1e6, -1e6], [0, 0], [-1e6, 1e6]]})") == "");
    CHECK(contains(parse_error(hermite + R"("tangents": [[1e6, -1e6], [0, -2e6], [-1e6, 1e6]]})"),
                   "\"tangents\"[1][1] is -2e+06, outside the limit of 1e+06"));
    CHECK(contains(parse_error(R"({"version": 1, "demo": "hermite", )" + p +
                               R"(, "params": [0, 1, 1000001], "tangents": [[0, 0], [0, 0], [0, 0]]})"),
                   "\"params\"[2] is 1e+06, outside the limits -1e+06 to 1e+06"));
    CHECK(contains(parse_error(R"({"version": 1, "demo": "natural-cubic", "points": [[0, 0], [1, 1]],
                                   "boundary": "clamped", "end_tangents": [[0, 0], [3e6, 0]]})"),
                   "\"end_tangents\"[1][0] is 3e+06"));

    const std::string knots = R"({"version": 1, "demo": "bspline", "degree": 1, "points": [[0, 0], [1, 1], [2, 0]], "knots": )";
    CHECK(parse_error(knots + "[-1e6, -1e6, 0.5, 1e6, 1e6]}") == "");
    CHECK(parse_error(knots + "[0, 0, 1e-9, 1, 1]}") == "");
    CHECK(contains(parse_error(knots + "[0, 0, 1e-12, 1, 1]}"),
                   "\"knots\"[1] and \"knots\"[2] are 1e-12 apart, closer than the limit of 1e-09"));
    CHECK(contains(parse_error(knots + "[0, 0, 0.5, 1, 1.5e6]}"), "\"knots\"[4] is 1.5e+06"));
    CHECK(contains(parse_error(R"({"version": 1, "demo": "lagrange", "points": [[0, 0], [1, 1], [2, 0]],
                                   "params": [1, 0, 1.0000000000001]})"),
                   "\"params\"[0] and \"params\"[2] are"));
    CHECK(contains(parse_error(R"({"version": 1, "demo": "bezier", "points": [[0, 0]], "t": 2e6})"),
                   "\"t\" must be a number from -1e+06 to 1e+06"));
}

TEST_CASE("weights, degree, levels, tension and alpha: accepted at the bound, refused past it") {
    const std::string nurbs = R"({"version": 1, "demo": "nurbs", "points": [[0, 0], [1, 1], [2, 0]], "weights": )";
    CHECK(parse_error(nurbs + "[1e-6, 1e6, 1]}") == "");
    CHECK(contains(parse_error(nurbs + "[1e-7, 1, 1]}"), "\"weights\"[0] is 1e-07, outside the limits 1e-06 to 1e+06"));
    CHECK(contains(parse_error(nurbs + "[1, 1, 1.1e6]}"), "\"weights\"[2] is 1.1e+06"));

    const std::string bspline = R"({"version": 1, "demo": "bspline", "points": )" + zigzag(9, 1) + R"(, "degree": )";
    CHECK(parse_error(bspline + "7}") == "");
    CHECK(contains(parse_error(bspline + "8}"), "\"degree\" must be a whole number from 1 to 7, got 8"));
    CHECK(contains(parse_error(bspline + "0}"), "\"degree\" must be a whole number from 1 to 7, got 0"));

    const std::string sub = R"({"version": 1, "demo": "subdivision", "points": [[0, 0], [1, 0], [0, 1]], )";
    CHECK(parse_error(sub + R"("levels": 8})") == "");
    CHECK(contains(parse_error(sub + R"("levels": 9})"), "\"levels\" must be a whole number from 0 to 8"));
    CHECK(parse_error(sub + R"("scheme": "four-point", "tension": 0.154})") == "");
    CHECK(contains(parse_error(sub + R"("scheme": "four-point", "tension": 0.16})"), "\"tension\" must be a number from 0 to"));

    const std::string cr = R"({"version": 1, "demo": "catmull-rom", "points": [[0, 0], [1, 1], [2, 0]], )";
    CHECK(parse_error(cr + R"("tension": -4, "alpha": 1})") == "");
    CHECK(contains(parse_error(cr + R"("tension": 4.5})"), "\"tension\" must be a number from -4 to 4"));
    CHECK(contains(parse_error(cr + R"("alpha": 1.5})"), "\"alpha\" must be a number from 0 to 1"));
}

TEST_CASE("counts: kMaxPoints for the piecewise families, kMaxPolynomialPoints for one polynomial") {
    const std::string at = zigzag(limits::kMaxPoints, 1), past = zigzag(limits::kMaxPoints + 1, 1);
    CHECK(parse_error(R"({"version": 1, "demo": "catmull-rom", "points": )" + at + "}") == "");
    CHECK(contains(parse_error(R"({"version": 1, "demo": "catmull-rom", "points": )" + past + "}"),
                   "\"points\" has 100001 entries, more than the limit of 100000"));

    const std::string poly = zigzag(limits::kMaxPolynomialPoints, 1), poly_past = zigzag(limits::kMaxPolynomialPoints + 1, 1);
    CHECK(parse_error(R"({"version": 1, "demo": "bezier", "points": )" + poly + "}") == "");
    CHECK(contains(parse_error(R"({"version": 1, "demo": "bezier", "points": )" + poly_past + "}"),
                   "\"points\" has 101 entries, more than the limit of 100"));
    CHECK(contains(parse_error(R"({"version": 1, "demo": "lagrange", "points": )" + poly_past + "}"),
                   "more than the limit of 100"));
    // A spline path is piecewise: its points count against kMaxPoints.
    CHECK(parse_error(R"({"version": 1, "demo": "bezier", "spline": true, "points": )" + zigzag(3001, 1) + "}") == "");
}

// The CLI reads a file the user named: kMaxLocalFilePoints instead of
// kMaxPoints, for the points and for every vector that follows them.
TEST_CASE("counts: a local file may hold kMaxLocalFilePoints, a link or a message kMaxPoints") {
    const std::string past = zigzag(limits::kMaxPoints + 1, 1);
    CHECK(contains(parse_error(R"({"version": 1, "demo": "bspline", "points": )" + past + "}"),
                   "\"points\" has 100001 entries, more than the limit of 100000"));
    CHECK(parse_error(R"({"version": 1, "demo": "bspline", "points": )" + past + "}", limits::kLocalFile) == "");

    // The dependent vectors follow the source's limit too, and still must match the points.
    std::string knots = "[", weights = "[", tangents = "[";
    for (std::size_t i = 0; i < limits::kMaxPoints + 5; ++i) {  // n + p + 1 knots for degree 3
        knots += (i ? ", " : "") + std::to_string(i);
        if (i < limits::kMaxPoints + 1) {
            weights += i ? ", 1" : "1";
            tangents += i ? ", [1, 0]" : "[1, 0]";
        }
    }
    knots += "]", weights += "]", tangents += "]";
    const std::string nurbs = R"({"version": 1, "demo": "nurbs", "degree": 3, "points": )" + past +
                              R"(, "knots": )" + knots + R"(, "weights": )" + weights + "}";
    // (Both documents are over 1 MiB: give the shared point limit local bytes.)
    const limits::ReadLimits shared_points{limits::kMaxLocalFileBytes, limits::kMaxPoints};
    CHECK(contains(parse_error(nurbs, shared_points), "\"points\" has 100001 entries"));
    CHECK(parse_error(nurbs, limits::kLocalFile) == "");
    const std::string hermite = R"({"version": 1, "demo": "hermite", "points": )" + past + R"(, "tangents": )" + tangents + "}";
    CHECK(contains(parse_error(hermite, shared_points), "\"points\" has 100001 entries"));
    CHECK(parse_error(hermite, limits::kLocalFile) == "");

    // One polynomial stays at kMaxPolynomialPoints whatever the source.
    CHECK(contains(parse_error(R"({"version": 1, "demo": "bezier", "points": )" + zigzag(101, 1) + "}", limits::kLocalFile),
                   "more than the limit of 100"));

    // Past the local limit: "[0, 1]" entries keep the text at about 16 MB.
    std::string many = "[";
    for (std::size_t i = 0; i <= limits::kMaxLocalFilePoints; ++i) many += i ? ", [0, 1]" : "[0, 1]";
    many += "]";
    CHECK(contains(parse_error(R"({"version": 1, "demo": "catmull-rom", "points": )" + many + "}", limits::kLocalFile),
                   "\"points\" has 2000001 entries, more than the limit of 2000000"));
    // A smaller source limit is honoured as given, and the byte limit first.
    CHECK(contains(parse_error(R"({"version": 1, "demo": "catmull-rom", "points": )" + zigzag(11, 1) + "}", {1 << 20, 10}),
                   "more than the limit of 10"));
    CHECK(contains(parse_error(R"({"version": 1, "demo": "catmull-rom", "points": )" + zigzag(11, 1) + "}", {100, 10}),
                   "state is too large"));
}

TEST_CASE("nesting deeper than kMaxNestingDepth is refused before any field is read") {
    const auto nested = [](int depth) {
        return R"({"version": 1, "demo": "bezier", "points": [[0, 0]], "overlays": )" + std::string(std::size_t(depth), '[') +
               std::string(std::size_t(depth), ']') + "}";
    };
    CHECK(contains(parse_error(nested(limits::kMaxNestingDepth - 1)), "\"overlays\" must be an object"));
    CHECK(contains(parse_error(nested(limits::kMaxNestingDepth + 1)), "more than the limit of 32"));
    // Half a megabyte of brackets: refused, with a short message.
    const std::string deep = parse_error(nested(200000));
    CHECK(contains(deep, "levels deep"));
    CHECK(deep.size() < 200);
}

TEST_CASE("messages quote a bad value briefly, never the whole of it") {
    const std::string big = R"({"version": 1, "demo": "catmull-rom", "points": [[0, 0], [1, 1]], "end": )" +
                            zigzag(5000, 1) + "}";
    const std::string e = parse_error(big);
    CHECK(contains(e, "\"end\" must be one of"));
    CHECK(contains(e, "an array of 5000"));
    CHECK(e.size() < 200);
    const std::string s = parse_error(R"({"version": 1, "demo": "catmull-rom", "points": [[0, 0], [1, 1]], "end": ")" +
                                      std::string(10000, 'x') + "\"}");
    CHECK(s.size() < 200);
}

// The families with a format of their own: the readers the app, the CLI's
// checks, links and messages share (core/state/scenes), at the documented
// bounds (the numbers below are the doc's, not read from limits.hpp).
TEST_CASE("animation, surface, forward differencing and Runge samples: accepted at the bound, refused past it") {
    const Json keys = Json::parse("[[0, 0], [1, 1], [2, 0]]");
    const auto duration = [&](double d) { return read_animation({{"points", keys}, {"duration", d}}); };
    CHECK(duration(0.5).ok());
    CHECK(duration(60).ok());
    CHECK(duration(0.49).code() == ErrorCode::out_of_range);
    CHECK(contains(duration(60.5).error(), "\"duration\" must be a number from 0.5 to 60"));

    Json net = Json::array();
    for (int i = 0; i < 4; ++i) net.push_back(Json::parse("[[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]"));
    const auto surface = [&](const Json& extra) {
        Json fields = {{"net", net}};
        fields.update(extra);
        return state::surface::read_surface(fields, OrbitCamera{});
    };
    CHECK(surface(Json::object()).ok());
    net[1][2] = {100, -100, 100};
    CHECK(surface(Json::object()).ok());
    net[1][2] = {0, 0, 100.5};
    CHECK(contains(surface(Json::object()).error(), "\"net\"[1][2] must have coordinates from -100 to 100"));
    net[1][2] = {0, 0, 0};
    const auto camera = [&](const char* field, double v) { return surface({{"camera", {{field, v}}}}); };
    CHECK(camera("yaw", -180).ok());
    CHECK(camera("yaw", 180.5).code() == ErrorCode::out_of_range);
    CHECK(camera("pitch", 85).ok());
    CHECK(camera("pitch", -85.5).code() == ErrorCode::out_of_range);
    CHECK(camera("distance", 1).ok());
    CHECK(camera("distance", 100).ok());
    CHECK(camera("distance", 0.99).code() == ErrorCode::out_of_range);
    CHECK(surface({{"camera", {{"target", {100, 0, -100}}}}}).ok());
    CHECK(contains(surface({{"camera", {{"target", {101, 0, 0}}}}}).error(), "from -100 to 100"));
    CHECK(surface({{"lines", 2}}).ok());
    CHECK(surface({{"lines", 24}}).ok());
    CHECK(contains(surface({{"lines", 25}}).error(), "\"lines\" must be a whole number from 2 to 24"));

    const Json cubic = Json::parse("[[0, 0], [1, 2], [2, 2], [3, 0]]");
    const auto steps = [&](int n) { return read_forward_differencing({{"points", cubic}, {"steps", n}}); };
    CHECK(steps(1).ok());
    CHECK(steps(10000).ok());
    CHECK(contains(steps(10001).error(), "\"steps\" must be a whole number from 1 to 10000"));
    CHECK(steps(0).code() == ErrorCode::out_of_range);

    const auto runge = [](std::size_t n) {
        LagrangeScene<glm::dvec2> scene;
        scene.points.assign(n, glm::dvec2(0.0));
        return read_runge({{"runge", true}}, scene);
    };
    CHECK(runge(2).ok());
    CHECK(runge(31).ok());
    CHECK(runge(1).code() == ErrorCode::out_of_range);
    CHECK(contains(runge(32).error(), "\"runge\": true needs 2 to 31 \"points\""));
}
