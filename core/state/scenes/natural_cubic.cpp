#include "natural_cubic.hpp"

#include "i18n/translate.hpp"

namespace splinelab::state {
namespace {

const std::vector<std::pair<const char*, EndCondition>> kBoundaries = {
    {"natural", EndCondition::Natural}, {"clamped", EndCondition::Clamped}, {"closed", EndCondition::Closed},
    {"not-a-knot", EndCondition::NotAKnot}};
const std::vector<std::pair<const char*, Parameterization>> kParameterizations = {
    {"uniform", Parameterization::Uniform}, {"chord-length", Parameterization::ChordLength}};

}  // namespace

template <class P>
Result<NaturalCubicScene<P>> parse_natural_cubic(const Json& d, EndCondition default_boundary,
                                                           std::size_t max_points) {
    NaturalCubicScene<P> s;
    SPLINELAB_TRY(points, read_points<P>(d, "points", limits::kMaxCoordinate, max_points));
    SPLINELAB_TRY(boundary, read_choice(d, "boundary", default_boundary, kBoundaries));
    SPLINELAB_TRY(param, read_choice(d, "parameterization", Parameterization::Uniform, kParameterizations));
    SPLINELAB_TRY(params, optional_parameters(d, "params", following_count(max_points)));
    s.points = std::move(points);
    s.ends.condition = boundary;
    s.parameterization = param;
    s.params = std::move(params);
    if (d.contains("end_tangents")) {
        SPLINELAB_TRY(t, read_points<P>(d, "end_tangents", limits::kMaxTangent));
        if (t.size() != 2) return make_error(ErrorCode::invalid, N_("\"end_tangents\" must hold two vectors: [start, end]"));
        s.ends.start_tangent = t[0];
        s.ends.end_tangent = t[1];
    } else if (boundary == EndCondition::Clamped) {
        return make_error(ErrorCode::invalid, N_("\"boundary\": \"clamped\" needs \"end_tangents\": [[start], [end]]"));
    }
    // One parameter per point, and one more for the seam of a closed curve.
    const bool closed = boundary == EndCondition::Closed;
    const std::size_t want = s.points.size() + (closed ? 1 : 0);
    if (!s.params.empty() && s.params.size() != want)
        return make_error(ErrorCode::out_of_range, "params",
                          closed ? N_("\"params\" must have {count} entries (one per point plus the closing seam), got {got}")
                                 : N_("\"params\" must have {count} entries (one per point), got {got}"),
                          {{"count", std::to_string(want)}, {"got", std::to_string(s.params.size())}});
    return s;
}

template <class P>
Json write_fields(const NaturalCubicScene<P>& s) {
    Json j = {{"points", write_points(s.points)},
              {"boundary", choice_name(s.ends.condition, kBoundaries)},
              {"parameterization", choice_name(s.parameterization, kParameterizations)}};
    if (s.ends.condition == EndCondition::Clamped)
        j["end_tangents"] = write_points(std::vector<P>{s.ends.start_tangent, s.ends.end_tangent});
    if (!s.params.empty()) j["params"] = s.params;
    return j;
}

template <class P>
Result<HermiteSpline<P>> make_natural_cubic(const NaturalCubicScene<P>& s) {
    if (!s.params.empty()) return natural_cubic_spline(s.points, s.params, s.ends);
    return natural_cubic_spline(s.points, s.parameterization, s.ends);
}

template <class P>
Result<PiecewiseCurve<P>> build_piecewise(const NaturalCubicScene<P>& s) {
    SPLINELAB_TRY(curve, make_natural_cubic(s));
    return piecewise_from(std::move(curve), s.ends.condition == EndCondition::Closed);
}

template <class P>
Result<std::vector<double>> parameters_of(const NaturalCubicScene<P>& s) {
    SPLINELAB_TRY(curve, make_natural_cubic(s));
    return curve.params();
}

#define SPLINELAB_INSTANTIATE(P)                                                                 \
    template Result<NaturalCubicScene<P>> parse_natural_cubic(const Json&, EndCondition, std::size_t);        \
    template Json write_fields(const NaturalCubicScene<P>&);                                     \
    template Result<HermiteSpline<P>> make_natural_cubic(const NaturalCubicScene<P>&);           \
    template Result<PiecewiseCurve<P>> build_piecewise(const NaturalCubicScene<P>&);             \
    template Result<std::vector<double>> parameters_of(const NaturalCubicScene<P>&);
SPLINELAB_INSTANTIATE(glm::dvec2)
SPLINELAB_INSTANTIATE(glm::dvec3)

}  // namespace splinelab::state
