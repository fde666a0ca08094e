// Forward differencing: drawing a cubic segment with additions only.
//
// For p(t) = a t^3 + b t^2 + c t + d stepped with t_k = k h, the forward
// differences of p are a polynomial of one degree less each time, and the
// third is constant:
//   D1_0 = a h^3 + b h^2 + c h,   D2_0 = 6 a h^3 + 2 b h^2,   D3 = 6 a h^3
//   p_(k+1) = p_k + D1_k,   D1_(k+1) = D1_k + D2_k,   D2_(k+1) = D2_k + D3
// Three vector additions per point instead of a polynomial evaluation, at the
// price of rounding errors that accumulate along the segment (the error of
// D3 enters D2 k times, D1 k^2/2 times, and p about k^3/6 times).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "result.hpp"

namespace splinelab {

// p(t) = a t^3 + b t^2 + c t + d.
template <class P>
struct CubicPowerBasis {
    P a;
    P b;
    P c;
    P d;

    P evaluate(double t) const { return ((a * t + b) * t + c) * t + d; }  // Horner
    // The same cubic from its Bezier control points b0..b3: [t^3 t^2 t 1] M_B G.
    static CubicPowerBasis from_bezier(const std::array<P, 4>& control);
};

template <class P>
class ForwardDifferencer {
public:
    // Walks t = 0, 1/steps, ..., 1. Needs steps >= 1 and finite coefficients.
    static Result<ForwardDifferencer> create(const CubicPowerBasis<P>& cubic, std::size_t steps);

    std::size_t step_index() const { return k_; }
    std::size_t steps() const { return steps_; }
    double t() const { return double(k_) * h_; }
    bool done() const { return k_ >= steps_; }

    const P& point() const { return point_; }
    // The differences that the next step adds (for the demo's table).
    const P& first_difference() const { return d1_; }
    const P& second_difference() const { return d2_; }
    const P& third_difference() const { return d3_; }

    // One step of three additions. Does nothing once done().
    void step();

private:
    ForwardDifferencer(std::size_t steps, double h, const P& p, const P& d1, const P& d2, const P& d3)
        : steps_(steps), h_(h), point_(p), d1_(d1), d2_(d2), d3_(d3) {}
    std::size_t steps_;
    double h_;
    std::size_t k_ = 0;
    P point_, d1_, d2_, d3_;
};

// All steps + 1 points of the walk.
template <class P>
Result<std::vector<P>> forward_difference_points(const CubicPowerBasis<P>& cubic, std::size_t steps);

// How far the walk drifts from direct (Horner) evaluation at the same t.
struct ForwardDifferenceDrift {
    double max_error;      // max over steps of |p_k - p(t_k)|
    std::size_t worst_step;
    double final_error;    // at t = 1
};

template <class P>
Result<ForwardDifferenceDrift> forward_difference_drift(const CubicPowerBasis<P>& cubic, std::size_t steps);

extern template struct CubicPowerBasis<glm::dvec2>;
extern template struct CubicPowerBasis<glm::dvec3>;
extern template class ForwardDifferencer<glm::dvec2>;
extern template class ForwardDifferencer<glm::dvec3>;

// ---- the same walk in a chosen arithmetic precision (2D), for showing drift
//
// In single precision the rounding error of every addition is about 1e-7
// relative instead of 1e-16, so the k^3/6 growth becomes visible on screen
// after a few hundred steps. The start values are computed in double and
// rounded once to float; from then on every addition is a float addition, as
// in a rasteriser that steps in float. Values are reported as doubles (in
// Float mode they are exactly representable in float).
enum class Precision { Double, Float };

class PrecisionForwardDifferencer {
public:
    // Same preconditions as ForwardDifferencer::create; in Float mode the
    // start values must also fit in float range.
    static Result<PrecisionForwardDifferencer> create(const CubicPowerBasis<glm::dvec2>& cubic, std::size_t steps,
                                                      Precision precision);

    Precision precision() const { return precision_; }
    std::size_t step_index() const { return k_; }
    std::size_t steps() const { return steps_; }
    double t() const { return double(k_) * h_; }
    bool done() const { return k_ >= steps_; }

    const glm::dvec2& point() const { return point_; }
    const glm::dvec2& first_difference() const { return d1_; }
    const glm::dvec2& second_difference() const { return d2_; }
    const glm::dvec2& third_difference() const { return d3_; }

    void step();

private:
    PrecisionForwardDifferencer(Precision precision, std::size_t steps, double h, const glm::dvec2& p,
                                const glm::dvec2& d1, const glm::dvec2& d2, const glm::dvec2& d3)
        : precision_(precision), steps_(steps), h_(h), point_(p), d1_(d1), d2_(d2), d3_(d3) {}
    Precision precision_;
    std::size_t steps_;
    double h_;
    std::size_t k_ = 0;
    glm::dvec2 point_, d1_, d2_, d3_;
};

// Direct Horner evaluation in the given precision (Float: coefficients and t
// rounded to float, every operation in float), the fair comparison for a
// single-precision walk.
glm::dvec2 evaluate_horner(const CubicPowerBasis<glm::dvec2>& cubic, double t, Precision precision);

// Every step of a walk in the given precision, recorded beside the reference
// (Horner in double): what the forward-differencing demo steps through and plots.
struct ForwardDifferenceSample {
    glm::dvec2 point;       // p_k by forward differences
    glm::dvec2 d1, d2, d3;  // the differences the next step adds
    glm::dvec2 direct;      // p(t_k) by Horner in double: the reference
    double error;           // |p_k - p(t_k)|
    double horner_error;    // |Horner in the walk's precision - p(t_k)|
};
struct ForwardDifferenceWalk {
    std::vector<ForwardDifferenceSample> samples;  // steps + 1 of them
    double max_error = 0.0, max_horner_error = 0.0;
};
Result<ForwardDifferenceWalk> record_forward_difference_walk(const CubicPowerBasis<glm::dvec2>& cubic, std::size_t steps,
                                                             Precision precision);

}  // namespace splinelab
