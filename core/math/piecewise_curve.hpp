// One common view of every curve family: a sequence of pieces over a global
// parameter, each evaluated with its first two derivatives *on its own
// closed interval*. Evaluating the left piece at its end and the right piece
// at its start gives the one-sided derivatives a joint needs, so continuity
// is measured exactly, not by finite differences across the joint.
//
// The CLI (sample, info, svg), the continuity inspector and the compare demo
// use this view; the families keep their own fast evaluators for drawing.
#pragma once

#include <functional>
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

template <class P>
class PiecewiseCurve {
public:
    // Pieces must be contiguous (piece i ends where piece i+1 begins) with
    // begin < end. A closed curve's last piece joins its first.
    static Result<PiecewiseCurve> from_pieces(std::vector<CurvePiece<P>> pieces, bool closed);

    double begin() const { return pieces_.front().begin; }
    double end() const { return pieces_.back().end; }
    bool closed() const { return closed_; }
    std::size_t piece_count() const { return pieces_.size(); }
    const CurvePiece<P>& piece(std::size_t i) const { return pieces_[i]; }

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
    std::vector<Joint> joints(const ContinuityTolerance& tolerance = {}) const;

private:
    PiecewiseCurve(std::vector<CurvePiece<P>> pieces, bool closed) : pieces_(std::move(pieces)), closed_(closed) {}
    std::vector<CurvePiece<P>> pieces_;
    bool closed_ = false;
};

// Adapters from each family. They copy the curve into the pieces' closures.
template <class P> PiecewiseCurve<P> piecewise_from(const BezierCurve<P>& curve);
template <class P> PiecewiseCurve<P> piecewise_from(const BezierSpline<P>& spline);
template <class P> PiecewiseCurve<P> piecewise_from(const HermiteSpline<P>& spline, bool closed = false);
template <class P> PiecewiseCurve<P> piecewise_from(const BSpline<P>& curve, bool closed = false);
// 2D only (the homogeneous curve of a 2D NURBS is a 3D B-spline).
PiecewiseCurve<glm::dvec2> piecewise_from(const NurbsCurve<glm::dvec2>& curve);
// One polynomial piece, with the exact derivatives of the barycentric form
// (lagrange_derivatives.hpp), so plots of p' and p'' are right at both ends.
template <class P> PiecewiseCurve<P> piecewise_from(const LagrangeCurve<P>& curve);
// A polyline through points, one linear piece per edge (closed: back to the start).
template <class P> Result<PiecewiseCurve<P>> piecewise_polyline(const std::vector<P>& points, bool closed);

}  // namespace splinelab
