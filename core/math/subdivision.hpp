// Subdivision curves: a control polygon plus a refinement rule, applied level
// after level, converges to a smooth curve. In 2D and 3D, open and closed.
//
// The rules (p = old points, one new polygon per level, twice as many points):
//   Chaikin corner cutting      q = 3/4 p_i + 1/4 p_(i+1),  r = 1/4 p_i + 3/4 p_(i+1)
//                               -> the uniform quadratic B-spline of the polygon.
//   Cubic B-spline rule         edge point   e_i = 1/2 (p_i + p_(i+1))
//                               vertex point v_i = 1/8 (p_(i-1) + 6 p_i + p_(i+1))
//                               -> the uniform cubic B-spline of the polygon.
//   Four-point (Dyn-Levin-Gregory), interpolating, tension w (1/16 by default):
//                               old points kept, e_i = (1/2 + w)(p_i + p_(i+1)) - w (p_(i-1) + p_(i+2)).
//                               C1 limit for 0 < w < (sqrt(5) - 1)/8; w = 0 is the polygon itself.
//   Lane-Riesenfeld of degree d double every point, then take d rounds of
//                               midpoint averages -> the uniform B-spline of degree d.
//                               d = 1 inserts midpoints, d = 2 is Chaikin, d = 3 the cubic rule.
//
// Edge points are the new points cut from an edge; vertex points are old
// points moved (or kept). Primal rules (cubic, four-point, odd Lane-Riesenfeld)
// alternate vertex, edge, vertex, ...; dual rules (Chaikin, even
// Lane-Riesenfeld) cut every output point from an edge, so they have no
// vertex points at all except the end points an open polygon keeps.
//
// Open polygons keep both end points at every level (as common teaching tools
// do), so the limit curve runs from the first point to the last:
//   Chaikin        the first and last point are kept, every edge is cut. This is
//                  Chaikin on the polygon with doubled end points, so the limit
//                  is the quadratic B-spline of (p0, p0, p1, ..., pn, pn): a
//                  straight piece from p0 to the midpoint of the first edge, then
//                  the ordinary quadratic B-spline.
//   Cubic          the end points are kept, interior vertices use the 1-6-1 rule.
//                  This is the rule on the polygon extended by the reflected
//                  phantoms 2 p0 - p1 and 2 pn - p(n-1), so the limit is the cubic
//                  B-spline of that extended polygon (end points interpolated,
//                  end tangents along the end edges, zero end curvature).
//   Four-point     the end edges use reflected phantoms 2 p0 - p1 and
//                  2 pn - p(n-1) in place of the missing neighbours.
//   Lane-Riesenfeld the end points are kept and the refined polygon of the
//                  doubled-and-averaged open polygon lies between them. This
//                  equals the Chaikin and cubic end rules for d = 2 and 3.
//                  For d >= 4 the limit is the degree-d B-spline of the polygon
//                  joined to the kept end points by pieces with no closed form.
#pragma once

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "result.hpp"

namespace splinelab {

enum class SubdivisionScheme { chaikin, cubic_bspline, four_point, lane_riesenfeld };

// Which rule to apply. degree is read by Lane-Riesenfeld only, tension by the
// four-point scheme only; the SubdivisionCurve factory checks both.
struct SubdivisionRule {
    SubdivisionScheme scheme = SubdivisionScheme::cubic_bspline;
    int degree = 3;
    double tension = 1.0 / 16.0;

