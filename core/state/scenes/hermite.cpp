#include "hermite.hpp"

#include "i18n/translate.hpp"

namespace splinelab::state {

template <class P>
Result<HermiteScene<P>> parse_hermite(const Json& d, std::size_t max_points) {
    HermiteScene<P> s;
    SPLINELAB_TRY(points, read_points<P>(d, "points", limits::kMaxCoordinate, max_points));
    SPLINELAB_TRY(tangents, read_points<P>(d, "tangents", limits::kMaxTangent, max_points));
    SPLINELAB_TRY(params, optional_parameters(d, "params", following_count(max_points)));
    if (tangents.size() != points.size())
        return make_error(ErrorCode::invalid, {}, N_("\"tangents\" must have one entry per point ({points}), got {got}"),
                          {{"points", std::to_string(points.size())}, {"got", std::to_string(tangents.size())}});
    // "params", when given, are tied to the points: one each, increasing.
    if (!params.empty() && params.size() != points.size())
        return make_error(ErrorCode::invalid, "params", N_("\"params\" must have one entry per point ({points}), got {got}"),
                          {{"points", std::to_string(points.size())}, {"got", std::to_string(params.size())}});
    for (std::size_t i = 1; i < params.size(); ++i)
        if (!(params[i] > params[i - 1]))
            return make_error(ErrorCode::invalid, "params",
                              N_("parameters must be strictly increasing: parameter[{index}] is not greater than parameter[{previous}]"),
                              {{"index", std::to_string(i)}, {"previous", std::to_string(i - 1)}});
    s.points = std::move(points);
    s.tangents = std::move(tangents);
    s.params = std::move(params);
    return s;
}

template <class P>
Json write_fields(const HermiteScene<P>& s) {
    Json j = {{"points", write_points(s.points)}, {"tangents", write_points(s.tangents)}};
    if (!s.params.empty()) j["params"] = s.params;
    return j;
}

template <class P>
Result<HermiteSpline<P>> make_hermite(const HermiteScene<P>& s) {
    if (!s.params.empty()) return HermiteSpline<P>::from_tangents(s.points, s.tangents, s.params);
    return HermiteSpline<P>::from_tangents(s.points, s.tangents);
}

template <class P>
Result<PiecewiseCurve<P>> build_piecewise(const HermiteScene<P>& s) {
    SPLINELAB_TRY(curve, make_hermite(s));
    return piecewise_from(std::move(curve));
}

template <class P>
Result<std::vector<double>> parameters_of(const HermiteScene<P>& s) {
    SPLINELAB_TRY(curve, make_hermite(s));
    return curve.params();
}

#define SPLINELAB_INSTANTIATE(P)                                                 \
    template Result<HermiteScene<P>> parse_hermite(const Json&, std::size_t);                 \
    template Json write_fields(const HermiteScene<P>&);                          \
    template Result<HermiteSpline<P>> make_hermite(const HermiteScene<P>&);      \
    template Result<PiecewiseCurve<P>> build_piecewise(const HermiteScene<P>&);  \
    template Result<std::vector<double>> parameters_of(const HermiteScene<P>&);
SPLINELAB_INSTANTIATE(glm::dvec2)
SPLINELAB_INSTANTIATE(glm::dvec3)

}  // namespace splinelab::state
