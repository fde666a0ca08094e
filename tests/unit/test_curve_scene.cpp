// The state format of the curve demos: every demo's scene survives
// fields -> document -> parse unchanged (2D and 3D), every error names its
// field, and build_curve's piecewise view agrees with the family's own
// evaluator. No file IO: runs natively and under node alike.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <variant>

#include "math/bspline.hpp"
#include "math/nurbs.hpp"
#include "math/subdivision.hpp"
#include "state/curve_scene.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using namespace splinelab::state;
using splinelab::test::distance;
using splinelab::test::random_points;

namespace {

template <class P>
Result<CurveScene<P>> parse_text(const std::string& text) {
    auto doc = parse_scene_document(text);
    if (!doc) return make_error(doc.error());
    return parse_curve_scene<P>(doc.value());
}

// The error of parsing text as a 2D scene ("" if it parsed).
std::string parse_error(const std::string& text) {
    auto scene = parse_text<glm::dvec2>(text);
    return scene ? std::string() : scene.error();
}

// The error of building the curve (or refining, for subdivision).
std::string build_error(const std::string& text) {
    auto scene = parse_text<glm::dvec2>(text);
    if (!scene) return "parse: " + scene.error();
    auto curve = build_curve(scene.value());
    return curve ? std::string() : curve.error();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// ---- structural equality of scenes, field by field
template <class P>
bool same(const BezierScene<P>& a, const BezierScene<P>& b) {
    return a.points == b.points && a.spline == b.spline && a.joints == b.joints && a.closed == b.closed;
}
template <class P>
bool same(const LagrangeScene<P>& a, const LagrangeScene<P>& b) {
    return a.points == b.points && a.nodes == b.nodes && a.params == b.params;
}
template <class P>
bool same(const HermiteScene<P>& a, const HermiteScene<P>& b) {
    return a.points == b.points && a.tangents == b.tangents && a.params == b.params;
}
template <class P>
bool same(const CardinalScene<P>& a, const CardinalScene<P>& b) {
    const auto &x = a.options, &y = b.options;
    return a.points == b.points && x.tension == y.tension && x.alpha == y.alpha && x.end_mode == y.end_mode &&
           x.closed == y.closed && x.tangent_rule == y.tangent_rule;
}
template <class P>
bool same(const NaturalCubicScene<P>& a, const NaturalCubicScene<P>& b) {
    const bool tangents = a.ends.condition != EndCondition::Clamped ||
                          (a.ends.start_tangent == b.ends.start_tangent && a.ends.end_tangent == b.ends.end_tangent);
    return a.points == b.points && a.ends.condition == b.ends.condition && tangents &&
           a.parameterization == b.parameterization && a.params == b.params;
}
template <class P>
bool same(const BSplineScene<P>& a, const BSplineScene<P>& b) {
    return a.points == b.points && a.degree == b.degree && a.knot_mode == b.knot_mode && a.knots == b.knots &&
           a.closed == b.closed && a.weights == b.weights && a.rational == b.rational;
}
template <class P>
bool same(const SubdivisionScene<P>& a, const SubdivisionScene<P>& b) {
    return a.points == b.points && a.rule.scheme == b.rule.scheme && a.rule.degree == b.rule.degree &&
           a.rule.tension == b.rule.tension && a.levels == b.levels && a.closed == b.closed;
}
template <class P>
bool same(const CurveScene<P>& a, const CurveScene<P>& b) {
    if (a.index() != b.index()) return false;
    return std::visit(
        [&](const auto& sa) {
            using S = std::decay_t<decltype(sa)>;
            return same(sa, std::get<S>(b));
        },
        a);
}

// One scene per demo id, with non-default values wherever the format allows.
template <class P>
std::vector<std::pair<std::string, CurveScene<P>>> sample_scenes() {
    const auto pts = random_points<P>(7, 11);
    std::vector<std::pair<std::string, CurveScene<P>>> out;
    out.push_back({"bezier", BezierScene<P>{random_points<P>(5, 1), false, {}, false}});
    out.push_back({"bezier", BezierScene<P>{random_points<P>(7, 2), true,
                                            {JointType::Corner, JointType::Smooth, JointType::Aligned}, false}});
    out.push_back({"bezier", BezierScene<P>{random_points<P>(6, 3), true, {JointType::Aligned, JointType::Smooth}, true}});
    out.push_back({"lagrange", LagrangeScene<P>{pts, NodeSpacing::Chebyshev, {}}});
    out.push_back({"lagrange", LagrangeScene<P>{random_points<P>(3, 4), NodeSpacing::Equispaced, {0.0, 0.3, 2.5}}});
    out.push_back({"hermite", HermiteScene<P>{random_points<P>(3, 5), random_points<P>(3, 6), {}}});
    out.push_back({"hermite", HermiteScene<P>{random_points<P>(3, 7), random_points<P>(3, 8), {1.0, 1.5, 4.0}}});
    out.push_back({"catmull-rom", CardinalScene<P>{pts, {0.25, 0.5, EndMode::TangentGuides, false, TangentRule::BarryGoldman}}});
    out.push_back({"catmull-rom", CardinalScene<P>{pts, {0.75, 1.0, EndMode::Duplicate, true, TangentRule::ChordDifference}}});
    {
        NaturalCubicScene<P> s;
        s.points = pts;
        s.ends = {EndCondition::Clamped, P(1.0), P(-2.0)};
        s.parameterization = Parameterization::ChordLength;
        out.push_back({"natural-cubic", s});
        s.ends = {EndCondition::NotAKnot, P(0.0), P(0.0)};
        s.parameterization = Parameterization::Uniform;
        s.params = {0, 1, 2.5, 3, 4, 6, 7.25};
        out.push_back({"natural-cubic", s});
        s.ends = {EndCondition::Closed, P(0.0), P(0.0)};
        s.params = {};
        s.parameterization = Parameterization::ChordLength;
        out.push_back({"natural-cubic-closed", s});
    }
    out.push_back({"bspline", BSplineScene<P>{pts, 4, KnotMode::Uniform, {}, false, {}, false}});
    out.push_back({"bspline", BSplineScene<P>{pts, 3, KnotMode::Custom, {0, 0, 0, 0, 1, 1, 2, 3, 3, 3, 3}, false, {}, false}});
    out.push_back({"bspline", BSplineScene<P>{pts, 2, KnotMode::OpenUniform, {}, true, {}, false}});
    out.push_back({"nurbs", BSplineScene<P>{pts, 3, KnotMode::OpenUniform, {}, false, {1, 2, 0.5, 1, 3, 1, 0.25}, true}});
    out.push_back({"subdivision", SubdivisionScene<P>{pts, SubdivisionRule::chaikin(), 4, false}});
    out.push_back({"subdivision", SubdivisionScene<P>{pts, SubdivisionRule::four_point(0.1), 2, true}});
    out.push_back({"subdivision", SubdivisionScene<P>{pts, SubdivisionRule::lane_riesenfeld(5), 3, true}});
    out.push_back({"subdivision", SubdivisionScene<P>{pts, SubdivisionRule::cubic_bspline(), 0, false}});
    return out;
}

std::string doc(const std::string& demo, const std::string& fields) {
    return R"({"version": 1, "demo": ")" + demo + "\"" + (fields.empty() ? "" : ", " + fields) + "}";
}

const std::string kSquare = R"("points": [[0, 0], [1, 0], [1, 1], [0, 1]])";

std::string doc_text_with_runge() { return doc("lagrange", kSquare + R"(, "runge": true)"); }

}  // namespace

