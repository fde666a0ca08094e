#include "lagrange.hpp"

#include "i18n/translate.hpp"

namespace splinelab::state {
namespace {

const std::vector<std::pair<const char*, NodeSpacing>> kNodes = {
    {"equispaced", NodeSpacing::Equispaced}, {"chebyshev", NodeSpacing::Chebyshev},
    {"chord-length", NodeSpacing::ChordLength}};

}  // namespace

template <class P>
Result<LagrangeScene<P>> parse_lagrange(const Json& d) {
    LagrangeScene<P> s;
    SPLINELAB_TRY(points, read_points<P>(d, "points", limits::kMaxCoordinate, limits::kMaxPolynomialPoints));
    SPLINELAB_TRY(nodes, read_choice(d, "nodes", NodeSpacing::Equispaced, kNodes));
    SPLINELAB_TRY(params, optional_parameters(d, "params"));
    if (!params.empty() && params.size() != points.size())
        return make_error(ErrorCode::invalid, "params", N_("\"params\" must have one entry per point ({points}), got {got}"),
                          {{"points", std::to_string(points.size())}, {"got", std::to_string(params.size())}});
    s.points = std::move(points);
    s.nodes = nodes;
    s.params = std::move(params);
    return s;
}

template <class P>
Json write_fields(const LagrangeScene<P>& s) {
    Json j = {{"points", write_points(s.points)}, {"nodes", choice_name(s.nodes, kNodes)}};
    if (!s.params.empty()) j["params"] = s.params;
    return j;
}

template <class P>
Result<LagrangeCurve<P>> make_lagrange(const LagrangeScene<P>& s) {
    if (!s.params.empty()) {
        if (s.params.size() != s.points.size())
            return make_error(ErrorCode::invalid, {}, N_("\"params\" must have one entry per point ({points}), got {got}"),
                              {{"points", std::to_string(s.points.size())}, {"got", std::to_string(s.params.size())}});
        return LagrangeCurve<P>::from_points(s.points, s.params);
    }
    return LagrangeCurve<P>::from_points(s.points, s.nodes);
}

template <class P>
Result<PiecewiseCurve<P>> build_piecewise(const LagrangeScene<P>& s) {
    SPLINELAB_TRY(curve, make_lagrange(s));
    return piecewise_from(curve);
}

template <class P>
Result<std::vector<double>> parameters_of(const LagrangeScene<P>& s) {
    SPLINELAB_TRY(curve, make_lagrange(s));
    return curve.params();
}

double runge_function(double x) { return 1.0 / (1.0 + 25.0 * x * x); }

std::vector<glm::dvec2> runge_samples(std::size_t count, NodeSpacing spacing) {
    const auto t = spacing == NodeSpacing::Chebyshev ? chebyshev_nodes(count) : equispaced_nodes(count);
    std::vector<glm::dvec2> pts;
    for (double ti : t) pts.push_back({2.0 * ti - 1.0, runge_function(2.0 * ti - 1.0)});
    return pts;
}

Result<bool> check_runge(const Json& fields, std::size_t points, bool has_params) {
    SPLINELAB_TRY(runge, read_bool(fields, "runge", false));
    if (!runge) return false;
    if (has_params)
        return make_error(ErrorCode::invalid, N_("\"runge\": true samples f at the \"nodes\", so \"params\" must be absent"),
                          "runge");
    const std::size_t n = points;
    if (n < 2 || n > limits::kMaxRungeSamples)
        return make_error(ErrorCode::out_of_range, "runge",
                          N_("\"runge\": true needs 2 to {high} \"points\" (the number of samples), got {got}"),
                          {{"high", std::to_string(limits::kMaxRungeSamples)}, {"got", std::to_string(n)}});
    return true;
}

Result<bool> read_runge(const Json& fields, LagrangeScene<glm::dvec2>& scene) {
    SPLINELAB_TRY(runge, check_runge(fields, scene.points.size(), !scene.params.empty()));
    if (runge) scene.points = runge_samples(scene.points.size(), scene.nodes);
    return runge;
}

#define SPLINELAB_INSTANTIATE(P)                                                  \
    template Result<LagrangeScene<P>> parse_lagrange(const Json&);                \
    template Json write_fields(const LagrangeScene<P>&);                          \
    template Result<LagrangeCurve<P>> make_lagrange(const LagrangeScene<P>&);     \
    template Result<PiecewiseCurve<P>> build_piecewise(const LagrangeScene<P>&);  \
    template Result<std::vector<double>> parameters_of(const LagrangeScene<P>&);
SPLINELAB_INSTANTIATE(glm::dvec2)
SPLINELAB_INSTANTIATE(glm::dvec3)

}  // namespace splinelab::state
