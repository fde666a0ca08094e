// What a curve scene counts and what its knots are: the degree, the points,
// a knot's multiplicity and the knot vector's properties (knots.hpp), and
// the points whose basis function acts at u.
#include <algorithm>
#include <cmath>
#include <optional>

#include "check_kinds.hpp"
#include "curve_access.hpp"
#include "math/bspline_basis.hpp"
#include "state/scenes/knot_edits.hpp"

namespace splinelab::exercise::checks {
namespace {

template <class P>
Result<double> curve_degree(const state::CurveScene<P>& scene, const std::string& demo) {
    return std::visit(
        [&](const auto& s) -> Result<double> {
            using S = std::decay_t<decltype(s)>;
            const double n = double(s.points.size());
            if constexpr (std::is_same_v<S, state::BezierScene<P>>) return s.spline ? 3.0 : n - 1.0;
            else if constexpr (std::is_same_v<S, state::LagrangeScene<P>>) return n - 1.0;
            else if constexpr (std::is_same_v<S, state::BSplineScene<P>>) return double(s.degree);
            else if constexpr (std::is_same_v<S, state::SubdivisionScene<P>>) {
                switch (s.rule.scheme) {
                    case SubdivisionScheme::chaikin: return 2.0;
                    case SubdivisionScheme::cubic_bspline: return 3.0;
                    case SubdivisionScheme::lane_riesenfeld: return double(s.rule.degree);
                    case SubdivisionScheme::four_point: break;
                }
                return wrong_demo("degree", N_("a subdivision scheme with a degree (not the four-point scheme)"), demo);
            } else {
                return 3.0;  // the cubic interpolating families
            }
        },
        scene);
}

template <class P>
Result<KnotVector> knots_of(const SceneParts& parts, const std::string& kind) {
    const auto& slot = curve_slot<P>(parts);
    const auto* scene = slot ? std::get_if<state::BSplineScene<P>>(&slot->scene) : nullptr;
    if (scene) return state::scene_knots(*scene);
    return wrong_demo(kind, N_("a bspline or nurbs scene"), parts.demo);
}

std::string knots_text(const std::vector<double>& knots) {
    std::string s;
    for (std::size_t i = 0; i < knots.size() && i < 16; ++i) s += (i == 0 ? "" : ", ") + short_number(knots[i]);
    return "(" + s + (knots.size() > 16 ? ", …)" : ")");
}

int multiplicity_near(const KnotVector& kv, double knot) {
    int m = 0;
    for (double t : kv.values()) m += std::abs(t - knot) <= 1e-9 * std::max(1.0, std::abs(knot)) ? 1 : 0;
    return m;
}

struct BezierLayout {
    std::size_t points = 0;
    bool spline = false, closed = false;
};

// A bezier scene's points: one curve, or a path of cubic segments.
template <class P>
std::optional<BezierLayout> bezier_layout(const SceneParts& parts) {
    const auto& curve = curve_slot<P>(parts);
    const auto* scene = curve ? std::get_if<state::BezierScene<P>>(&curve->scene) : nullptr;
    if (!scene) return std::nullopt;
    return BezierLayout{scene->points.size(), scene->spline, scene->closed};
}

}  // namespace

template <class P>
Result<double> curve_degree_of(const Json&, const SceneParts& parts) {
    return curve_degree(curve_slot<P>(parts)->scene, parts.demo);
}

template <class P>
Result<double> curve_point_count_of(const Json&, const SceneParts& parts) {
    return double(state::scene_points(curve_slot<P>(parts)->scene).size());
}

template <class P>
Result<double> knot_multiplicity_of(const Json& c, const SceneParts& parts) {
    SPLINELAB_TRY(kv, knots_of<P>(parts, "knot_multiplicity"));
    SPLINELAB_TRY(knot, required_number(c, "knot"));
    return double(multiplicity_near(kv, knot));
}

template <class P>
Result<CheckResult> knots(const Json& c, const SceneParts& parts) {
    SPLINELAB_TRY(kv, knots_of<P>(parts, "knots"));
    SPLINELAB_TRY(property, optional_string(c, "property", "", {"clamped", "uniform", "multiplicity"}));
    if (property.empty())
        return make_error(ErrorCode::invalid, "property", N_("missing field \"{field}\""), {{"field", "property"}});
    const std::string vector = knots_text(kv.values());
    const int p = kv.degree();
    if (property == "multiplicity") {
        SPLINELAB_TRY(knot, required_number(c, "knot"));
        SPLINELAB_TRY(comparison, read_comparison(c, 0.0));
        const double m = double(multiplicity_near(kv, knot));
        // TRANSLATORS: the subject of "{subject} is {measured}."; {knot} is a knot's value.
        CheckResult r = compared(say(N_("The multiplicity of the knot {knot}"), {{"knot", short_number(knot)}}), m,
                                 short_number(m), comparison);
        if (!r.pass)
            // TRANSLATORS: {degree} is the curve's degree p, {class} a continuity class ("C1"): C to the p − k.
            r.feedback += " " + say(N_("A knot of multiplicity k makes a curve of degree {degree} {class} there (p − k)."),
                                    {{"degree", p},
                                     {"class", "C" + (p >= int(m) ? std::to_string(p - int(m)) : std::string("\u22121"))}});
        return r;
    }
    if (c.contains("tolerance") && property != "uniform")
        return make_error(ErrorCode::invalid, N_("\"tolerance\" goes with the property \"uniform\""), "tolerance");
    CheckResult r;
    if (property == "clamped") {
        const auto& t = kv.values();
        const std::size_t q = std::size_t(p);
        r.pass = t[0] == t[q] && t[t.size() - 1] == t[t.size() - 1 - q];
        // TRANSLATORS: {knots} is the knot vector's values, "(0, 0, 1, 2)"; {count} is the degree + 1.
        r.feedback = r.pass ? say(N_("The knot vector {knots} is clamped: the curve starts at the first control point and "
                                     "ends at the last."),
                                  {{"knots", vector}})
                            : say(N_("The knot vector {knots} is not clamped. A clamped curve of degree {degree} needs its "
                                     "first {count} and its last {count} knots equal, so that it starts and ends at the end "
                                     "control points."),
                                  {{"knots", vector}, {"degree", p}, {"count", p + 1}});
    } else {
        SPLINELAB_TRY(tolerance, optional_number(c, "tolerance", 1e-9, 0.0));
        // The knots of the domain t_p .. t_n are equally spaced.
        const std::size_t first = std::size_t(p), last = kv.control_count();
        const double span = (kv[last] - kv[first]) / double(last - first);
        double worst = 0.0;
        for (std::size_t i = first; i < last; ++i) worst = std::max(worst, std::abs(kv[i + 1] - kv[i] - span));
        r.pass = worst <= tolerance;
        r.feedback = r.pass ? say(N_("The knot vector {knots} is uniform over the curve's domain."), {{"knots", vector}})
                            : say(N_("The knot vector {knots} is not uniform: its spans over the domain differ from {span} by "
                                     "up to {difference}."),
                                  {{"knots", vector}, {"span", short_number(span, 4)}, {"difference", short_number(worst, 4)}});
    }
    r.measured = r.pass ? 1.0 : 0.0;
    // TRANSLATORS: a knot property's measured value: it holds or not.
    r.measured_text = r.pass ? i18n::trc("measured", "yes") : i18n::trc("measured", "no");
    return r;
}

template <class P>
Result<Json> measure_active_points(const Json& c, const SceneParts& parts) {
    Json out = Json::array();
    if (const auto bezier = bezier_layout<P>(parts)) {
        SPLINELAB_TRY(curve, curve_of<P>(c, parts, "active_points"));  // the layout is one that builds
        (void)curve;
        const std::size_t n = bezier->points;
        const std::size_t segments = bezier->spline ? (n - (bezier->closed ? 0 : 1)) / 3 : 1;
        SPLINELAB_TRY(u, curve_parameter(c, 0.0, double(segments)));
        // The Bernstein polynomials are all positive inside their segment;
        // at its ends only the end point acts.
        const std::size_t k = std::min(std::size_t(u), segments - 1), first = bezier->spline ? 3 * k : 0;
        const std::size_t count = bezier->spline ? 4 : n;
        const double local = u - double(k);
        for (std::size_t i = 0; i < count; ++i)
            if ((local > 0.0 || i == 0) && (local < 1.0 || i + 1 == count)) out.push_back((first + i) % n);
        return out;
    }
    SPLINELAB_TRY(kv, knots_of<P>(parts, "active_points"));
    SPLINELAB_TRY(u, curve_parameter(c, kv.domain_begin(), kv.domain_end()));
    const std::size_t n = state::scene_points(curve_slot<P>(parts)->scene).size();
    const std::size_t span = kv.find_span(u);
    const BasisValues basis = cox_de_boor_basis(kv, span, u);
    std::vector<std::size_t> indices;
    for (int j = 0; j <= kv.degree(); ++j)
        if (basis[std::size_t(j)] > 0.0) indices.push_back((span - std::size_t(kv.degree()) + std::size_t(j)) % n);
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    for (std::size_t i : indices) out.push_back(i);
    return out;
}

SPLINELAB_CURVE_KIND(Result<double>, curve_degree_of);
SPLINELAB_CURVE_KIND(Result<double>, curve_point_count_of);
SPLINELAB_CURVE_KIND(Result<double>, knot_multiplicity_of);
SPLINELAB_CURVE_KIND(Result<CheckResult>, knots);
SPLINELAB_CURVE_KIND(Result<Json>, measure_active_points);

}  // namespace splinelab::exercise::checks
