// The describers of the curve families: the demo's saved fields read back as
// a state::CurveScene (the CLI's reader), then one overload per family says
// what the lecture would point at, with numbers from the math.
#include <algorithm>
#include <cmath>
#include <variant>

#include "description.hpp"
#include "math/cardinal.hpp"
#include "math/knots.hpp"
#include "math/number_text.hpp"
#include "scene_description.hpp"
#include "state/curve_scene.hpp"

namespace splinelab::ui {
namespace {

using P = glm::dvec2;

std::string capitalised(std::string s) {
    if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = char(s[0] - 'a' + 'A');
    return s;
}

// "P1 to P4", wrapping past the last point of a closed curve.
std::string point_range(std::size_t first, std::size_t count, std::size_t n) {
    return "P" + std::to_string(first % n) + " to P" + std::to_string((first + count - 1) % n);
}

// [SECTION] B-splines and NURBS

// The distinct interior knots grouped by the continuity their multiplicity
// guarantees (C^(p-k); a rational curve or special points can be smoother):
// "the knots guarantee C2 at every interior knot (multiplicity 1)", or
// "... C2 at 4 knots (multiplicity 1), C0 at u = 0.5 (multiplicity 3)".
std::string interior_knots_sentence(const KnotVector& kv) {
    const std::vector<double> breaks = kv.interior_breakpoints();
    const int p = kv.degree();
    if (breaks.empty()) return "there is no interior knot";
    std::vector<std::pair<int, std::vector<double>>> by_multiplicity;  // in order of first appearance
    for (double u : breaks) {
        const int k = kv.multiplicity(u);
        auto it = std::find_if(by_multiplicity.begin(), by_multiplicity.end(), [k](const auto& g) { return g.first == k; });
        if (it == by_multiplicity.end()) by_multiplicity.push_back({k, {u}});
        else it->second.push_back(u);
    }
    if (by_multiplicity.size() == 1) {
        const int k = by_multiplicity[0].first;
        return "the knots guarantee " + knot_continuity(p, k) + " at every interior knot (multiplicity " +
               std::to_string(k) + ")";
    }
    std::string out = "the knots guarantee ";
    for (const auto& [k, values] : by_multiplicity) {
        if (&values != &by_multiplicity.front().second) out += ", ";
        out += knot_continuity(p, k) + " at ";
        if (values.size() > 3) out += counted(values.size(), "knot");
        else
            for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "u = ") + number_text(values[i]);
        out += " (multiplicity " + std::to_string(k) + ")";
    }
    return out;
}

std::string describe_family(const state::BSplineScene<P>& s, const Demo& demo) {
    const auto curve = state::make_bspline(s);
    if (!curve) return {};
    const KnotVector& kv = curve->knots();
    const int p = s.degree;
    const std::size_t n = s.points.size();
    const char* mode = s.closed ? "uniform (periodic)"
                       : s.knot_mode == state::KnotMode::Uniform     ? "uniform"
                       : s.knot_mode == state::KnotMode::OpenUniform ? "open-uniform (clamped)"
                                                                     : "custom";
    std::string out = capitalised(degree_word(p)) + (s.rational ? " NURBS curve" : " B-spline") + " of degree " +
                      std::to_string(p) + (s.closed ? ", closed," : "") + " on " + (mode[0] == 'o' ? "an " : "a ") +
                      mode + " knot vector of " + counted(kv.size(), "knot") + ", domain [" +
                      spoken_number(kv.domain_begin()) + ", " + spoken_number(kv.domain_end()) + "]: " +
                      counted(kv.interior_breakpoints().size() + 1, "polynomial segment") +
                      "; " + interior_knots_sentence(kv) + ".";
    if (!s.closed && s.knot_mode != state::KnotMode::Uniform && kv.multiplicity(kv.domain_begin()) == p + 1 &&
        kv.multiplicity(kv.domain_end()) == p + 1)
        out += " It starts at P0 and ends at P" + std::to_string(n - 1) + ".";
    if (s.rational && !s.weights.empty()) {
        const auto lo = std::min_element(s.weights.begin(), s.weights.end());
        const auto hi = std::max_element(s.weights.begin(), s.weights.end());
        out += *lo == *hi ? " Every weight is " + spoken_number(*lo) + ", so it is the plain B-spline."
                          : " Weights from " + spoken_number(*lo) + " (P" + std::to_string(lo - s.weights.begin()) +
                                ") to " + spoken_number(*hi) + " (P" + std::to_string(hi - s.weights.begin()) +
                                "): a heavier point pulls the curve towards it.";
    }
    double u = 0.0;
    if (parameter_value(demo, &u)) {
        // Local control: on span i only P(i-p) .. P(i) are non-zero.
        const std::size_t span = kv.find_span(u);
        out += " Near u = " + spoken_number(u) + " only " + point_range(span - std::size_t(p), std::size_t(p) + 1, n) +
               " act (p + 1 = " + std::to_string(p + 1) + " points).";
    }
    return out;
}

// [SECTION] cardinal and Catmull-Rom

std::string describe_family(const state::CardinalScene<P>& s, const Demo&) {
    const CardinalOptions& o = s.options;
    const double a = o.alpha;
    const std::string spacing = a == alpha_uniform       ? "uniform knots (α = 0)"
                                : a == alpha_centripetal ? "centripetal knots (α = 0.5)"
                                : a == alpha_chordal     ? "chordal knots (α = 1)"
                                                         : "knots spaced by α = " + number_text(a);
    const bool catmull_rom = o.tension == 0.5;
    std::string out = std::string(catmull_rom ? "Catmull-Rom spline" : "Cardinal spline") + " (tension s = " +
                      spoken_number(o.tension) + ") on " + spacing + ", through every data point" +
                      (o.closed ? ", closed into a loop." : ".");
    if (!o.closed) {
        static const char* ends[] = {"the end points only steer the end tangents",
                                     "the end points are duplicated as phantoms",
                                     "the end points are reflected as phantoms"};
        out += " At the ends " + std::string(ends[int(o.end_mode)]) + ".";
    }
    const bool barry_goldman = a > 0 && o.tangent_rule == TangentRule::BarryGoldman;
    out += " The tangent at Pᵢ is " +
           std::string(o.tension == 0     ? "zero (s = 0), so the curve stops at every point"
                       : barry_goldman ? "the Barry-Goldman tangent over the knots, scaled by the tension"
                                       : "the chord Pᵢ₋₁ to Pᵢ₊₁ over its knot interval, scaled by the tension") +
           ".";
    if (a > 0 && s.points.size() >= 2) {
        const std::vector<double> t = cardinal_knots(s.points, a, o.closed);
        double lo = INFINITY, hi = 0;
        for (std::size_t i = 1; i < t.size(); ++i) lo = std::min(lo, t[i] - t[i - 1]), hi = std::max(hi, t[i] - t[i - 1]);
        out += " Knot intervals |Pᵢ₊₁ − Pᵢ|^α run from " + spoken_number(lo) + " to " + spoken_number(hi) + ".";
    }
    return out;
}

// [SECTION] natural cubic splines

std::string describe_family(const state::NaturalCubicScene<P>& s, const Demo&) {
    const EndCondition c = s.ends.condition;
    const std::size_t n = s.points.size();
    const std::string ends = c == EndCondition::Natural  ? "natural ends (p'' = 0 at both ends)"
                             : c == EndCondition::Closed ? "closed into a loop, C2 at the seam too"
                             : c == EndCondition::NotAKnot
                                 ? "not-a-knot ends (the first two and the last two segments are one cubic each)"
                                 : "clamped ends, tangents " + spoken_point(s.ends.start_tangent) + " and " +
                                       spoken_point(s.ends.end_tangent);
    const char* params = !s.params.empty()                                  ? "explicit parameters"
                         : s.parameterization == Parameterization::ChordLength ? "chord-length parameters"
                                                                               : "uniform parameters";
    const std::size_t segments = c == EndCondition::Closed ? n : n - std::min<std::size_t>(n, 1);
    return "Natural cubic spline through " + counted(n, "data point") + " at " + params + ", " + ends + ": " +
           counted(segments, "cubic segment") + " from one linear system of " + counted(n, "equation") +
           ". It is C2 everywhere, and every point moves the whole curve (no local control).";
}

// [SECTION] Hermite

std::string describe_family(const state::HermiteScene<P>& s, const Demo& demo) {
    const std::size_t n = s.points.size();
    std::string out = "Hermite spline: " + counted(n > 0 ? n - 1 : 0, "cubic segment") +
                      ", each fixed by its two end points and their tangents.";
    const std::size_t shown = std::min<std::size_t>(s.tangents.size(), 4);
    if (shown > 0) {
        out += " Tangents";
        for (std::size_t i = 0; i < shown; ++i)
            out += std::string(i ? ", m" : " m") + std::to_string(i) + " " + spoken_point(s.tangents[i]);
        out += shown < s.tangents.size() ? ", and more." : ".";
    }
    double t = 0.0;
    const auto curve = demo.inspected_curve();
    if (curve && parameter_value(demo, &t))
        out += " At t = " + spoken_number(t) + " the velocity p'(t) is " + spoken_point(curve->evaluate(t).first) + ".";
    return out;
}

// [SECTION] subdivision

std::string describe_family(const state::SubdivisionScene<P>& s, const Demo&) {
    const SubdivisionRule& r = s.rule;
    std::string rule = scheme_name(r.scheme);
    if (r.scheme == SubdivisionScheme::four_point) rule += " (tension w = " + number_text(r.tension) + ")";
    if (r.scheme == SubdivisionScheme::lane_riesenfeld) rule += " of degree " + std::to_string(r.degree);
    std::size_t count = s.points.size();
    if (count < minimum_points(r, s.closed)) return {};
    for (int level = 0; level < s.levels; ++level) count = refined_count(r, s.closed, count);
    // The limit's smoothness: Chaikin is the quadratic B-spline (C1), the
    // cubic rule the cubic one (C2), Lane-Riesenfeld of degree d C(d-1), and
    // the four-point scheme is C1 for 0 < w < (sqrt 5 - 1)/8, the polygon at w = 0.
    const int smooth = r.scheme == SubdivisionScheme::chaikin         ? 1
                       : r.scheme == SubdivisionScheme::cubic_bspline ? 2
                       : r.scheme == SubdivisionScheme::lane_riesenfeld ? r.degree - 1
                       : r.tension > 0                                  ? 1
                                                                        : 0;
    return capitalised(rule) + " subdivision of " + (s.closed ? "a closed" : "an open") + " polygon of " +
           counted(s.points.size(), "point") + ": after " + counted(std::size_t(s.levels), "level") + " it has " +
           counted(count, "point") + ". " +
           (is_interpolating(r) ? "The scheme is interpolating: every level keeps the original points."
                                : "The scheme is approximating: the curve cuts inside the polygon.") +
           " The limit curve is C" + std::to_string(smooth) + ".";
}

template <class Scene>
std::string describe_family(const Scene&, const Demo&) {
    return {};  // Bezier and Lagrange say it themselves (describe_scene)
}

}  // namespace

std::string degree_word(int degree) {
    static const char* names[] = {"constant", "linear", "quadratic", "cubic", "quartic", "quintic"};
    return degree >= 0 && degree <= 5 ? names[degree] : "degree " + std::to_string(degree);
}

std::string knot_continuity(int degree, int multiplicity) {
    const int k = degree - multiplicity;
    return k < 0 ? "C−1 (a break)" : "C" + std::to_string(k);
}

bool parameter_value(const Demo& demo, double* value) {
    const Control* t = demo.parameter_control();
    if (!t || !t->get) return false;
    *value = t->get();
    return std::isfinite(*value);
}

std::string describe_curve_family(const std::string& demo_id, const Demo& demo) {
    if (!state::is_curve_demo(demo_id)) return {};
    const auto scene = state::parse_curve_scene<P>({demo_id, demo.save()}, state::presentation_fields(demo_id));
    if (!scene) return {};
    return std::visit([&](const auto& s) { return describe_family(s, demo); }, scene.value());
}

}  // namespace splinelab::ui
