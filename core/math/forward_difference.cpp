#include "forward_difference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "i18n/translate.hpp"
#include "validate.hpp"

namespace splinelab {

template <class P>
CubicPowerBasis<P> CubicPowerBasis<P>::from_bezier(const std::array<P, 4>& control) {
    // Rows of the cubic Bezier basis matrix (coefficients of t^3, t^2, t, 1).
    const P& b0 = control[0];
    const P& b1 = control[1];
    const P& b2 = control[2];
    const P& b3 = control[3];
    return {-b0 + 3.0 * b1 - 3.0 * b2 + b3, 3.0 * b0 - 6.0 * b1 + 3.0 * b2, -3.0 * b0 + 3.0 * b1, b0};
}

template <class P>
Result<ForwardDifferencer<P>> ForwardDifferencer<P>::create(const CubicPowerBasis<P>& cubic, std::size_t steps) {
    if (steps < 1)
        return make_error(ErrorCode::invalid, {}, N_("need at least {count} forward-difference step, got {got}"),
                          {{"count", "1"}, {"got", "0"}});
    if (auto e = check_finite(std::vector<P>{cubic.a, cubic.b, cubic.c, cubic.d}, N_("cubic coefficient[{index}] is not a finite number"))) return *e;
    const double h = 1.0 / double(steps);
    const double h2 = h * h, h3 = h2 * h;
    const P d1 = cubic.a * h3 + cubic.b * h2 + cubic.c * h;
    const P d2 = 6.0 * h3 * cubic.a + 2.0 * h2 * cubic.b;
    const P d3 = 6.0 * h3 * cubic.a;
    return ForwardDifferencer(steps, h, cubic.d, d1, d2, d3);
}

template <class P>
void ForwardDifferencer<P>::step() {
    if (done()) return;
    point_ += d1_;
    d1_ += d2_;
    d2_ += d3_;
    ++k_;
}

template <class P>
Result<std::vector<P>> forward_difference_points(const CubicPowerBasis<P>& cubic, std::size_t steps) {
    auto walker = ForwardDifferencer<P>::create(cubic, steps);
    if (!walker) return recoded_error(walker.failure(), ErrorCode::invalid);
    ForwardDifferencer<P> w = std::move(walker).value();
    std::vector<P> points;
    points.reserve(steps + 1);
    points.push_back(w.point());
    while (!w.done()) {
        w.step();
        points.push_back(w.point());
    }
    return points;
}

template <class P>
Result<ForwardDifferenceDrift> forward_difference_drift(const CubicPowerBasis<P>& cubic, std::size_t steps) {
    auto walker = ForwardDifferencer<P>::create(cubic, steps);
    if (!walker) return recoded_error(walker.failure(), ErrorCode::invalid);
    ForwardDifferencer<P> w = std::move(walker).value();
    ForwardDifferenceDrift drift{0.0, 0, 0.0};
    for (;;) {
        const double error = glm::length(w.point() - cubic.evaluate(w.t()));
        if (error > drift.max_error) {
            drift.max_error = error;
            drift.worst_step = w.step_index();
        }
        drift.final_error = error;
        if (w.done()) break;
        w.step();
    }
    return drift;
}

// ---- PrecisionForwardDifferencer

namespace {

bool fits_float(const glm::dvec2& v) {
    const double limit = double(std::numeric_limits<float>::max());
    return std::abs(v.x) <= limit && std::abs(v.y) <= limit;
}

glm::dvec2 to_float(const glm::dvec2& v) { return glm::dvec2(glm::vec2(v)); }

}  // namespace

Result<PrecisionForwardDifferencer> PrecisionForwardDifferencer::create(const CubicPowerBasis<glm::dvec2>& cubic,
                                                                        std::size_t steps, Precision precision) {
    auto walker = ForwardDifferencer<glm::dvec2>::create(cubic, steps);
    if (!walker) return recoded_error(walker.failure(), ErrorCode::invalid);
    const auto& w = walker.value();
    glm::dvec2 p = w.point(), d1 = w.first_difference(), d2 = w.second_difference(), d3 = w.third_difference();
    if (precision == Precision::Float) {
        if (!fits_float(p) || !fits_float(d1) || !fits_float(d2) || !fits_float(d3))
            return make_error(ErrorCode::invalid, N_("the cubic's coefficients are beyond single-precision range"));
        p = to_float(p);
        d1 = to_float(d1);
        d2 = to_float(d2);
        d3 = to_float(d3);
    }
    return PrecisionForwardDifferencer(precision, steps, 1.0 / double(steps), p, d1, d2, d3);
}

void PrecisionForwardDifferencer::step() {
    if (done()) return;
    if (precision_ == Precision::Double) {
        point_ += d1_;
        d1_ += d2_;
        d2_ += d3_;
    } else {
        // Float additions on float values (exact conversions both ways).
        point_ = glm::dvec2(glm::vec2(point_) + glm::vec2(d1_));
        d1_ = glm::dvec2(glm::vec2(d1_) + glm::vec2(d2_));
        d2_ = glm::dvec2(glm::vec2(d2_) + glm::vec2(d3_));
    }
    ++k_;
}

glm::dvec2 evaluate_horner(const CubicPowerBasis<glm::dvec2>& cubic, double t, Precision precision) {
    if (precision == Precision::Double) return cubic.evaluate(t);
    const glm::vec2 a(cubic.a), b(cubic.b), c(cubic.c), d(cubic.d);
    const float s = static_cast<float>(t);
    return glm::dvec2(((a * s + b) * s + c) * s + d);
}

template struct CubicPowerBasis<glm::dvec2>;
template struct CubicPowerBasis<glm::dvec3>;
template class ForwardDifferencer<glm::dvec2>;
template class ForwardDifferencer<glm::dvec3>;
template Result<std::vector<glm::dvec2>> forward_difference_points(const CubicPowerBasis<glm::dvec2>&, std::size_t);
template Result<std::vector<glm::dvec3>> forward_difference_points(const CubicPowerBasis<glm::dvec3>&, std::size_t);
template Result<ForwardDifferenceDrift> forward_difference_drift(const CubicPowerBasis<glm::dvec2>&, std::size_t);
template Result<ForwardDifferenceDrift> forward_difference_drift(const CubicPowerBasis<glm::dvec3>&, std::size_t);

Result<ForwardDifferenceWalk> record_forward_difference_walk(const CubicPowerBasis<glm::dvec2>& cubic, std::size_t steps,
                                                             Precision precision) {
    auto created = PrecisionForwardDifferencer::create(cubic, steps, precision);
    if (!created) return created.failure();
    PrecisionForwardDifferencer fd = std::move(created).value();
    ForwardDifferenceWalk w;
    w.samples.reserve(steps + 1);
    for (;;) {
        ForwardDifferenceSample s{fd.point(), fd.first_difference(), fd.second_difference(), fd.third_difference(),
                                  cubic.evaluate(fd.t()), 0.0, 0.0};
        s.error = glm::length(s.point - s.direct);
        s.horner_error = glm::length(evaluate_horner(cubic, fd.t(), precision) - s.direct);
        w.max_error = std::max(w.max_error, s.error);
        w.max_horner_error = std::max(w.max_horner_error, s.horner_error);
        w.samples.push_back(s);
        if (fd.done()) break;
        fd.step();
    }
    return w;
}

}  // namespace splinelab
