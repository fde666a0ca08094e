#include "subdivision.hpp"

namespace splinelab::state {
namespace {

const std::vector<std::pair<const char*, SubdivisionScheme>> kSchemes = {
    {"chaikin", SubdivisionScheme::chaikin}, {"cubic-bspline", SubdivisionScheme::cubic_bspline},
    {"four-point", SubdivisionScheme::four_point}, {"lane-riesenfeld", SubdivisionScheme::lane_riesenfeld}};

}  // namespace

void normalize_rule(SubdivisionRule& rule) {
    if (rule.scheme == SubdivisionScheme::chaikin) rule.degree = 2;
    else if (rule.scheme != SubdivisionScheme::lane_riesenfeld) rule.degree = 3;
    if (rule.scheme != SubdivisionScheme::four_point) rule.tension = 1.0 / 16.0;
}

template <class P>
Result<SubdivisionScene<P>> parse_subdivision(const Json& d, std::size_t max_points) {
    SubdivisionScene<P> s;
    SPLINELAB_TRY(points, read_points<P>(d, "points", limits::kMaxCoordinate, max_points));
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
    return s;
}

template <class P>
Json write_fields(const SubdivisionScene<P>& s) {
    Json j = {{"points", write_points(s.points)},
              {"scheme", choice_name(s.rule.scheme, kSchemes)},
              {"levels", s.levels},
              {"closed", s.closed}};
    if (s.rule.scheme == SubdivisionScheme::lane_riesenfeld) j["degree"] = s.rule.degree;
    if (s.rule.scheme == SubdivisionScheme::four_point) j["tension"] = s.rule.tension;
    return j;
}

template <class P>
Result<std::vector<P>> refine_subdivision_scene(const SubdivisionScene<P>& s) {
    SPLINELAB_TRY(curve, SubdivisionCurve<P>::create(s.points, s.closed, s.rule));
    return curve.refined(s.levels);
}

template <class P>
Result<std::vector<P>> refine_subdivision_scene(SubdivisionScene<P>&& s) {
    SPLINELAB_TRY(curve, SubdivisionCurve<P>::create(std::move(s.points), s.closed, s.rule));
    return std::move(curve).refined(s.levels);
}

template <class P>
Result<PiecewiseCurve<P>> build_piecewise(const SubdivisionScene<P>& s) {
    SPLINELAB_TRY(polygon, refine_subdivision_scene(s));
    return piecewise_polyline(polygon, s.closed);
}

#define SPLINELAB_INSTANTIATE(P)                                                          \
    template Result<SubdivisionScene<P>> parse_subdivision(const Json&, std::size_t);                  \
    template Json write_fields(const SubdivisionScene<P>&);                               \
    template Result<std::vector<P>> refine_subdivision_scene(const SubdivisionScene<P>&); \
    template Result<std::vector<P>> refine_subdivision_scene(SubdivisionScene<P>&&);      \
    template Result<PiecewiseCurve<P>> build_piecewise(const SubdivisionScene<P>&);
SPLINELAB_INSTANTIATE(glm::dvec2)
SPLINELAB_INSTANTIATE(glm::dvec3)

}  // namespace splinelab::state
