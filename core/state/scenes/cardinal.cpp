#include "cardinal.hpp"

namespace splinelab::state {
namespace {

const std::vector<std::pair<const char*, EndMode>> kEndModes = {
    {"tangent-guides", EndMode::TangentGuides}, {"duplicate", EndMode::Duplicate}, {"reflect", EndMode::Reflect}};
const std::vector<std::pair<const char*, TangentRule>> kTangentRules = {
    {"chord-difference", TangentRule::ChordDifference}, {"barry-goldman", TangentRule::BarryGoldman}};

}  // namespace

template <class P>
Result<CardinalScene<P>> parse_cardinal(const Json& d, std::size_t max_points) {
    CardinalScene<P> s;
    SPLINELAB_TRY(points, read_points<P>(d, "points", limits::kMaxCoordinate, max_points));
    SPLINELAB_TRY(tension,
                  read_number(d, "tension", 0.5, -limits::kMaxCardinalTension, limits::kMaxCardinalTension));
    SPLINELAB_TRY(alpha, read_number(d, "alpha", 0.0, 0.0, limits::kMaxAlpha));
    SPLINELAB_TRY(end, read_choice(d, "end", EndMode::Reflect, kEndModes));
    SPLINELAB_TRY(rule, read_choice(d, "tangent_rule", TangentRule::ChordDifference, kTangentRules));
    SPLINELAB_TRY(closed, read_bool(d, "closed", false));
    s.points = std::move(points);
    s.options = CardinalOptions{tension, alpha, end, closed, rule};
    return s;
}

template <class P>
Json write_fields(const CardinalScene<P>& s) {
    return {{"points", write_points(s.points)},
            {"tension", s.options.tension},
            {"alpha", s.options.alpha},
            {"end", choice_name(s.options.end_mode, kEndModes)},
            {"tangent_rule", choice_name(s.options.tangent_rule, kTangentRules)},
            {"closed", s.options.closed}};
}

template <class P>
Result<PiecewiseCurve<P>> build_piecewise(const CardinalScene<P>& s) {
    SPLINELAB_TRY(curve, cardinal_spline(s.points, s.options));
    return piecewise_from(std::move(curve), s.options.closed);
}

template <class P>
Result<std::vector<double>> parameters_of(const CardinalScene<P>& s) {
    SPLINELAB_TRY(curve, cardinal_spline(s.points, s.options));
    return curve.params();
}

#define SPLINELAB_INSTANTIATE(P)                                                  \
    template Result<CardinalScene<P>> parse_cardinal(const Json&, std::size_t);                \
    template Json write_fields(const CardinalScene<P>&);                          \
    template Result<PiecewiseCurve<P>> build_piecewise(const CardinalScene<P>&);  \
    template Result<std::vector<double>> parameters_of(const CardinalScene<P>&);
SPLINELAB_INSTANTIATE(glm::dvec2)
SPLINELAB_INSTANTIATE(glm::dvec3)

}  // namespace splinelab::state
