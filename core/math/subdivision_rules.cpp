#include "subdivision_rules.hpp"

#include <algorithm>
#include <cstddef>

namespace splinelab::detail {

namespace {

// Position of a Lane-Riesenfeld output point on the doubled polygon, counted
// in half edges from p0 (so p_i sits at 2i): doubling puts the copies of p_i at
// 2i - 1/2 and 2i + 1/2, and each averaging round shifts the sequence by +1/2
// (forward) or -1/2 (backward).
// An output centred on an even position sits on an old vertex.
bool centred_on_vertex(int degree, std::size_t twice_centre) {
    // twice_centre = 2 * centre; the centre is an integer only for odd degree.
    return degree % 2 == 1 && twice_centre % 4 == 0;
}

// Every rule writes its level front to back, and reads each input point
// only before the output that ends at twice its index is written; the few
// outputs that need the other end of the polygon (a closed polygon's
// wrap-around, an open one's kept end points) are computed first. So the
// input may lie at the back of the output buffer, beginning at index
// room - m with room >= 2m (refine_in_place), as well as in a buffer of its own.

// Corner cutting: each edge p_i p_(i+1) gives the points at 1/4 and 3/4.
template <class P>
void refine_chaikin(const P* in, std::size_t m, bool closed, P* out) {
    if (closed) {
        const P wrap_a = 0.75 * in[m - 1] + 0.25 * in[0];
        const P wrap_b = 0.25 * in[m - 1] + 0.75 * in[0];
        for (std::size_t i = 0; i + 1 < m; ++i) {
            const P a = 0.75 * in[i] + 0.25 * in[i + 1];
            out[2 * i + 1] = 0.25 * in[i] + 0.75 * in[i + 1];
            out[2 * i] = a;
        }
        out[2 * m - 2] = wrap_a;
        out[2 * m - 1] = wrap_b;
        return;
    }
    const P last = in[m - 1];
    out[0] = in[0];
    for (std::size_t i = 0; i + 1 < m; ++i) {
        const P a = 0.75 * in[i] + 0.25 * in[i + 1];
        out[2 * i + 2] = 0.25 * in[i] + 0.75 * in[i + 1];
        out[2 * i + 1] = a;
    }
    out[2 * m - 1] = last;
}

// Vertex points 1/8 (1, 6, 1) at even indices, edge midpoints at odd ones.
template <class P>
void refine_cubic_bspline(const P* in, std::size_t m, bool closed, P* out) {
    // The points at both ends first: vertex 0 and, closed, the last vertex
    // and the wrap-around edge.
    const P first = closed ? 0.125 * (in[m - 1] + 6.0 * in[0] + in[1]) : in[0];
    const P last = closed ? 0.125 * (in[m - 2] + 6.0 * in[m - 1] + in[0]) : in[m - 1];
    const P wrap = 0.5 * (in[m - 1] + in[0]);
    out[1] = 0.5 * (in[0] + in[1]);
    for (std::size_t i = 1; i + 1 < m; ++i) {
        const P vertex = 0.125 * (in[i - 1] + 6.0 * in[i] + in[i + 1]);
        out[2 * i + 1] = 0.5 * (in[i] + in[i + 1]);
        out[2 * i] = vertex;
    }
    out[0] = first;
    out[2 * m - 2] = last;
    if (closed) out[2 * m - 1] = wrap;
}

// Old points at even indices; each edge gets the DLG point from its two
// neighbours on either side. Open ends reflect p1 through p0 (and p(n-1)
// through pn) for the missing outer neighbour.
template <class P>
void refine_four_point(const P* in, std::size_t m, bool closed, double tension, P* out) {
    const double inner = 0.5 + tension;
    auto edge_point = [&](const P& a, const P& b, const P& c, const P& d) {
        return inner * (b + c) - tension * (a + d);
    };
    // The edges whose stencil leaves 0..m-1: the first, the last one or two.
    const P before = closed ? in[m - 1] : 2.0 * in[0] - in[1];
    const P after = closed ? in[0] : 2.0 * in[m - 1] - in[m - 2];
    if (m == 2) {  // open only: one edge, both neighbours phantoms
        const P edge = edge_point(before, in[0], in[1], after);
        out[0] = in[0];
        out[2] = in[1];
        out[1] = edge;
        return;
    }
    const P first_edge = edge_point(before, in[0], in[1], in[2]);
    const P last_edge = edge_point(in[m - 3], in[m - 2], in[m - 1], after);
    const P wrap_edge = closed ? edge_point(in[m - 2], in[m - 1], in[0], in[1]) : P(0.0);
    for (std::size_t i = 0; i < m; ++i) {
        if (i >= 1 && i + 2 < m) {
            const P edge = edge_point(in[i - 1], in[i], in[i + 1], in[i + 2]);
            out[2 * i] = in[i];
            out[2 * i + 1] = edge;
        } else {
            out[2 * i] = in[i];
        }
    }
    out[1] = first_edge;
    out[2 * (m - 2) + 1] = last_edge;
    if (closed) out[2 * m - 1] = wrap_edge;
}

// Doubling then averaging. Closed polygons use forward rounds
// a_j = (a_j + a_(j+1)) / 2 and backward rounds a_j = (a_(j-1) + a_j) / 2 in a
// mix that leaves the output aligned like Chaikin (first point at 1/4 of edge
// 0) for even degree and like the cubic rule (first point the vertex point of
// p0) for odd degree. Open polygons average forward only, each round one point
// shorter, and then put back the kept end points.
template <class P>
void refine_lane_riesenfeld(const P* in, std::size_t m, bool closed, int degree, P* out) {
    const auto d = static_cast<std::size_t>(degree);
    if (closed) {
        const std::size_t n = 2 * m;
        for (std::size_t i = 0; i < m; ++i) out[2 * i] = out[2 * i + 1] = in[i];
        const std::size_t forward = d / 2 + 1;
        for (std::size_t r = 0; r < forward; ++r) {
            const P first = out[0];
            for (std::size_t j = 0; j + 1 < n; ++j) out[j] = 0.5 * (out[j] + out[j + 1]);
            out[n - 1] = 0.5 * (out[n - 1] + first);
        }
        for (std::size_t r = forward; r < d; ++r) {
            const P last = out[n - 1];
            for (std::size_t j = n - 1; j >= 1; --j) out[j] = 0.5 * (out[j - 1] + out[j]);
            out[0] = 0.5 * (last + out[0]);
        }
        return;
    }
    // Degree 1 already starts at p0 and ends at pn, the others start inside.
    const std::size_t offset = d == 1 ? 0 : 1;
    const P first = in[0], last = in[m - 1];
    std::size_t len = 2 * m;
    for (std::size_t i = 0; i < m; ++i) out[offset + 2 * i] = out[offset + 2 * i + 1] = in[i];
    for (std::size_t r = 0; r < d; ++r, --len) {
        for (std::size_t j = offset; j + 1 < offset + len; ++j) out[j] = 0.5 * (out[j] + out[j + 1]);
    }
    if (offset == 1) {
        out[0] = first;
        out[offset + len] = last;
    }
}

// Lane-Riesenfeld's open rule doubles all m points before its rounds shorten
// them, so it works in more room than it leaves filled.
std::size_t working_count(const SubdivisionRule& rule, bool closed, std::size_t count) {
    if (!closed && rule.scheme == SubdivisionScheme::lane_riesenfeld) return 2 * count + (rule.degree == 1 ? 0 : 2);
    return refined_count(rule, closed, count);
}

template <class P>
void apply_rule(const P* in, std::size_t count, bool closed, const SubdivisionRule& rule, P* to) {
    switch (rule.scheme) {
        case SubdivisionScheme::chaikin: refine_chaikin(in, count, closed, to); break;
        case SubdivisionScheme::cubic_bspline: refine_cubic_bspline(in, count, closed, to); break;
        case SubdivisionScheme::four_point: refine_four_point(in, count, closed, rule.tension, to); break;
        case SubdivisionScheme::lane_riesenfeld: refine_lane_riesenfeld(in, count, closed, rule.degree, to); break;
    }
}

}  // namespace

std::size_t in_place_room(const SubdivisionRule& rule, bool closed, std::size_t count) {
    return std::max(working_count(rule, closed, count), 2 * count);
}

template <class P>
std::size_t refine_once(const P* in, std::size_t count, bool closed, const SubdivisionRule& rule, std::vector<P>& out) {
    if (const std::size_t room = working_count(rule, closed, count); out.size() < room) out.resize(room);
    apply_rule(in, count, closed, rule, out.data());
    return refined_count(rule, closed, count);
}

template <class P>
std::size_t refine_in_place(std::vector<P>& points, std::size_t count, bool closed, const SubdivisionRule& rule) {
    const std::size_t room = in_place_room(rule, closed, count);
    points.resize(room);
    // The level before to the back of the buffer (the ranges may overlap).
    std::move_backward(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(count), points.end());
    apply_rule(points.data() + (room - count), count, closed, rule, points.data());
    const std::size_t refined = refined_count(rule, closed, count);
    points.resize(refined);
    return refined;
}

std::vector<bool> edge_point_flags(const SubdivisionRule& rule, bool closed, std::size_t count) {
    const std::size_t n = refined_count(rule, closed, count);
    std::vector<bool> edge(n, true);
    if (rule.scheme == SubdivisionScheme::lane_riesenfeld) {
        const int d = rule.degree;
        // 2 * centre of output j: closed 0 or 1 (odd / even degree) + 2j; open
        // (after the kept p0, degree >= 2) d - 1 + 2j; open degree 1: 2j.
        const std::size_t base = closed ? std::size_t(d % 2 == 1 ? 0 : 1)
                                        : (d == 1 ? 0 : static_cast<std::size_t>(d - 1));
        const std::size_t first = (!closed && d != 1) ? 1 : 0;
        const std::size_t last = (!closed && d != 1) ? n - 1 : n;
        for (std::size_t j = first; j < last; ++j) edge[j] = !centred_on_vertex(d, base + 2 * (j - first));
    } else if (is_primal(rule)) {
        for (std::size_t j = 0; j < n; j += 2) edge[j] = false;
    }
    if (!closed) edge.front() = edge.back() = false;  // the kept end points
    return edge;
}

template std::size_t refine_once(const glm::dvec2*, std::size_t, bool, const SubdivisionRule&, std::vector<glm::dvec2>&);
template std::size_t refine_once(const glm::dvec3*, std::size_t, bool, const SubdivisionRule&, std::vector<glm::dvec3>&);
template std::size_t refine_in_place(std::vector<glm::dvec2>&, std::size_t, bool, const SubdivisionRule&);
template std::size_t refine_in_place(std::vector<glm::dvec3>&, std::size_t, bool, const SubdivisionRule&);

}  // namespace splinelab::detail