// [SECTION] round trip

TEST_CASE_TEMPLATE("parse(fields(scene)) reproduces the scene for every curve demo", P, glm::dvec2, glm::dvec3) {
    std::vector<std::string> seen;
    for (const auto& entry : sample_scenes<P>()) {
        const std::string& id = entry.first;
        const CurveScene<P>& scene = entry.second;
        CAPTURE(id);
        const Json document = make_scene_document(id, curve_scene_fields<P>(scene));
        // Through text, as a file or URL carries it.
        auto parsed = parse_text<P>(document.dump());
        REQUIRE_MESSAGE(parsed.ok(), parsed.error());
        CHECK(same(parsed.value(), scene));
        CHECK(curve_scene_fields<P>(parsed.value()) == curve_scene_fields<P>(scene));
        CHECK(point_dimension(document) == P::length());
        seen.push_back(id);
    }
    for (const char* id : {"bezier", "lagrange", "hermite", "catmull-rom", "natural-cubic", "natural-cubic-closed",
                           "bspline", "nurbs", "subdivision"}) {
        CAPTURE(id);
        CHECK(is_curve_demo(id));
        CHECK(std::find(seen.begin(), seen.end(), id) != seen.end());
    }
}

TEST_CASE("defaults: a document with points only") {
    auto s = parse_text<glm::dvec2>(doc("bspline", kSquare));
    REQUIRE(s.ok());
    const auto& b = std::get<BSplineScene<glm::dvec2>>(s.value());
    CHECK(b.degree == 3);
    CHECK(b.knot_mode == KnotMode::OpenUniform);
    CHECK_FALSE(b.rational);
    auto n = parse_text<glm::dvec2>(doc("nurbs", kSquare));
    REQUIRE(n.ok());
    const auto& nb = std::get<BSplineScene<glm::dvec2>>(n.value());
    CHECK(nb.degree == 2);
    CHECK(nb.weights == std::vector<double>(4, 1.0));
    auto c = parse_text<glm::dvec2>(doc("natural-cubic-closed", kSquare));
    REQUIRE(c.ok());
    CHECK(std::get<NaturalCubicScene<glm::dvec2>>(c.value()).ends.condition == EndCondition::Closed);
    auto sub = parse_text<glm::dvec2>(doc("subdivision", kSquare));
    REQUIRE(sub.ok());
    CHECK(std::get<SubdivisionScene<glm::dvec2>>(sub.value()).closed);
    // Common fields are accepted by every curve demo.
    CHECK(parse_error(doc("lagrange", kSquare + R"(, "overlays": {"point": true}, "t": 0.25)")).empty());
}

