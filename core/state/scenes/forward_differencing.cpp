#include "forward_differencing.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "i18n/translate.hpp"
#include "state/overlay_names.hpp"
#include "state/curve_scene.hpp"

namespace splinelab::state {
namespace {

const std::vector<std::pair<const char*, Precision>> kPrecisions = {{"double", Precision::Double},
                                                                     {"float", Precision::Float}};

}  // namespace

Result<ForwardDifferencingScene> read_forward_differencing(const Json& fields) {
    std::vector<std::string> known = {"points", "steps", "precision"};
    known.insert(known.end(), kCommonFields.begin(), kCommonFields.end());
    if (auto ok = check_known_fields(fields, known); !ok) return ok.failure();
    if (auto ok = check_overlays("forward-differencing", fields); !ok) return ok.failure();
    auto points = read_points<glm::dvec2>(fields, "points");
    if (!points) return points.failure();
    if (points->size() != 4)
        return make_error(ErrorCode::out_of_range, "points",
                          N_("\"points\" must hold exactly 4 control points (one cubic segment), got {got}"),
                          {{"got", std::to_string(points->size())}});
    auto steps = read_int(fields, "steps", 10, 1, limits::kMaxForwardSteps);
    if (!steps) return steps.failure();
    auto precision = read_choice(fields, "precision", Precision::Double, kPrecisions);
    if (!precision) return precision.failure();
    auto t = read_number(fields, "t", 0.0, 0.0, 1.0);
    if (!t) return t.failure();
    ForwardDifferencingScene s;
    std::copy(points->begin(), points->end(), s.points.begin());
    s.steps = steps.value();
    s.precision = precision.value();
    s.step = static_cast<int>(std::lround(t.value() * s.steps));
    const auto cubic = CubicPowerBasis<glm::dvec2>::from_bezier(s.points);
    if (auto fd = PrecisionForwardDifferencer::create(cubic, std::size_t(s.steps), s.precision); !fd)
        return fd.failure();
    return s;
}

Json write_forward_differencing(const ForwardDifferencingScene& s) {
    return {{"points", write_points(std::vector<glm::dvec2>(s.points.begin(), s.points.end()))},
            {"steps", s.steps},
            {"precision", choice_name(s.precision, kPrecisions)},
            {"t", double(s.step) / double(s.steps)}};
}

}  // namespace splinelab::state
