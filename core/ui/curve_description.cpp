// The describers of the curve families: the demo's saved fields read back as
// a state::CurveScene (the CLI's reader), then one overload per family says
// what the lecture would point at, with numbers from the math.
#include <algorithm>
#include <cmath>
#include <variant>

#include "description.hpp"
#include "i18n/translate.hpp"
#include "math/cardinal.hpp"
#include "math/knots.hpp"
#include "math/number_text.hpp"
#include "scene_description.hpp"
#include "state/curve_scene.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::tr;
using i18n::trc;
using i18n::trn;

namespace {

using P = glm::dvec2;

// "{count} knots" and the like, for a count inside a longer sentence.
std::string count_phrase(const char* singular, const char* plural, std::size_t n) {
    return format(trn(singular, plural, n), {{"count", n}});
}

std::string capitalised(std::string s) {
    if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = char(s[0] - 'a' + 'A');
    return s;
}

// [SECTION] B-splines and NURBS

// The distinct interior knots grouped by the continuity their multiplicity
// guarantees (C^(p-k); a rational curve or special points can be smoother):
// "the knots guarantee C2 at every interior knot (multiplicity 1)", or
// "... C2 at 4 knots (multiplicity 1), C0 at u = 0.5 (multiplicity 3)".
std::string interior_knots_sentence(const KnotVector& kv) {
    const std::vector<double> breaks = kv.interior_breakpoints();
    const int p = kv.degree();
    if (breaks.empty()) return tr("there is no interior knot");
    std::vector<std::pair<int, std::vector<double>>> by_multiplicity;  // in order of first appearance
    for (double u : breaks) {
        const int k = kv.multiplicity(u);
        auto it = std::find_if(by_multiplicity.begin(), by_multiplicity.end(), [k](const auto& g) { return g.first == k; });
        if (it == by_multiplicity.end()) by_multiplicity.push_back({k, {u}});
        else it->second.push_back(u);
    }
    // TRANSLATORS: part of a sentence, after a semicolon: {class} is the continuity (C2, C1, C0) that
    // the knots' {multiplicity} guarantees.
    if (by_multiplicity.size() == 1)
        return format(tr("the knots guarantee {class} at every interior knot (multiplicity {multiplicity})"),
                      {{"class", knot_continuity(p, by_multiplicity[0].first)}, {"multiplicity", by_multiplicity[0].first}});
    std::vector<std::string> groups;
    for (const auto& [k, values] : by_multiplicity) {
        std::string where;
        if (values.size() > 3) where = count_phrase("{count} knot", "{count} knots", values.size());
        else {
            std::vector<std::string> numbers;
            for (double v : values) numbers.push_back(number_text(v));
            where = "u = " + listed(numbers);
        }
        // TRANSLATORS: {knots} is "{count} knots" or knot values "u = 0.25, 0.5".
        groups.push_back(format(tr("{class} at {knots} (multiplicity {multiplicity})"),
                                {{"class", knot_continuity(p, k)}, {"knots", where}, {"multiplicity", k}}));
    }
    // TRANSLATORS: part of a sentence; {groups} lists continuity classes at knots, "C2 at 4 knots
    // (multiplicity 1), C0 at u = 0.5 (multiplicity 3)".
    return format(tr("the knots guarantee {groups}"), {{"groups", listed(groups)}});
}

std::string describe_family(const state::BSplineScene<P>& s, const Demo& demo) {
    const auto curve = state::make_bspline(s);
    if (!curve) return {};
    const KnotVector& kv = curve->knots();
    const int p = s.degree;
    const std::size_t n = s.points.size();
    const char* knot_vector = s.closed ? tr("a uniform (periodic) knot vector")
                              : s.knot_mode == state::KnotMode::Uniform     ? tr("a uniform knot vector")
                              : s.knot_mode == state::KnotMode::OpenUniform ? tr("an open-uniform (clamped) knot vector")
                                                                            : tr("a custom knot vector");
    // TRANSLATORS: {degree_word} is "cubic", "quadratic", … or "degree 7".
    const std::string name = format(s.rational ? tr("{degree_word} NURBS curve") : tr("{degree_word} B-spline"),
                                    {{"degree_word", degree_word(p)}});
    // TRANSLATORS: {curve} is "cubic B-spline" or "cubic NURBS curve", {knot_vector} e.g. "an open-uniform
    // (clamped) knot vector", {knots} "{count} knots", {segments} "{count} polynomial segments", {interior}
    // what the interior knots guarantee ("the knots guarantee C2 at every interior knot (multiplicity 1)").
    const char* text = s.closed ? tr("{curve} of degree {degree}, closed, on {knot_vector} of {knots}, domain [{begin}, "
                                     "{end}]: {segments}; {interior}.")
                                : tr("{curve} of degree {degree} on {knot_vector} of {knots}, domain [{begin}, {end}]: "
                                     "{segments}; {interior}.");
    std::string out = capitalised(format(
        text, {{"curve", name},
               {"degree", p},
               {"knot_vector", knot_vector},
               {"knots", count_phrase("{count} knot", "{count} knots", kv.size())},
               {"begin", spoken_number(kv.domain_begin())},
               {"end", spoken_number(kv.domain_end())},
               {"segments", count_phrase("{count} polynomial segment", "{count} polynomial segments",
                                         kv.interior_breakpoints().size() + 1)},
               {"interior", interior_knots_sentence(kv)}}));
    if (!s.closed && s.knot_mode != state::KnotMode::Uniform && kv.multiplicity(kv.domain_begin()) == p + 1 &&
        kv.multiplicity(kv.domain_end()) == p + 1)
        out += " " + format(tr("It starts at P0 and ends at P{last}."), {{"last", n - 1}});
    if (s.rational && !s.weights.empty()) {
        const auto lo = std::min_element(s.weights.begin(), s.weights.end());
        const auto hi = std::max_element(s.weights.begin(), s.weights.end());
        // TRANSLATORS: {low} and {high} are weights, of the points P{low_index} and P{high_index}.
        out += " " + (*lo == *hi ? format(tr("Every weight is {weight}, so it is the plain B-spline."),
                                          {{"weight", spoken_number(*lo)}})
                                 : format(tr("Weights from {low} (P{low_index}) to {high} (P{high_index}): a heavier "
                                             "point pulls the curve towards it."),
                                          {{"low", spoken_number(*lo)},
                                           {"low_index", std::size_t(lo - s.weights.begin())},
                                           {"high", spoken_number(*hi)},
                                           {"high_index", std::size_t(hi - s.weights.begin())}}));
    }
    double u = 0.0;
    if (parameter_value(demo, &u)) {
        // Local control: on span i only P(i-p) .. P(i) are non-zero, wrapping
        // past the last point of a closed curve.
        const std::size_t first = kv.find_span(u) - std::size_t(p);
        const std::size_t count = std::size_t(p) + 1;
        // TRANSLATORS: local control: only the points P{first} to P{last} act near u; p is the degree.
        out += " " + format(trn("Near u = {u} only P{first} to P{last} act (p + 1 = {count} point).",
                                "Near u = {u} only P{first} to P{last} act (p + 1 = {count} points).", count),
                            {{"u", spoken_number(u)}, {"first", first % n}, {"last", (first + count - 1) % n}, {"count", count}});
    }
    return out;
}

// [SECTION] cardinal and Catmull-Rom

std::string describe_family(const state::CardinalScene<P>& s, const Demo&) {
    const CardinalOptions& o = s.options;
    const double a = o.alpha;
    const std::string spacing = a == alpha_uniform       ? std::string(tr("uniform knots (α = 0)"))
                                : a == alpha_centripetal ? std::string(tr("centripetal knots (α = 0.5)"))
                                : a == alpha_chordal     ? std::string(tr("chordal knots (α = 1)"))
                                                         : format(tr("knots spaced by α = {alpha}"), {{"alpha", number_text(a)}});
    const bool catmull_rom = o.tension == 0.5;
    // TRANSLATORS: {spline} is "Catmull-Rom spline" or "Cardinal spline", {spacing} the knots' spacing
    // ("centripetal knots (α = 0.5)").
    std::string out = format(o.closed ? tr("{spline} (tension s = {tension}) on {spacing}, through every data point, "
                                           "closed into a loop.")
                                      : tr("{spline} (tension s = {tension}) on {spacing}, through every data point."),
                             {{"spline", catmull_rom ? tr("Catmull-Rom spline") : tr("Cardinal spline")},
                              {"tension", spoken_number(o.tension)},
                              {"spacing", spacing}});
    if (!o.closed) {
        static const char* ends[] = {N_("At the ends the end points only steer the end tangents."),
                                     N_("At the ends the end points are duplicated as phantoms."),
                                     N_("At the ends the end points are reflected as phantoms.")};
        out += std::string(" ") + tr(ends[int(o.end_mode)]);
    }
    const bool barry_goldman = a > 0 && o.tangent_rule == TangentRule::BarryGoldman;
    out += std::string(" ") +
           (o.tension == 0   ? tr("The tangent at Pᵢ is zero (s = 0), so the curve stops at every point.")
            : barry_goldman ? tr("The tangent at Pᵢ is the Barry-Goldman tangent over the knots, scaled by the tension.")
                            : tr("The tangent at Pᵢ is the chord Pᵢ₋₁ to Pᵢ₊₁ over its knot interval, scaled by the "
                                 "tension."));
    if (a > 0 && s.points.size() >= 2) {
        const std::vector<double> t = cardinal_knots(s.points, a, o.closed);
        double lo = INFINITY, hi = 0;
        for (std::size_t i = 1; i < t.size(); ++i) lo = std::min(lo, t[i] - t[i - 1]), hi = std::max(hi, t[i] - t[i - 1]);
        out += " " + format(tr("Knot intervals |Pᵢ₊₁ − Pᵢ|^α run from {low} to {high}."),
                            {{"low", spoken_number(lo)}, {"high", spoken_number(hi)}});
    }
    return out;
}

// [SECTION] natural cubic splines

std::string describe_family(const state::NaturalCubicScene<P>& s, const Demo&) {
    const EndCondition c = s.ends.condition;
    const std::size_t n = s.points.size();
    const std::string ends =
        c == EndCondition::Natural    ? std::string(tr("natural ends (p'' = 0 at both ends)"))
        : c == EndCondition::Closed   ? std::string(tr("closed into a loop, C2 at the seam too"))
        : c == EndCondition::NotAKnot ? std::string(tr("not-a-knot ends (the first two and the last two segments are "
                                                       "one cubic each)"))
                                      : format(tr("clamped ends, tangents {start} and {end}"),
                                               {{"start", spoken_point(s.ends.start_tangent)}, {"end", spoken_point(s.ends.end_tangent)}});
    const char* params = !s.params.empty()                                     ? tr("explicit parameters")
                         : s.parameterization == Parameterization::ChordLength ? tr("chord-length parameters")
                                                                               : tr("uniform parameters");
    const std::size_t segments = c == EndCondition::Closed ? n : n - std::min<std::size_t>(n, 1);
    // TRANSLATORS: {points} is "{count} data points", {parameters} e.g. "chord-length parameters", {ends}
    // the end condition ("natural ends (p'' = 0 at both ends)"), {segments} "{count} cubic segments",
    // {equations} "{count} equations".
    return format(tr("Natural cubic spline through {points} at {parameters}, {ends}: {segments} from one linear "
                     "system of {equations}."),
                  {{"points", count_phrase("{count} data point", "{count} data points", n)},
                   {"parameters", params},
                   {"ends", ends},
                   {"segments", count_phrase("{count} cubic segment", "{count} cubic segments", segments)},
                   {"equations", count_phrase("{count} equation", "{count} equations", n)}}) +
           " " + tr("It is C2 everywhere, and every point moves the whole curve (no local control).");
}

// [SECTION] Hermite

std::string describe_family(const state::HermiteScene<P>& s, const Demo& demo) {
    const std::size_t n = s.points.size();
    const std::size_t segments = n > 0 ? n - 1 : 0;
    std::string out = format(trn("Hermite spline: {count} cubic segment, each fixed by its two end points and their tangents.",
                                 "Hermite spline: {count} cubic segments, each fixed by its two end points and their tangents.",
                                 segments),
                             {{"count", segments}});
    const std::size_t shown = std::min<std::size_t>(s.tangents.size(), 4);
    if (shown > 0) {
        std::vector<std::string> tangents;
        for (std::size_t i = 0; i < shown; ++i) tangents.push_back("m" + std::to_string(i) + " " + spoken_point(s.tangents[i]));
        // TRANSLATORS: {tangents} lists tangents by name and value: "m0 (1.00, 0.00), m1 (0.50, 0.50)".
        out += " " + format(shown < s.tangents.size() ? tr("Tangents {tangents}, and more.") : tr("Tangents {tangents}."),
                            {{"tangents", listed(tangents)}});
    }
    double t = 0.0;
    const auto curve = demo.inspected_curve();
    if (curve && parameter_value(demo, &t))
        out += " " + format(tr("At t = {t} the velocity p'(t) is {velocity}."),
                            {{"t", spoken_number(t)}, {"velocity", spoken_point(curve->evaluate(t).first)}});
    return out;
}

// [SECTION] subdivision

std::string describe_family(const state::SubdivisionScene<P>& s, const Demo&) {
    const SubdivisionRule& r = s.rule;
    // TRANSLATORS: names of subdivision schemes, at the start of "{rule} subdivision of …".
    std::string rule = r.scheme == SubdivisionScheme::chaikin         ? std::string(tr("Chaikin"))
                       : r.scheme == SubdivisionScheme::cubic_bspline ? std::string(tr("cubic B-spline"))
                       : r.scheme == SubdivisionScheme::four_point
                           ? format(tr("four-point (tension w = {tension})"), {{"tension", number_text(r.tension)}})
                           : format(tr("Lane-Riesenfeld of degree {degree}"), {{"degree", r.degree}});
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
    // TRANSLATORS: {rule} is the scheme ("Chaikin"), {points} "{count} points" before, {levels} "{count}
    // levels" of refinement, {result} "{count} points" after.
    const char* text = s.closed ? tr("{rule} subdivision of a closed polygon of {points}: after {levels} it has {result}.")
                                : tr("{rule} subdivision of an open polygon of {points}: after {levels} it has {result}.");
    return capitalised(format(text, {{"rule", rule},
                                     {"points", count_phrase("{count} point", "{count} points", s.points.size())},
                                     {"levels", count_phrase("{count} level", "{count} levels", std::size_t(s.levels))},
                                     {"result", count_phrase("{count} point", "{count} points", count)}})) +
           " " +
           (is_interpolating(r) ? tr("The scheme is interpolating: every level keeps the original points.")
                                : tr("The scheme is approximating: the curve cuts inside the polygon.")) +
           " " + format(tr("The limit curve is C{smoothness}."), {{"smoothness", smooth}});
}

template <class Scene>
std::string describe_family(const Scene&, const Demo&) {
    return {};  // Bezier and Lagrange say it themselves (describe_scene)
}

}  // namespace

std::string degree_word(int degree) {
    // TRANSLATORS: a curve's degree as a word, inside a name ("cubic B-spline").
    static const char* names[] = {NC_("degree", "constant"), NC_("degree", "linear"), NC_("degree", "quadratic"),
                                  NC_("degree", "cubic"), NC_("degree", "quartic"), NC_("degree", "quintic")};
    return degree >= 0 && degree <= 5 ? std::string(trc("degree", names[degree]))
                                      : format(tr("degree {degree}"), {{"degree", degree}});
}

std::string knot_continuity(int degree, int multiplicity) {
    const int k = degree - multiplicity;
    // TRANSLATORS: the continuity class C−1: the curve breaks at the knot.
    return k < 0 ? std::string(tr("C−1 (a break)")) : "C" + std::to_string(k);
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