TEST_CASE("presentation fields are accepted only by their demo") {
    CHECK(presentation_fields("lagrange") == std::vector<std::string>{"runge"});
    CHECK(presentation_fields("bspline") == std::vector<std::string>{"bezier_step"});
    CHECK(presentation_fields("nurbs") == std::vector<std::string>{"reference"});
    CHECK(presentation_fields("bezier").empty());
    auto parsed = parse_scene_document(doc_text_with_runge());
    REQUIRE(parsed.ok());
    CHECK(parse_curve_scene<glm::dvec2>(parsed.value()).ok());
    // The same field on another demo is a typo, and says so.
    auto elsewhere = parse_scene_document(doc("hermite", kSquare + R"(, "tangents": [[1,0],[1,0],[1,0],[1,0]], "runge": true)"));
    REQUIRE(elsewhere.ok());
    CHECK(contains(parse_curve_scene<glm::dvec2>(elsewhere.value()).error(), "unknown field \"runge\""));
}

// [SECTION] errors name the field

TEST_CASE("envelope errors") {
    CHECK(contains(parse_error("{\"version\": 1,"), "not valid JSON"));
    CHECK(contains(parse_error("[1, 2]"), "JSON object"));
    CHECK(contains(parse_error(R"({"demo": "bezier"})"), "\"version\""));
    CHECK(contains(parse_error(R"({"version": "1", "demo": "bezier"})"), "\"version\""));
    CHECK(contains(parse_error(R"({"version": 2, "demo": "bezier"})"), "unsupported state version 2"));
    CHECK(contains(parse_error(R"({"version": 1})"), "\"demo\""));
    CHECK(contains(parse_error(doc("compare", kSquare)), "\"compare\""));
    CHECK(contains(parse_error(doc("no-such-demo", kSquare)), "\"no-such-demo\""));
    const std::string huge = doc("bezier", R"("points": [[0, 0], [1, 1]], "pad": ")" +
                                                std::string(kMaxStateBytes, ' ') + "\"");
    CHECK(contains(parse_error(huge), "too large"));
}

