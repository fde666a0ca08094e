#include "knot_edits.hpp"

#include <algorithm>
#include <iterator>

#include "i18n/translate.hpp"
#include "math/bspline_refine.hpp"
#include "state/limits.hpp"

namespace splinelab::state {

template <class P>
Result<KnotVector> scene_knots(const BSplineScene<P>& s) {
    const std::size_t n = s.points.size();
    if (s.closed) {
        if (n < 3) return make_error(ErrorCode::invalid, N_("a closed curve needs at least 3 control points"));
        return KnotVector::uniform(s.degree, n + static_cast<std::size_t>(s.degree));
    }
    switch (s.knot_mode) {
        case KnotMode::Uniform: return KnotVector::uniform(s.degree, n);
        case KnotMode::OpenUniform: return KnotVector::open_uniform(s.degree, n);
        case KnotMode::Custom: break;
    }
    return KnotVector::from_values(s.knots, s.degree, n);
}

Result<BSplineScene<glm::dvec2>> insert_scene_knot(const BSplineScene<glm::dvec2>& s, double u) {
    if (s.closed) return make_error(ErrorCode::invalid, N_("a closed curve keeps its uniform knots; open it first"));
    if (s.points.size() >= limits::kMaxPoints) return make_error(ErrorCode::invalid, N_("the scene has the most points a state may hold"));
    SPLINELAB_TRY(kv, scene_knots(s));
    BSplineScene<glm::dvec2> out = s;
    out.knot_mode = KnotMode::Custom;
    if (s.weights.size() != s.points.size()) {  // not rational: the plain insertion, exactly
        SPLINELAB_TRY(curve, BSpline<glm::dvec2>::create(s.points, kv));
        SPLINELAB_TRY(refined, insert_knot(curve, u));
        out.points = refined.control();
        out.knots = refined.knots().values();
        return out;
    }
    std::vector<glm::dvec3> homogeneous;
    for (std::size_t i = 0; i < s.points.size(); ++i) homogeneous.emplace_back(s.weights[i] * s.points[i], s.weights[i]);
    SPLINELAB_TRY(curve, BSpline<glm::dvec3>::create(std::move(homogeneous), kv));
    SPLINELAB_TRY(refined, insert_knot(curve, u));
    out.points.clear();
    out.weights.clear();
    for (const glm::dvec3& q : refined.control()) {
        out.points.emplace_back(q.x / q.z, q.y / q.z);
        out.weights.push_back(q.z);
    }
    out.knots = refined.knots().values();
    return out;
}

std::vector<double> adapt_custom_knots(const std::vector<double>& old, int old_p, int p, std::size_t n) {
    const auto pu = static_cast<std::size_t>(p);
    if (n < pu + 1 || old.size() < 2 * static_cast<std::size_t>(old_p) + 2) return {};
    const double a = old[static_cast<std::size_t>(old_p)];
    const double b = old[old.size() - 1 - static_cast<std::size_t>(old_p)];
    std::vector<double> interior;
    for (double t : old) {
        if (!(t > a && t < b)) continue;
        const auto same = std::count(interior.begin(), interior.end(), t);
        if (same < p) interior.push_back(t);
    }
    const std::size_t need = n - pu - 1;
    while (interior.size() > need) {
        // Drop the knot with the closest neighbours: the densest place.
        std::size_t drop = 0;
        double best = 1e300;
        for (std::size_t i = 0; i < interior.size(); ++i) {
            const double lo = i > 0 ? interior[i - 1] : a, hi = i + 1 < interior.size() ? interior[i + 1] : b;
            if (hi - lo < best) { best = hi - lo; drop = i; }
        }
        interior.erase(interior.begin() + static_cast<std::ptrdiff_t>(drop));
    }
    while (interior.size() < need) {
        // Split the longest span in the middle.
        std::size_t at = 0;
        double best = -1.0, lo_best = a;
        for (std::size_t i = 0; i <= interior.size(); ++i) {
            const double lo = i > 0 ? interior[i - 1] : a, hi = i < interior.size() ? interior[i] : b;
            if (hi - lo > best) { best = hi - lo; at = i; lo_best = lo; }
        }
        interior.insert(interior.begin() + static_cast<std::ptrdiff_t>(at), lo_best + 0.5 * best);
    }
    std::vector<double> out(pu + 1, a);
    out.insert(out.end(), interior.begin(), interior.end());
    out.insert(out.end(), pu + 1, b);
    return out;
}

template Result<KnotVector> scene_knots(const BSplineScene<glm::dvec2>&);
template Result<KnotVector> scene_knots(const BSplineScene<glm::dvec3>&);

}  // namespace splinelab::state
