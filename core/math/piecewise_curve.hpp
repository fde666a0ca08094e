// One common view of every curve family: a sequence of pieces over a global
// parameter, each evaluated with its first two derivatives *on its own
// closed interval*. Evaluating the left piece at its end and the right piece
// at its start gives the one-sided derivatives a joint needs, so continuity
// is measured exactly, not by finite differences across the joint.
//
// The CLI (sample, info, svg), the continuity inspector and the compare demo
// use this view; the families keep their own fast evaluators for drawing.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "bezier.hpp"
#include "bezier_spline.hpp"
#include "bspline.hpp"
#include "continuity.hpp"
#include "hermite.hpp"
#include "lagrange.hpp"
#include "nurbs.hpp"
#include "result.hpp"

namespace splinelab {

template <class P>
struct CurvePiece {
    double begin = 0.0;
    double end = 1.0;
    // Position and derivatives w.r.t. the global parameter, for u in [begin, end].
    std::function<JointSide<P>(double)> evaluate;
};

// Evaluates piece i of a curve at u on the piece's own closed interval, from
// the family's own arrays: one shared, immutable object for all pieces keeps a
// curve of 10^6 pieces at a few bytes a piece, with no allocation per piece.
template <class P>
class PieceSource {
public:
    virtual ~PieceSource() = default;
    virtual JointSide<P> evaluate(std::size_t piece, double u) const = 0;
};

template <class P>
class PiecewiseCurve {
public:
    // Pieces must be contiguous (piece i ends where piece i+1 begins) with
    // begin < end. A closed curve's last piece joins its first.
    static Result<PiecewiseCurve> from_pieces(std::vector<CurvePiece<P>> pieces, bool closed);
    // Piece i spans [breakpoints[i], breakpoints[i+1]] (strictly increasing,
    // at least two) and is evaluated by source->evaluate(i, u).
    static Result<PiecewiseCurve> from_source(std::vector<double> breakpoints,
                                              std::shared_ptr<const PieceSource<P>> source, bool closed);

    double begin() const { return breaks_.front(); }
    double end() const { return breaks_.back(); }
    bool closed() const { return closed_; }
    std::size_t piece_count() const { return breaks_.size() - 1; }
    const std::vector<double>& breakpoints() const { return breaks_; }
    double piece_begin(std::size_t i) const { return breaks_[i]; }
    double piece_end(std::size_t i) const { return breaks_[i + 1]; }
    // Piece i at u in [piece_begin(i), piece_end(i)]; the one-sided values at a joint.
    JointSide<P> evaluate_piece(std::size_t i, double u) const { return source_->evaluate(i, u); }
    // A self-contained copy of piece i (it shares the source, so it may outlive
    // the curve); evaluate_piece is the cheaper call in loops.
    CurvePiece<P> piece(std::size_t i) const;

    // u is clamped to [begin, end]; NaN maps to begin. A joint belongs to the
    // piece that starts there.
    JointSide<P> evaluate(double u) const;
    P position(double u) const { return evaluate(u).position; }

    // Joints between consecutive pieces (and the seam of a closed curve, at
    // parameter end()), with the measured continuity there.
    struct Joint {
        double u;
        ContinuityReport continuity;
    };
    // fn(const Joint&) for each joint in order, without storing them.
    template <class Fn>
    void for_each_joint(Fn&& fn, const ContinuityTolerance& tolerance = {}) const {
        const std::size_t n = piece_count();
        for (std::size_t i = 0; i + 1 < n; ++i) {
            const double u = breaks_[i + 1];
            fn(Joint{u, analyze_joint(evaluate_piece(i, u), evaluate_piece(i + 1, u), tolerance)});
        }
        if (closed_) fn(Joint{end(), analyze_joint(evaluate_piece(n - 1, end()), evaluate_piece(0, begin()), tolerance)});
    }
    std::vector<Joint> joints(const ContinuityTolerance& tolerance = {}) const;

private:
    PiecewiseCurve(std::vector<double> breaks, std::shared_ptr<const PieceSource<P>> source, bool closed)
        : breaks_(std::move(breaks)), source_(std::move(source)), closed_(closed) {}
    std::vector<double> breaks_;
    std::shared_ptr<const PieceSource<P>> source_;
    bool closed_ = false;
};

// Adapters from each family (piece_sources.cpp). The source keeps the curve's
// own arrays (a B-spline by value, so pass an rvalue to avoid the copy) and
// evaluates a piece on demand with the arithmetic of its Bezier form.
template <class P> PiecewiseCurve<P> piecewise_from(const BezierCurve<P>& curve);
template <class P> PiecewiseCurve<P> piecewise_from(const BezierSpline<P>& spline);
template <class P> PiecewiseCurve<P> piecewise_from(HermiteSpline<P> spline, bool closed = false);
template <class P> PiecewiseCurve<P> piecewise_from(BSpline<P> curve, bool closed = false);
// 2D only (the homogeneous curve of a 2D NURBS is a 3D B-spline).
PiecewiseCurve<glm::dvec2> piecewise_from(NurbsCurve<glm::dvec2> curve);
// One polynomial piece, with the exact derivatives of the barycentric form
// (lagrange_derivatives.hpp), so plots of p' and p'' are right at both ends.
template <class P> PiecewiseCurve<P> piecewise_from(const LagrangeCurve<P>& curve);
// A polyline through points, one linear piece per edge (closed: back to the start).
template <class P> Result<PiecewiseCurve<P>> piecewise_polyline(std::vector<P> points, bool closed);

}  // namespace splinelab