TEST_CASE("field errors name the field") {
    // Unknown field: a typo is reported, not ignored.
    CHECK(contains(parse_error(doc("catmull-rom", kSquare + R"(, "tensoin": 0.3)")), "unknown field \"tensoin\""));
    // A field of another demo is unknown here.
    CHECK(contains(parse_error(doc("bspline", kSquare + R"(, "weights": [1, 1, 1, 1])")), "\"weights\""));
    // Wrong types.
    CHECK(contains(parse_error(doc("catmull-rom", kSquare + R"(, "closed": "yes")")), "\"closed\" must be true or false"));
    CHECK(contains(parse_error(doc("catmull-rom", kSquare + R"(, "tension": "high")")), "\"tension\" must be a number"));
    CHECK(contains(parse_error(doc("bspline", kSquare + R"(, "degree": 2.5)")), "\"degree\" must be a whole number"));
    CHECK(contains(parse_error(doc("bspline", kSquare + R"(, "degree": 9)")), "from 1 to 7, got 9"));
    CHECK(contains(parse_error(doc("lagrange", kSquare + R"(, "params": [0, "a"])")), "\"params\"[1]"));
    CHECK(contains(parse_error(doc("bezier", R"("points": {"x": 1})")), "\"points\" must be an array"));
    CHECK(contains(parse_error(doc("bezier", R"("points": [[0, 0], [1]])")), "\"points\"[1]"));
    CHECK(contains(parse_error(doc("bezier", kSquare + R"(, "overlays": [true])")), "\"overlays\""));
    CHECK(contains(parse_error(doc("bezier", kSquare + R"(, "t": "half")")), "\"t\""));
    // Choices: the error lists every allowed value.
    const std::string end = parse_error(doc("catmull-rom", kSquare + R"(, "end": "mirror")"));
    CHECK(contains(end, "\"end\" must be one of \"tangent-guides\", \"duplicate\", \"reflect\", got \"mirror\""));
    CHECK(contains(parse_error(doc("lagrange", kSquare + R"(, "nodes": 3)")), "\"nodes\" must be one of \"equispaced\""));
    CHECK(contains(parse_error(doc("bspline", kSquare + R"(, "knots": "open")")), "\"uniform\", \"open-uniform\""));
    CHECK(contains(parse_error(doc("subdivision", kSquare + R"(, "scheme": "loop")")), "\"chaikin\""));
    CHECK(contains(parse_error(doc("natural-cubic", kSquare + R"(, "boundary": "free")")), "\"not-a-knot\""));
    CHECK(contains(parse_error(doc("bezier", R"("spline": true, "joints": ["smooth", "round"], )" + kSquare)),
                   "\"joints[1]\" must be one of \"corner\", \"aligned\", \"smooth\""));
    // Missing and inconsistent fields.
    CHECK(contains(parse_error(doc("bezier", "")), "missing field \"points\""));
    CHECK(contains(parse_error(doc("hermite", kSquare)), "missing field \"tangents\""));
    CHECK(contains(parse_error(doc("hermite", kSquare + R"(, "tangents": [[1, 0]])")),
                   "\"tangents\" must have one entry per point (4), got 1"));
    CHECK(contains(parse_error(doc("nurbs", kSquare + R"(, "weights": [1, 1, 1])")),
                   "\"weights\" must have one entry per point (4), got 3"));
    CHECK(contains(parse_error(doc("nurbs", kSquare + R"(, "weights": [1, 0, 1, 1])")), "\"weights\"[1] is 0, outside the limits 1e-06 to 1e+06"));
    CHECK(contains(parse_error(doc("natural-cubic", kSquare + R"(, "boundary": "clamped")")), "\"end_tangents\""));
    CHECK(contains(parse_error(doc("natural-cubic", kSquare + R"(, "boundary": "clamped", "end_tangents": [[1, 0]])")),
                   "\"end_tangents\" must hold two vectors"));
    // 3D points read as 2D (the dimension is chosen from the first point).
    CHECK(contains(parse_error(doc("bezier", R"("points": [[0, 0, 0], [1, 0, 2]])")),
                   "\"points\"[0] must be a pair of numbers [x, y]"));
    auto mixed = parse_text<glm::dvec3>(doc("bezier", R"("points": [[0, 0, 0], [1, 0]])"));
    REQUIRE_FALSE(mixed.ok());
    CHECK(contains(mixed.error(), "\"points\"[1] must be three numbers [x, y, z]"));
}

