#include "curve_scene.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "math/bspline.hpp"
#include "math/lagrange.hpp"
#include "math/nurbs.hpp"

namespace splinelab::state {
namespace {

// ---- the names used in documents for the math library's enums
const std::vector<std::pair<const char*, NodeSpacing>> kNodes = {
    {"equispaced", NodeSpacing::Equispaced}, {"chebyshev", NodeSpacing::Chebyshev},
    {"chord-length", NodeSpacing::ChordLength}};
const std::vector<std::pair<const char*, EndMode>> kEndModes = {
    {"tangent-guides", EndMode::TangentGuides}, {"duplicate", EndMode::Duplicate}, {"reflect", EndMode::Reflect}};
const std::vector<std::pair<const char*, TangentRule>> kTangentRules = {
    {"chord-difference", TangentRule::ChordDifference}, {"barry-goldman", TangentRule::BarryGoldman}};
const std::vector<std::pair<const char*, EndCondition>> kBoundaries = {
    {"natural", EndCondition::Natural}, {"clamped", EndCondition::Clamped}, {"closed", EndCondition::Closed},
    {"not-a-knot", EndCondition::NotAKnot}};
const std::vector<std::pair<const char*, Parameterization>> kParameterizations = {
    {"uniform", Parameterization::Uniform}, {"chord-length", Parameterization::ChordLength}};
const std::vector<std::pair<const char*, SubdivisionScheme>> kSchemes = {
    {"chaikin", SubdivisionScheme::chaikin}, {"cubic-bspline", SubdivisionScheme::cubic_bspline},
    {"four-point", SubdivisionScheme::four_point}, {"lane-riesenfeld", SubdivisionScheme::lane_riesenfeld}};
const std::vector<std::pair<const char*, JointType>> kJoints = {
    {"corner", JointType::Corner}, {"aligned", JointType::Aligned}, {"smooth", JointType::Smooth}};
const std::vector<std::pair<const char*, KnotMode>> kKnotModes = {
    {"uniform", KnotMode::Uniform}, {"open-uniform", KnotMode::OpenUniform}};

// Unwraps a Result inside a parser: on error, returns it from the caller.
#define SPLINELAB_TRY(var, expr)              \
    auto var##_result = (expr);               \
    if (!var##_result) return var##_result.failure(); \
    auto var = std::move(var##_result).value()

std::vector<std::string> with_common(std::vector<std::string> own, const std::vector<std::string>& extra) {
    own.insert(own.end(), kCommonFields.begin(), kCommonFields.end());
    own.insert(own.end(), extra.begin(), extra.end());
    return own;
}

// Neighbouring distinct values (in increasing order) at least
// kMinParameterGap apart; equal ones are left to the family's own checks
// (a repeated knot is a multiplicity, a repeated parameter an error).
std::optional<Error> check_gaps(const std::vector<double>& values, const char* field) {
    std::vector<std::size_t> order(values.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return values[i] < values[j]; });
    for (std::size_t k = 1; k < order.size(); ++k) {
        const double gap = values[order[k]] - values[order[k - 1]];
        if (gap > 0.0 && gap < limits::kMinParameterGap) {
            char buf[200];
            std::snprintf(buf, sizeof buf, "\"%s\"[%zu] and \"%s\"[%zu] are %g apart, closer than the limit of %g",
                          field, std::min(order[k], order[k - 1]), field, std::max(order[k], order[k - 1]), gap,
                          limits::kMinParameterGap);
            return make_error(buf);
        }
    }
    return std::nullopt;
}

// Parameters or knots: within +-kMaxParameter, distinct ones kMinParameterGap apart.
Result<std::vector<double>> read_parameters(const Json& doc, const char* field) {
    SPLINELAB_TRY(values, read_numbers(doc, field, -limits::kMaxParameter, limits::kMaxParameter));
    if (auto e = check_gaps(values, field)) return *e;
    return values;
}

Result<std::vector<double>> optional_parameters(const Json& doc, const char* field) {
    if (!doc.contains(field)) return std::vector<double>{};
    return read_parameters(doc, field);
}

template <class P>
Result<CurveScene<P>> parse_bezier(const Json& d) {
    BezierScene<P> s;
    SPLINELAB_TRY(spline, read_bool(d, "spline", false));
    SPLINELAB_TRY(points, read_points<P>(d, "points", limits::kMaxCoordinate,
                                         spline ? limits::kMaxPoints : limits::kMaxPolynomialPoints));
    SPLINELAB_TRY(closed, read_bool(d, "closed", false));
    s.points = std::move(points);
    s.spline = spline;
    s.closed = closed;
    if (d.contains("joints")) {
        const Json& j = d["joints"];
        if (!j.is_array()) return make_error("\"joints\" must be an array of \"corner\", \"aligned\" or \"smooth\"");
        for (std::size_t i = 0; i < j.size(); ++i) {
            const Json wrapped = {{"joints[" + std::to_string(i) + "]", j[i]}};
            SPLINELAB_TRY(joint, read_choice(wrapped, ("joints[" + std::to_string(i) + "]").c_str(),
                                             JointType::Smooth, kJoints));
            s.joints.push_back(joint);
        }
    }
    return CurveScene<P>{std::move(s)};
}

template <class P>
Result<CurveScene<P>> parse_lagrange(const Json& d) {
    LagrangeScene<P> s;
    SPLINELAB_TRY(points, read_points<P>(d, "points", limits::kMaxCoordinate, limits::kMaxPolynomialPoints));
    SPLINELAB_TRY(nodes, read_choice(d, "nodes", NodeSpacing::Equispaced, kNodes));
    SPLINELAB_TRY(params, optional_parameters(d, "params"));
    s.points = std::move(points);
    s.nodes = nodes;
    s.params = std::move(params);
    return CurveScene<P>{std::move(s)};
}

template <class P>
Result<CurveScene<P>> parse_hermite(const Json& d) {
    HermiteScene<P> s;
    SPLINELAB_TRY(points, read_points<P>(d, "points"));
    SPLINELAB_TRY(tangents, read_points<P>(d, "tangents", limits::kMaxTangent));
    SPLINELAB_TRY(params, optional_parameters(d, "params"));
    if (tangents.size() != points.size())
        return make_error("\"tangents\" must have one entry per point (" + std::to_string(points.size()) + "), got " +
                          std::to_string(tangents.size()));
    s.points = std::move(points);
    s.tangents = std::move(tangents);
    s.params = std::move(params);
    return CurveScene<P>{std::move(s)};
}

template <class P>
Result<CurveScene<P>> parse_cardinal(const Json& d) {
    CardinalScene<P> s;
    SPLINELAB_TRY(points, read_points<P>(d, "points"));
    SPLINELAB_TRY(tension,
                  read_number(d, "tension", 0.5, -limits::kMaxCardinalTension, limits::kMaxCardinalTension));
    SPLINELAB_TRY(alpha, read_number(d, "alpha", 0.0, 0.0, limits::kMaxAlpha));
    SPLINELAB_TRY(end, read_choice(d, "end", EndMode::Reflect, kEndModes));
    SPLINELAB_TRY(rule, read_choice(d, "tangent_rule", TangentRule::ChordDifference, kTangentRules));
    SPLINELAB_TRY(closed, read_bool(d, "closed", false));
    s.points = std::move(points);
    s.options = CardinalOptions{tension, alpha, end, closed, rule};
    return CurveScene<P>{std::move(s)};
}

template <class P>
Result<CurveScene<P>> parse_natural(const Json& d, EndCondition default_boundary) {
    NaturalCubicScene<P> s;
    SPLINELAB_TRY(points, read_points<P>(d, "points"));
    SPLINELAB_TRY(boundary, read_choice(d, "boundary", default_boundary, kBoundaries));
    SPLINELAB_TRY(param, read_choice(d, "parameterization", Parameterization::Uniform, kParameterizations));
    SPLINELAB_TRY(params, optional_parameters(d, "params"));
    s.points = std::move(points);
    s.ends.condition = boundary;
    s.parameterization = param;
    s.params = std::move(params);
    if (d.contains("end_tangents")) {
        SPLINELAB_TRY(t, read_points<P>(d, "end_tangents", limits::kMaxTangent));
        if (t.size() != 2) return make_error("\"end_tangents\" must hold two vectors: [start, end]");
        s.ends.start_tangent = t[0];
        s.ends.end_tangent = t[1];
    } else if (boundary == EndCondition::Clamped) {
        return make_error("\"boundary\": \"clamped\" needs \"end_tangents\": [[start], [end]]");
    }
    // One parameter per point, and one more for the seam of a closed curve.
    const bool closed = boundary == EndCondition::Closed;
    const std::size_t want = s.points.size() + (closed ? 1 : 0);
    if (!s.params.empty() && s.params.size() != want)
        return make_error(ErrorCode::out_of_range,
                          "\"params\" must have " + std::to_string(want) + " entries (one per point" +
                              (closed ? " plus the closing seam" : "") + "), got " + std::to_string(s.params.size()),
                          "params");
    return CurveScene<P>{std::move(s)};
}

template <class P>
Result<CurveScene<P>> parse_bspline(const Json& d, bool rational) {
    BSplineScene<P> s;
    s.rational = rational;
    SPLINELAB_TRY(points, read_points<P>(d, "points"));
    SPLINELAB_TRY(degree, read_int(d, "degree", rational ? 2 : 3, limits::kMinDegree, limits::kMaxDegree));
    SPLINELAB_TRY(closed, read_bool(d, "closed", false));
    s.points = std::move(points);
    s.degree = degree;
    s.closed = closed;
    if (d.contains("knots") && d["knots"].is_array()) {
        SPLINELAB_TRY(knots, read_parameters(d, "knots"));
        s.knot_mode = KnotMode::Custom;
        s.knots = std::move(knots);
    } else {
        SPLINELAB_TRY(mode, read_choice(d, "knots", KnotMode::OpenUniform, kKnotModes));
        s.knot_mode = mode;
    }
    if (rational) {
        if (d.contains("weights")) {
            SPLINELAB_TRY(w, read_numbers(d, "weights", limits::kMinWeight, limits::kMaxWeight));
            s.weights = std::move(w);
        } else {
            s.weights.assign(s.points.size(), 1.0);
        }
        if (s.weights.size() != s.points.size())
            return make_error("\"weights\" must have one entry per point (" + std::to_string(s.points.size()) +
                              "), got " + std::to_string(s.weights.size()));
    }
    return CurveScene<P>{std::move(s)};
}

template <class P>
Result<CurveScene<P>> parse_subdivision(const Json& d) {
    SubdivisionScene<P> s;
    SPLINELAB_TRY(points, read_points<P>(d, "points"));
    SPLINELAB_TRY(scheme, read_choice(d, "scheme", SubdivisionScheme::chaikin, kSchemes));
    SPLINELAB_TRY(degree, read_int(d, "degree", 3, limits::kMinDegree, limits::kMaxDegree));
    SPLINELAB_TRY(tension, read_number(d, "tension", 1.0 / 16.0, 0.0, limits::kMaxFourPointTension));
    SPLINELAB_TRY(levels, read_int(d, "levels", 3, 0, limits::kMaxSubdivisionLevels));
    SPLINELAB_TRY(closed, read_bool(d, "closed", true));
    s.points = std::move(points);
    s.rule = SubdivisionRule{scheme, degree, tension};
    if (scheme == SubdivisionScheme::chaikin) s.rule.degree = 2;
    s.levels = levels;
    s.closed = closed;
    return CurveScene<P>{std::move(s)};
}

}  // namespace

bool is_curve_demo(const std::string& demo) {
    for (const char* id : {"bezier", "lagrange", "hermite", "catmull-rom", "natural-cubic", "natural-cubic-closed",
                           "bspline", "nurbs", "subdivision"})
        if (demo == id) return true;
    return false;
}

const std::vector<std::string>& presentation_fields(const std::string& demo) {
    // Settings a demo page keeps beside the curve (docs/state-format.md, "What
    // each demo page adds"): every reader accepts them, the CLI ignores them.
    static const std::vector<std::string> none;
    static const std::vector<std::string> lagrange = {"runge"};
    static const std::vector<std::string> bspline = {"bezier_step"};
    static const std::vector<std::string> nurbs = {"reference"};
    if (demo == "lagrange") return lagrange;
    if (demo == "bspline") return bspline;
    if (demo == "nurbs") return nurbs;
    return none;
}

template <class P>
Result<CurveScene<P>> parse_curve_scene(const SceneDocument& doc, const std::vector<std::string>& extra) {
    const Json& d = doc.body;
    const std::string& id = doc.demo;
    std::vector<std::string> fields;
    if (id == "bezier") fields = {"points", "spline", "joints", "closed"};
    else if (id == "lagrange") fields = {"points", "nodes", "params"};
    else if (id == "hermite") fields = {"points", "tangents", "params"};
    else if (id == "catmull-rom") fields = {"points", "tension", "alpha", "end", "tangent_rule", "closed"};
    else if (id == "natural-cubic" || id == "natural-cubic-closed")
        fields = {"points", "boundary", "end_tangents", "parameterization", "params"};
    else if (id == "bspline") fields = {"points", "degree", "knots", "closed"};
    else if (id == "nurbs") fields = {"points", "degree", "knots", "closed", "weights"};
    else if (id == "subdivision") fields = {"points", "scheme", "degree", "tension", "levels", "closed"};
    else return make_error("demo \"" + id + "\" has no curve state");
    fields.insert(fields.end(), presentation_fields(id).begin(), presentation_fields(id).end());
    if (auto known = check_known_fields(d, with_common(fields, extra)); !known) return make_error(known.error());
    if (d.contains("overlays") && !d["overlays"].is_object())
        return make_error("\"overlays\" must be an object of true/false switches");
    if (auto t = read_number(d, "t", 0.0, -limits::kMaxParameter, limits::kMaxParameter); !t)
        return make_error(t.error());

    if (id == "bezier") return parse_bezier<P>(d);
    if (id == "lagrange") return parse_lagrange<P>(d);
    if (id == "hermite") return parse_hermite<P>(d);
    if (id == "catmull-rom") return parse_cardinal<P>(d);
    if (id == "natural-cubic") return parse_natural<P>(d, EndCondition::Natural);
    if (id == "natural-cubic-closed") return parse_natural<P>(d, EndCondition::Closed);
    if (id == "bspline") return parse_bspline<P>(d, false);
    if (id == "nurbs") return parse_bspline<P>(d, true);
    return parse_subdivision<P>(d);
}

template <class P>
Json curve_scene_fields(const CurveScene<P>& scene) {
    struct Writer {
        Json operator()(const BezierScene<P>& s) const {
            Json j = {{"points", write_points(s.points)}};
            if (s.spline) {
                j["spline"] = true;
                j["closed"] = s.closed;
                Json joints = Json::array();
                for (JointType t : s.joints) joints.push_back(choice_name(t, kJoints));
                j["joints"] = joints;
            }
            return j;
        }
        Json operator()(const LagrangeScene<P>& s) const {
            Json j = {{"points", write_points(s.points)}, {"nodes", choice_name(s.nodes, kNodes)}};
            if (!s.params.empty()) j["params"] = s.params;
            return j;
        }
        Json operator()(const HermiteScene<P>& s) const {
            Json j = {{"points", write_points(s.points)}, {"tangents", write_points(s.tangents)}};
            if (!s.params.empty()) j["params"] = s.params;
            return j;
        }
        Json operator()(const CardinalScene<P>& s) const {
            return {{"points", write_points(s.points)},
                    {"tension", s.options.tension},
                    {"alpha", s.options.alpha},
                    {"end", choice_name(s.options.end_mode, kEndModes)},
                    {"tangent_rule", choice_name(s.options.tangent_rule, kTangentRules)},
                    {"closed", s.options.closed}};
        }
        Json operator()(const NaturalCubicScene<P>& s) const {
            Json j = {{"points", write_points(s.points)},
                      {"boundary", choice_name(s.ends.condition, kBoundaries)},
                      {"parameterization", choice_name(s.parameterization, kParameterizations)}};
            if (s.ends.condition == EndCondition::Clamped)
                j["end_tangents"] = write_points(std::vector<P>{s.ends.start_tangent, s.ends.end_tangent});
            if (!s.params.empty()) j["params"] = s.params;
            return j;
        }
        Json operator()(const BSplineScene<P>& s) const {
            Json j = {{"points", write_points(s.points)}, {"degree", s.degree}, {"closed", s.closed}};
            if (s.knot_mode == KnotMode::Custom) j["knots"] = s.knots;
            else j["knots"] = choice_name(s.knot_mode, kKnotModes);
            if (s.rational) j["weights"] = s.weights;
            return j;
        }
        Json operator()(const SubdivisionScene<P>& s) const {
            Json j = {{"points", write_points(s.points)},
                      {"scheme", choice_name(s.rule.scheme, kSchemes)},
                      {"levels", s.levels},
                      {"closed", s.closed}};
            if (s.rule.scheme == SubdivisionScheme::lane_riesenfeld) j["degree"] = s.rule.degree;
            if (s.rule.scheme == SubdivisionScheme::four_point) j["tension"] = s.rule.tension;
            return j;
        }
    };
    return std::visit(Writer{}, scene);
}

template <class P>
Result<std::vector<P>> refine_subdivision_scene(const SubdivisionScene<P>& s) {
    SPLINELAB_TRY(curve, SubdivisionCurve<P>::create(s.points, s.closed, s.rule));
    return curve.refined(s.levels);
}

namespace {

template <class P>
Result<BSpline<P>> make_bspline(const BSplineScene<P>& s) {
    if (s.closed) return BSpline<P>::closed(s.points, s.degree);
    switch (s.knot_mode) {
        case KnotMode::Uniform: return BSpline<P>::uniform(s.points, s.degree);
        case KnotMode::OpenUniform: return BSpline<P>::open_uniform(s.points, s.degree);
        case KnotMode::Custom: break;
    }
    return BSpline<P>::from_knots(s.points, s.degree, s.knots);
}

template <class P>
Result<LagrangeCurve<P>> make_lagrange(const LagrangeScene<P>& s) {
    if (!s.params.empty()) {
        if (s.params.size() != s.points.size())
            return make_error("\"params\" must have one entry per point (" + std::to_string(s.points.size()) +
                              "), got " + std::to_string(s.params.size()));
        return LagrangeCurve<P>::from_points(s.points, s.params);
    }
    return LagrangeCurve<P>::from_points(s.points, s.nodes);
}

template <class P>
Result<HermiteSpline<P>> make_natural(const NaturalCubicScene<P>& s) {
    if (!s.params.empty()) return natural_cubic_spline(s.points, s.params, s.ends);
    return natural_cubic_spline(s.points, s.parameterization, s.ends);
}

template <class P>
Result<HermiteSpline<P>> make_hermite(const HermiteScene<P>& s) {
    if (!s.params.empty()) return HermiteSpline<P>::from_tangents(s.points, s.tangents, s.params);
    return HermiteSpline<P>::from_tangents(s.points, s.tangents);
}

}  // namespace

template <class P>
Result<BezierSpline<P>> make_bezier_spline(const BezierScene<P>& s) {
    // Points run a0, out0, in1, a1, out1, ..., so anchor k sits at 3k.
    const std::size_t n = s.points.size();
    if (s.closed ? (n < 6 || n % 3 != 0) : (n < 4 || n % 3 != 1))
        return make_error(std::string("a ") + (s.closed ? "closed" : "open") +
                          " Bezier spline needs " + (s.closed ? "3k points (k >= 2)" : "3k+1 points (k >= 1)") +
                          ": anchors with two handles between them; got " + std::to_string(n));
    const std::size_t anchors = s.closed ? n / 3 : n / 3 + 1;
    if (!s.joints.empty() && s.joints.size() != anchors)
        return make_error("\"joints\" must have one entry per anchor (" + std::to_string(anchors) + "), got " +
                          std::to_string(s.joints.size()));
    std::vector<Anchor<P>> list;
    for (std::size_t k = 0; k < anchors; ++k) {
        const P a = s.points[3 * k];
        const P in = k > 0 ? s.points[3 * k - 1] : (s.closed ? s.points[n - 1] : a);
        const P out = (3 * k + 1 < n) ? s.points[3 * k + 1] : a;
        // The ends of an open path are not joints: their outer handle does not
        // exist, so no constraint may move the inner one.
        const bool open_end = !s.closed && (k == 0 || k + 1 == anchors);
        const JointType joint = open_end || k >= s.joints.size() ? JointType::Corner : s.joints[k];
        list.push_back(Anchor<P>{a, in, out, joint});
    }
    return BezierSpline<P>::from_anchors(std::move(list), s.closed);
}

template <class P>
BezierScene<P> bezier_scene_from_spline(const BezierSpline<P>& spline, const std::vector<JointType>& joints) {
    BezierScene<P> s;
    s.spline = true;
    s.closed = spline.closed();
    const auto& anchors = spline.anchors();
    for (std::size_t k = 0; k < anchors.size(); ++k) {
        if (k > 0) s.points.push_back(anchors[k].handle_in);
        s.points.push_back(anchors[k].position);
        if (spline.closed() || k + 1 < anchors.size()) s.points.push_back(anchors[k].handle_out);
    }
    if (spline.closed()) s.points.push_back(anchors.front().handle_in);
    for (std::size_t k = 0; k < anchors.size(); ++k)
        s.joints.push_back(k < joints.size() ? joints[k] : anchors[k].joint);
    return s;
}

template <class P>
Result<PiecewiseCurve<P>> build_curve(const CurveScene<P>& scene) {
    struct Builder {
        Result<PiecewiseCurve<P>> operator()(const BezierScene<P>& s) const {
            if (s.spline) {
                SPLINELAB_TRY(spline, make_bezier_spline(s));
                return piecewise_from(spline);
            }
            SPLINELAB_TRY(curve, BezierCurve<P>::from_points(s.points));
            return piecewise_from(curve);
        }
        Result<PiecewiseCurve<P>> operator()(const LagrangeScene<P>& s) const {
            SPLINELAB_TRY(curve, make_lagrange(s));
            return piecewise_from(curve);
        }
        Result<PiecewiseCurve<P>> operator()(const HermiteScene<P>& s) const {
            SPLINELAB_TRY(curve, make_hermite(s));
            return piecewise_from(curve);
        }
        Result<PiecewiseCurve<P>> operator()(const CardinalScene<P>& s) const {
            SPLINELAB_TRY(curve, cardinal_spline(s.points, s.options));
            return piecewise_from(curve, s.options.closed);
        }
        Result<PiecewiseCurve<P>> operator()(const NaturalCubicScene<P>& s) const {
            SPLINELAB_TRY(curve, make_natural(s));
            return piecewise_from(curve, s.ends.condition == EndCondition::Closed);
        }
        Result<PiecewiseCurve<P>> operator()(const BSplineScene<P>& s) const {
            if (s.rational) {
                if constexpr (P::length() == 2) {
                    if (s.closed) return make_error("closed NURBS curves are not supported; use open-uniform or custom knots");
                    SPLINELAB_TRY(kv, s.knot_mode == KnotMode::Custom
                                          ? KnotVector::from_values(s.knots, s.degree, s.points.size())
                                      : s.knot_mode == KnotMode::Uniform ? KnotVector::uniform(s.degree, s.points.size())
                                                                         : KnotVector::open_uniform(s.degree, s.points.size()));
                    SPLINELAB_TRY(curve, NurbsCurve<P>::create(s.points, s.weights, kv));
                    return piecewise_from(curve);
                } else {
                    return make_error("NURBS scenes are 2D");
                }
            }
            SPLINELAB_TRY(curve, make_bspline(s));
            return piecewise_from(curve, s.closed);
        }
        Result<PiecewiseCurve<P>> operator()(const SubdivisionScene<P>& s) const {
            SPLINELAB_TRY(polygon, refine_subdivision_scene(s));
            return piecewise_polyline(polygon, s.closed);
        }
    };
    return std::visit(Builder{}, scene);
}

template <class P>
const std::vector<P>& scene_points(const CurveScene<P>& scene) {
    return std::visit([](const auto& s) -> const std::vector<P>& { return s.points; }, scene);
}

template <class P>
bool scene_closed(const CurveScene<P>& scene) {
    struct Closed {
        bool operator()(const BezierScene<P>& s) const { return s.spline && s.closed; }
        bool operator()(const LagrangeScene<P>&) const { return false; }
        bool operator()(const HermiteScene<P>&) const { return false; }
        bool operator()(const CardinalScene<P>& s) const { return s.options.closed; }
        bool operator()(const NaturalCubicScene<P>& s) const { return s.ends.condition == EndCondition::Closed; }
        bool operator()(const BSplineScene<P>& s) const { return s.closed; }
        bool operator()(const SubdivisionScene<P>& s) const { return s.closed; }
    };
    return std::visit(Closed{}, scene);
}

template <class P>
Result<std::vector<double>> scene_parameters(const CurveScene<P>& scene) {
    struct Params {
        Result<std::vector<double>> operator()(const BezierScene<P>& s) const {
            if (!s.spline) return std::vector<double>{0.0, 1.0};
            SPLINELAB_TRY(spline, make_bezier_spline(s));
            std::vector<double> u;
            for (std::size_t i = 0; i <= spline.segment_count(); ++i) u.push_back(double(i));
            return u;
        }
        Result<std::vector<double>> operator()(const LagrangeScene<P>& s) const {
            SPLINELAB_TRY(curve, make_lagrange(s));
            return curve.params();
        }
        Result<std::vector<double>> operator()(const HermiteScene<P>& s) const {
            SPLINELAB_TRY(curve, make_hermite(s));
            return curve.params();
        }
        Result<std::vector<double>> operator()(const CardinalScene<P>& s) const {
            SPLINELAB_TRY(curve, cardinal_spline(s.points, s.options));
            return curve.params();
        }
        Result<std::vector<double>> operator()(const NaturalCubicScene<P>& s) const {
            SPLINELAB_TRY(curve, make_natural(s));
            return curve.params();
        }
        Result<std::vector<double>> operator()(const BSplineScene<P>& s) const {
            if (s.rational && s.knot_mode == KnotMode::Custom) return s.knots;
            BSplineScene<P> plain = s;
            plain.rational = false;
            SPLINELAB_TRY(curve, make_bspline(plain));
            return curve.knots().values();
        }
        Result<std::vector<double>> operator()(const SubdivisionScene<P>&) const { return std::vector<double>{}; }
    };
    return std::visit(Params{}, scene);
}

#define SPLINELAB_INSTANTIATE(P)                                                                           \
    template Result<CurveScene<P>> parse_curve_scene(const SceneDocument&, const std::vector<std::string>&); \
    template Json curve_scene_fields(const CurveScene<P>&);                                                \
    template Result<PiecewiseCurve<P>> build_curve(const CurveScene<P>&);                                  \
    template Result<std::vector<P>> refine_subdivision_scene(const SubdivisionScene<P>&);                  \
    template const std::vector<P>& scene_points(const CurveScene<P>&);                                     \
    template bool scene_closed(const CurveScene<P>&);                                                      \
    template Result<std::vector<double>> scene_parameters(const CurveScene<P>&);                         \
    template Result<BezierSpline<P>> make_bezier_spline(const BezierScene<P>&);                            \
    template BezierScene<P> bezier_scene_from_spline(const BezierSpline<P>&, const std::vector<JointType>&);
SPLINELAB_INSTANTIATE(glm::dvec2)
SPLINELAB_INSTANTIATE(glm::dvec3)

}  // namespace splinelab::state