    static SubdivisionRule chaikin() { return {SubdivisionScheme::chaikin, 2, 1.0 / 16.0}; }
    static SubdivisionRule cubic_bspline() { return {SubdivisionScheme::cubic_bspline, 3, 1.0 / 16.0}; }
    static SubdivisionRule four_point(double tension = 1.0 / 16.0) {
        return {SubdivisionScheme::four_point, 3, tension};
    }
    static SubdivisionRule lane_riesenfeld(int degree) {
        return {SubdivisionScheme::lane_riesenfeld, degree, 1.0 / 16.0};
    }
};

constexpr int min_lane_riesenfeld_degree = 1;
constexpr int max_lane_riesenfeld_degree = 7;
// Four-point tension w is accepted in [0, (sqrt(5) - 1)/8): the range with a
// continuous limit whose smoothness grows to C1 for w > 0.
constexpr double max_four_point_tension = 0.15450849718747371;  // (sqrt(5) - 1) / 8
constexpr int max_subdivision_levels = 12;
// No request may create more points than this (2^24, about 400 MB of dvec3):
// beyond it the allocation itself would abort the WebAssembly build.
constexpr std::size_t max_subdivision_points = std::size_t(1) << 24;
// Every rule's intermediate sums stay within 8 times the largest coordinate,
// and the four-point rule grows the polygon by at most 1 + 4w < 1.62 per
// level (1.62^12 < 400), so coordinates up to this refine without overflow.
constexpr double max_subdivision_coordinate = 1e300;

// "Chaikin", "cubic B-spline", "four-point", "Lane-Riesenfeld".
const char* scheme_name(SubdivisionScheme scheme);
// Open polygons need 2 points (Lane-Riesenfeld: degree + 1, one full span of
// its B-spline); closed polygons need 3.
std::size_t minimum_points(const SubdivisionRule& rule, bool closed);
// True when vertex points survive (cubic, four-point, odd Lane-Riesenfeld).
bool is_primal(const SubdivisionRule& rule);
// True when old points stay on every level and on the limit (four-point, and
// Lane-Riesenfeld of degree 1).
bool is_interpolating(const SubdivisionRule& rule);
// The number of points one level turns `count` points into.
std::size_t refined_count(const SubdivisionRule& rule, bool closed, std::size_t count);

template <class P>
struct SubdivisionLevel {
    std::vector<P> points;
    std::vector<bool> is_edge_point;  // parallel to points: new (true) or moved old (false)
};

template <class P>
class SubdivisionCurve {
public:
    // Checks the point count against minimum_points, finiteness, the
    // Lane-Riesenfeld degree (1..7) and the four-point tension.
    static Result<SubdivisionCurve> create(std::vector<P> polygon, bool closed, SubdivisionRule rule);

    const std::vector<P>& polygon() const { return polygon_; }
    bool closed() const { return closed_; }
    const SubdivisionRule& rule() const { return rule_; }

    // The polygon after `levels` refinements (0 = the polygon itself).
    // Errors: levels outside 0..12, or more than max_subdivision_points points.
    Result<std::vector<P>> refined(int levels) const&;
    // The same points from a curve given up: every level is made in place in
    // one buffer with the room of the last (at most 2 points per point of the
    // level before), where the const overload holds the polygon and two
    // ping-pong buffers, 1.75x as much.
    Result<std::vector<P>> refined(int levels) &&;

    // The point count of every level 0..levels, without refining: what
    // levels(levels) would hold, with the same errors.
    Result<std::vector<std::size_t>> level_counts(int levels) const;

    // Every level 0..levels with its edge-point flags (level 0 has none).
    // The point limit applies to the total over all levels.
    Result<std::vector<SubdivisionLevel<P>>> levels(int levels) const;

    // As refined(), but writes into `out` and uses `scratch` as the second
    // ping-pong buffer, so a caller that keeps both allocates only when the
    // result grows. Returns the number of points written.
    Result<std::size_t> refine_into(int levels, std::vector<P>& out, std::vector<P>& scratch) const;

    // Points that lie exactly on the limit curve:
    //   cubic (and Lane-Riesenfeld d = 3)  one per vertex, (p_(i-1) + 4 p_i + p_(i+1)) / 6,
    //                                      open ends: p0 and pn themselves;
    //   Chaikin (and d = 2)                one per edge, its midpoint, open: p0 and pn added;
    //   four-point and d = 1               the polygon itself;
    //   Lane-Riesenfeld d >= 4             the B-spline at its knots (open: p0, the
    //                                      knots of the full spans, pn).
    std::vector<P> limit_points() const;

    // The limit curve sampled `samples_per_span` times per uniform B-spline span
    // (the end point of an open curve is included, a closed curve's first point
    // is not repeated). Errors: the four-point limit and the open
    // Lane-Riesenfeld limit for d >= 4 have no closed form; samples_per_span
    // outside 1..1024; too many points.
    Result<std::vector<P>> sample_limit_curve(int samples_per_span) const;

private:
    SubdivisionCurve(std::vector<P> polygon, bool closed, SubdivisionRule rule)
        : polygon_(std::move(polygon)), closed_(closed), rule_(rule) {}
    std::optional<Error> check_levels(int levels, bool count_all_levels) const;

    std::vector<P> polygon_;
    bool closed_;
    SubdivisionRule rule_;
};

extern template class SubdivisionCurve<glm::dvec2>;
extern template class SubdivisionCurve<glm::dvec3>;

}  // namespace splinelab