TEST_CASE("errors found when building the curve name the problem") {
    CHECK(contains(build_error(doc("bezier", R"("points": [[0, 0], [1, 1], [2, 0]], "spline": true)")), "3k+1 points"));
    CHECK(contains(build_error(doc("lagrange", kSquare + R"(, "params": [0, 1])")),
                   "\"params\" must have one entry per point (4), got 2"));
    CHECK_FALSE(build_error(doc("bspline", R"("points": [[0, 0], [1, 1]], "degree": 3)")).empty());
    CHECK_FALSE(build_error(doc("bspline", kSquare + R"(, "knots": [0, 1, 2])")).empty());
    CHECK_FALSE(build_error(doc("natural-cubic", R"("points": [[0, 0]])")).empty());
    CHECK_FALSE(build_error(doc("catmull-rom", R"("points": [[0, 0], [1, 1], [2, 0]], "end": "tangent-guides")")).empty());
    CHECK(build_error(doc("nurbs", kSquare + R"(, "closed": true)")).find("\"closed\" NURBS curves are not available") != std::string::npos);
    auto nurbs3 = parse_text<glm::dvec3>(doc("nurbs", R"("points": [[0, 0, 0], [1, 0, 1], [1, 1, 0]])"));
    REQUIRE(nurbs3.ok());
    CHECK(contains(build_curve(nurbs3.value()).error(), "2D"));
}

// [SECTION] build_curve against each family's own evaluator

namespace {

std::vector<double> spread(double a, double b, int n) {
    std::vector<double> u;
    for (int i = 0; i < n; ++i) u.push_back(a + (b - a) * double(i) / double(n - 1));
    return u;
}

template <class P, class Reference>
void check_against(const CurveScene<P>& scene, double a, double b, Reference reference, double tolerance = 1e-12) {
    auto curve = build_curve(scene);
    REQUIRE_MESSAGE(curve.ok(), curve.error());
    CHECK(curve->begin() == doctest::Approx(a).epsilon(1e-15));
    CHECK(curve->end() == doctest::Approx(b).epsilon(1e-15));
    for (double u : spread(a, b, 257)) {
        CAPTURE(u);
        CHECK(distance(curve->position(u), reference(u)) < tolerance);
    }
}

}  // namespace

TEST_CASE_TEMPLATE("build_curve agrees with direct evaluation of each family", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(7, 21);

    SUBCASE("bezier curve: de Casteljau") {
        const auto bez = BezierCurve<P>::from_points(pts).value();
        check_against<P>(BezierScene<P>{pts, false, {}, false}, 0, 1, [&](double t) { return bez.evaluate(t); });
    }
    SUBCASE("bezier spline") {
        const std::vector<JointType> joints{JointType::Corner, JointType::Smooth, JointType::Aligned};
        const BezierScene<P> scene{pts, true, joints, false};
        std::vector<Anchor<P>> anchors{{pts[0], pts[0], pts[1], joints[0]},
                                       {pts[3], pts[2], pts[4], joints[1]},
                                       {pts[6], pts[5], pts[6], joints[2]}};
        const auto spline = BezierSpline<P>::from_anchors(anchors).value();
        check_against<P>(scene, 0, 2, [&](double u) { return spline.evaluate(u); });
    }
    SUBCASE("lagrange: barycentric formula") {
        const auto lag = LagrangeCurve<P>::from_points(pts, NodeSpacing::Chebyshev).value();
        check_against<P>(LagrangeScene<P>{pts, NodeSpacing::Chebyshev, {}}, 0, 1, [&](double t) { return lag.evaluate(t); },
                         1e-10);
    }
    SUBCASE("hermite with explicit parameters") {
        const auto tangents = random_points<P>(7, 22);
        const std::vector<double> params{0, 0.5, 2, 2.25, 3, 5, 5.5};
        const auto h = HermiteSpline<P>::from_tangents(pts, tangents, params).value();
        check_against<P>(HermiteScene<P>{pts, tangents, params}, 0, 5.5, [&](double u) { return h.evaluate(u); });
    }
    SUBCASE("catmull-rom, centripetal, closed") {
        const CardinalOptions options{0.5, 0.5, EndMode::Reflect, true, TangentRule::BarryGoldman};
        const auto c = cardinal_spline(pts, options).value();
        check_against<P>(CardinalScene<P>{pts, options}, c.domain_start(), c.domain_end(),
                         [&](double u) { return c.evaluate(u); });
    }
    SUBCASE("natural cubic, chord length") {
        NaturalCubicScene<P> scene;
        scene.points = pts;
        scene.parameterization = Parameterization::ChordLength;
        const auto s = natural_cubic_spline(pts, Parameterization::ChordLength).value();
        check_against<P>(scene, 0, s.domain_end(), [&](double u) { return s.evaluate(u); });
    }
    SUBCASE("natural cubic closed") {
        NaturalCubicScene<P> scene;
        scene.points = pts;
        scene.ends.condition = EndCondition::Closed;
        const auto s = natural_cubic_spline(pts, Parameterization::Uniform, scene.ends).value();
        check_against<P>(scene, 0, 7, [&](double u) { return s.evaluate(u); });
    }
    SUBCASE("bspline open uniform: de Boor") {
        const auto b = BSpline<P>::open_uniform(pts, 3).value();
        check_against<P>(BSplineScene<P>{pts, 3, KnotMode::OpenUniform, {}, false, {}, false}, 0, 1,
                         [&](double u) { return b.evaluate(u); });
    }
    SUBCASE("bspline custom knots with a double knot") {
        const std::vector<double> knots{0, 0, 0, 0, 1, 1, 2, 3, 3, 3, 3};
        const auto b = BSpline<P>::from_knots(pts, 3, knots).value();
        check_against<P>(BSplineScene<P>{pts, 3, KnotMode::Custom, knots, false, {}, false}, 0, 3,
                         [&](double u) { return b.evaluate(u); });
    }
    SUBCASE("bspline closed") {
        const auto b = BSpline<P>::closed(pts, 3).value();
        check_against<P>(BSplineScene<P>{pts, 3, KnotMode::OpenUniform, {}, true, {}, false}, 0, 7,
                         [&](double u) { return b.evaluate(u); });
    }
    SUBCASE("subdivision: the refined polygon as a polyline") {
        const SubdivisionScene<P> scene{pts, SubdivisionRule::cubic_bspline(), 2, true};
        const auto refined = SubdivisionCurve<P>::create(pts, true, scene.rule).value().refined(2).value();
        auto curve = build_curve(CurveScene<P>{scene});
        REQUIRE(curve.ok());
        REQUIRE(curve->piece_count() == refined.size());
        for (std::size_t i = 0; i < refined.size(); ++i) CHECK(distance(curve->position(double(i)), refined[i]) < 1e-15);
        CHECK(distance(curve->position(curve->end()), refined[0]) < 1e-15);
    }
}

