// The shape of the curve: whether a segment crosses itself (a loop, which a
// cubic makes when its control polygon folds back), and how many segments
// of non-zero length it has.
#include <cmath>

#include "check_kinds.hpp"
#include "curve_access.hpp"
#include "polyline_crossing.hpp"

namespace splinelab::exercise::checks {
namespace {

// Samples per segment for the crossing test: a loop narrower than 1/64 of
// its segment's parameter range is not seen.
constexpr std::size_t kLoopSamples = 64;

// The parameter where a polyline first crosses itself, or NaN.
double first_crossing(const std::vector<glm::dvec2>& points, const std::vector<double>& us, bool closed) {
    const std::size_t edge = first_crossing_edge(points, closed);
    return edge == kNoCrossing ? std::nan("") : us[edge];
}

template <class P>
void sample_piece(const PiecewiseCurve<P>& curve, std::size_t i, std::vector<glm::dvec2>& points,
                  std::vector<double>& us) {
    const CurvePiece<P>& piece = curve.piece(i);
    for (std::size_t k = 0; k <= kLoopSamples; ++k) {
        const double u = k == kLoopSamples ? piece.end
                                           : piece.begin + (piece.end - piece.begin) * double(k) / double(kLoopSamples);
        const glm::dvec3 p = as_3d(piece.evaluate(u).position);
        points.emplace_back(p.x, p.y);
        us.push_back(u);
    }
}

}  // namespace

template <class P>
Result<CheckResult> no_self_loop(const Json& c, const SceneParts& parts) {
    return with_curve<P>(c, parts, "no_self_loop", [&](const auto& curve, int) -> Result<CheckResult> {
        // A plane subdivision scene's refined polygon is one segment, as its
        // page draws it; in space each of its edges is a segment.
        const auto& slot = curve_slot<P>(parts);
        const bool polygon = std::is_same_v<P, glm::dvec2> && slot &&
                             std::holds_alternative<state::SubdivisionScene<P>>(slot->scene);
        const int segments = polygon ? 1 : int(curve.piece_count());
        int first = 1, last = segments;
        if (c.contains("segment")) {
            SPLINELAB_TRY(segment, required_index(c, "segment", 1, segments));
            first = last = segment;
        }
        CheckResult r;
        std::vector<int> looping;
        double where = 0.0;
        std::vector<glm::dvec2> points;
        std::vector<double> us;
        for (int s = first; s <= last; ++s) {
            points.clear();
            us.clear();
            if (polygon) {
                // The refined polygon is one segment: its own vertices.
                for (std::size_t i = 0; i < curve.piece_count(); ++i) {
                    const glm::dvec3 p = as_3d(curve.piece(i).evaluate(curve.piece(i).begin).position);
                    points.emplace_back(p.x, p.y);
                    us.push_back(curve.piece(i).begin);
                }
                const glm::dvec3 p = as_3d(curve.position(curve.end()));
                points.emplace_back(p.x, p.y);
                us.push_back(curve.end());
            } else {
                sample_piece(curve, std::size_t(s - 1), points, us);
            }
            const double u = first_crossing(points, us, polygon && curve.closed());
            if (std::isnan(u)) continue;
            if (looping.empty()) where = u;
            looping.push_back(s);
        }
        r.pass = looping.empty();
        r.measured = double(looping.size());
        r.measured_text = std::to_string(looping.size());
        if (r.pass) {
            r.feedback = first == last && segments > 1
                             ? say(N_("Segment {segment} does not cross itself."), {{"segment", first}})
                             : say(N_("No segment of the curve crosses itself."), {});
        } else {
            const std::string u = short_number(where, 3);
            if (looping.size() == 1) {
                r.feedback = say(N_("Segment {segment} crosses itself (the first loop starts near u = {u}). A segment "
                                    "without a loop keeps its control polygon from folding back over itself."),
                                 {{"segment", looping[0]}, {"u", u}});
            } else {
                std::string list;
                for (std::size_t k = 0; k + 1 < looping.size(); ++k) list += (k == 0 ? "" : ", ") + std::to_string(looping[k]);
                // TRANSLATORS: {segments} is a list of segment numbers ("1, 2"), {last} the last one of them.
                r.feedback = say(N_("Segments {segments} and {last} cross themselves (the first loop starts near u = {u}). "
                                    "A segment without a loop keeps its control polygon from folding back over itself."),
                                 {{"segments", list}, {"last", looping.back()}, {"u", u}});
            }
        }
        return r;
    });
}

template <class P>
Result<double> segment_count_of(const Json& c, const SceneParts& parts) {
    return with_curve<P>(c, parts, "segment_count", [&](const auto& curve, int) -> Result<double> {
        std::vector<double> lengths;
        double total = 0.0;
        for (std::size_t i = 0; i < curve.piece_count(); ++i) {
            lengths.push_back(arc_length(piece_curve(curve, i), 1e-6));
            total += lengths.back();
        }
        // A piece shorter than this is a point: its control points coincide.
        const double point = 1e-12 * std::max(1.0, total);
        double count = 0.0;
        for (double l : lengths) count += l > point ? 1.0 : 0.0;
        return count;
    });
}

SPLINELAB_CURVE_KIND(Result<CheckResult>, no_self_loop);
SPLINELAB_CURVE_KIND(Result<double>, segment_count_of);

}  // namespace splinelab::exercise::checks
