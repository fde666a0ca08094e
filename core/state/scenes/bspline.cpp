#include "bspline.hpp"

#include "i18n/translate.hpp"
#include "math/nurbs.hpp"
#include "state/scenes/knot_edits.hpp"

namespace splinelab::state {
namespace {

const std::vector<std::pair<const char*, KnotMode>> kKnotModes = {
    {"uniform", KnotMode::Uniform}, {"open-uniform", KnotMode::OpenUniform}};

}  // namespace

template <class P>
Result<BSplineScene<P>> parse_bspline(const Json& d, bool rational, std::size_t max_points) {
    BSplineScene<P> s;
    s.rational = rational;
    SPLINELAB_TRY(points, read_points<P>(d, "points", limits::kMaxCoordinate, max_points));
    SPLINELAB_TRY(degree, read_int(d, "degree", rational ? 2 : 3, limits::kMinDegree, limits::kMaxDegree));
    SPLINELAB_TRY(closed, read_bool(d, "closed", false));
    s.points = std::move(points);
    s.degree = degree;
    s.closed = closed;
    if (d.contains("knots") && d["knots"].is_array()) {
        SPLINELAB_TRY(knots, read_parameters(d, "knots", following_count(max_points)));
        s.knot_mode = KnotMode::Custom;
        s.knots = std::move(knots);
    } else {
        SPLINELAB_TRY(mode, read_choice(d, "knots", KnotMode::OpenUniform, kKnotModes));
        s.knot_mode = mode;
    }
    if (rational && closed)
        return make_error(ErrorCode::invalid,
                          N_("\"closed\" NURBS curves are not available; use clamped knots (see the circle presets)"),
                          "closed");
    if (s.knot_mode == KnotMode::Custom)
        if (auto kv = KnotVector::from_values(s.knots, s.degree, s.points.size()); !kv)
            // TRANSLATORS: {reason} is what is wrong with the knot vector; "knots" is the field's name.
            return make_error(ErrorCode::bad_knots, "knots", N_("\"knots\": {reason}"), {{"reason", kv.error()}});
    if (rational) {
        if (d.contains("weights")) {
            SPLINELAB_TRY(w, read_numbers(d, "weights", limits::kMinWeight, limits::kMaxWeight, following_count(max_points)));
            s.weights = std::move(w);
        } else {
            s.weights.assign(s.points.size(), 1.0);
        }
        if (s.weights.size() != s.points.size())
            return make_error(ErrorCode::invalid, {}, N_("\"weights\" must have one entry per point ({points}), got {got}"),
                              {{"points", std::to_string(s.points.size())}, {"got", std::to_string(s.weights.size())}});
    }
    return s;
}

template <class P>
Json write_fields(const BSplineScene<P>& s) {
    Json j = {{"points", write_points(s.points)}, {"degree", s.degree}, {"closed", s.closed}};
    if (s.knot_mode == KnotMode::Custom) j["knots"] = s.knots;
    else j["knots"] = choice_name(s.knot_mode, kKnotModes);
    if (s.rational) j["weights"] = s.weights;
    return j;
}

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
Result<PiecewiseCurve<P>> build_piecewise(const BSplineScene<P>& s) {
    if (s.rational) {
        if constexpr (P::length() == 2) {
            if (s.closed) return make_error(ErrorCode::invalid, N_("closed NURBS curves are not supported; use open-uniform or custom knots"));
            SPLINELAB_TRY(kv, scene_knots(s));
            SPLINELAB_TRY(curve, NurbsCurve<P>::create(s.points, s.weights, std::move(kv)));
            return piecewise_from(std::move(curve));
        } else {
            return make_error(ErrorCode::invalid, N_("NURBS scenes are 2D"));
        }
    }
    SPLINELAB_TRY(curve, make_bspline(s));
    return piecewise_from(std::move(curve), s.closed);
}

template <class P>
Result<std::vector<double>> parameters_of(const BSplineScene<P>& s) {
    if (s.rational && s.knot_mode == KnotMode::Custom) return s.knots;
    // make_bspline reads the points, degree and knots, not the weights.
    SPLINELAB_TRY(curve, make_bspline(s));
    return curve.knots().values();
}

#define SPLINELAB_INSTANTIATE(P)                                                 \
    template Result<BSplineScene<P>> parse_bspline(const Json&, bool, std::size_t);           \
    template Json write_fields(const BSplineScene<P>&);                          \
    template Result<BSpline<P>> make_bspline(const BSplineScene<P>&);            \
    template Result<PiecewiseCurve<P>> build_piecewise(const BSplineScene<P>&);  \
    template Result<std::vector<double>> parameters_of(const BSplineScene<P>&);
SPLINELAB_INSTANTIATE(glm::dvec2)
SPLINELAB_INSTANTIATE(glm::dvec3)

}  // namespace splinelab::state