TEST_CASE("build_curve for nurbs agrees with homogeneous de Boor") {
    using P = glm::dvec2;
    const auto pts = random_points<P>(6, 31);
    const std::vector<double> weights{1, 0.5, 2, 1, 3, 0.75};
    const auto n = NurbsCurve<P>::open_uniform(pts, weights, 3).value();
    check_against<P>(BSplineScene<P>{pts, 3, KnotMode::OpenUniform, {}, false, weights, true}, 0, 1,
                     [&](double u) { return n.evaluate(u); });
    // The 9-point circle written as a scene.
    const auto circle = nurbs_circle_9_point(P(0.5, -1), 2.0).value();
    const BSplineScene<P> scene{circle.control(), 2, KnotMode::Custom, circle.knots().values(), false, circle.weights(),
                                true};
    check_against<P>(scene, 0, 1, [&](double u) { return circle.evaluate(u); });
    auto curve = build_curve(CurveScene<P>{scene});
    REQUIRE(curve.ok());
    for (double u : spread(0, 1, 101)) CHECK(distance(curve->position(u), P(0.5, -1)) == doctest::Approx(2.0));
}

TEST_CASE_TEMPLATE("scene_parameters, scene_points and scene_closed", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(4, 41);
    CHECK(scene_parameters<P>(BezierScene<P>{pts, false, {}, false}).value() == std::vector<double>{0, 1});
    CHECK(scene_parameters<P>(BezierScene<P>{pts, true, {}, false}).value() == std::vector<double>{0, 1});
    CHECK(scene_parameters<P>(BSplineScene<P>{pts, 2, KnotMode::OpenUniform, {}, false, {}, false}).value() ==
          std::vector<double>{0, 0, 0, 0.5, 1, 1, 1});
    CHECK(scene_parameters<P>(HermiteScene<P>{pts, pts, {}}).value() == std::vector<double>{0, 1, 2, 3});
    const CurveScene<P> cr = CardinalScene<P>{pts, {0.5, 0.0, EndMode::Reflect, true, TangentRule::ChordDifference}};
    CHECK(scene_parameters(cr).value() == std::vector<double>{0, 1, 2, 3, 4});
    CHECK(scene_closed(cr));
    CHECK(scene_points(cr) == pts);
    CHECK_FALSE(scene_closed<P>(BezierScene<P>{pts, false, {}, true}));
}
