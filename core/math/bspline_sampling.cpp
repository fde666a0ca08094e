#include "bspline_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "bspline_kernels.hpp"
#include "i18n/translate.hpp"
#include "validate.hpp"

namespace splinelab {

namespace {

// Horner's rule with the degree known at compile time, so the loop unrolls.
template <int D, class P>
inline P horner(const P* c, double s) {
    P v = c[D];
    for (int j = D - 1; j >= 0; --j) v = v * s + c[j];
    return v;
}

template <class P>
inline P horner_dynamic(const P* c, int degree, double s) {
    switch (degree) {
        case 0: return horner<0>(c, s);
        case 1: return horner<1>(c, s);
        case 2: return horner<2>(c, s);
        case 3: return horner<3>(c, s);
        case 4: return horner<4>(c, s);
        case 5: return horner<5>(c, s);
        case 6: return horner<6>(c, s);
        default: return horner<7>(c, s);
    }
}

// One piece's run of uniform samples: out[j] = C(first + j h), j < count.
// Written as a plain counted loop over independent points so that it
// pipelines (and vectorises where the target allows).
template <int D, class P>
void sample_piece(const P* c, double s_first, double ds, std::size_t count, P* out) {
    for (std::size_t j = 0; j < count; ++j) out[j] = horner<D>(c, s_first + double(j) * ds);
}

template <int D, class P>
void sample_all(const std::vector<double>& breaks, const std::vector<double>& inverse_length, const P* coefficients,
                std::size_t count, P* out) {
    const double a = breaks.front();
    const double b = breaks.back();
    const double h = (b - a) / double(count - 1);
    const std::size_t pieces = breaks.size() - 1;
    const std::size_t last = count - 1;  // written exactly at b below
    std::size_t i = 0;
    for (std::size_t k = 0; k < pieces && i < last; ++k) {
        std::size_t end = last;
        if (k + 1 < pieces) {
            // First sample index at or past the next break.
            const double x = std::ceil((breaks[k + 1] - a) / h);
            end = x <= double(i) ? i : std::min(last, static_cast<std::size_t>(x));
        }
        if (end == i) continue;
        // s measured from the first sample of the run keeps |s| <= 1, so no
        // cancellation against a large offset.
        const double inv = inverse_length[k];
        const double s_first = (a + double(i) * h - breaks[k]) * inv;
        sample_piece<D>(coefficients + k * (D + 1), s_first, h * inv, end - i, out + i);
        i = end;
    }
    out[last] = horner<D>(coefficients + (pieces - 1) * (D + 1), 1.0);
}

bool breaks_nearly_uniform(const std::vector<double>& breaks) {
    // Within a quarter piece of a_k = b_0 + k w, the arithmetic index is off
    // by at most one, which find_piece corrects.
    const double w = (breaks.back() - breaks.front()) / double(breaks.size() - 1);
    for (std::size_t k = 0; k < breaks.size(); ++k) {
        if (std::abs(breaks[k] - (breaks.front() + double(k) * w)) > 0.25 * w) return false;
    }
    return true;
}

}  // namespace

template <class P>
PiecewisePolynomial<P>::PiecewisePolynomial(std::vector<double> breaks, int degree, std::vector<P> coefficients)
    : breaks_(std::move(breaks)), coefficients_(std::move(coefficients)), degree_(degree) {
    const std::size_t pieces = breaks_.size() - 1;
    inverse_length_.resize(pieces);
    for (std::size_t k = 0; k < pieces; ++k) inverse_length_[k] = 1.0 / (breaks_[k + 1] - breaks_[k]);
    const double width = breaks_.back() - breaks_.front();
    uniform_ = breaks_nearly_uniform(breaks_);
    if (uniform_) {
        index_scale_ = double(pieces) / width;
        return;
    }
    // Buckets of equal width; bucket_first_[b] is one piece before the piece
    // holding the bucket's start, so rounding can never put u before it.
    const std::size_t buckets = 2 * pieces;
    index_scale_ = double(buckets) / width;
    bucket_first_.resize(buckets + 1);
    std::size_t k = 0;
    for (std::size_t b = 0; b <= buckets; ++b) {
        const double start = breaks_.front() + double(b) / index_scale_;
        while (k + 1 < pieces && breaks_[k + 1] <= start) ++k;
        bucket_first_[b] = static_cast<std::uint32_t>(k == 0 ? 0 : k - 1);
    }
}

template <class P>
Result<PiecewisePolynomial<P>> PiecewisePolynomial<P>::from_power_coefficients(std::vector<double> breaks,
                                                                               int degree,
                                                                               std::vector<P> coefficients) {
    if (degree < 0 || degree > kMaxDegree) return degree_error(degree, 0, kMaxDegree);
    if (auto e = check_count(breaks, 2, N_("need at least {count} breakpoints, got {got}"))) return *e;
    if (auto e = check_finite(breaks, N_("breakpoint[{index}] is not a finite number"))) return *e;
    for (std::size_t k = 1; k < breaks.size(); ++k) {
        if (!(breaks[k] > breaks[k - 1])) {
            return make_error(ErrorCode::invalid, {},
                              N_("breakpoints must be strictly increasing, but breakpoint[{index}] <= breakpoint[{previous}]"),
                              {{"index", std::to_string(k)}, {"previous", std::to_string(k - 1)}});
        }
    }
    const std::size_t expected = (breaks.size() - 1) * (static_cast<std::size_t>(degree) + 1);
    if (coefficients.size() != expected) {
        return make_error(ErrorCode::invalid, {}, N_("expected {count} coefficients (pieces * (degree + 1)), got {got}"),
                          {{"count", std::to_string(expected)}, {"got", std::to_string(coefficients.size())}});
    }
    if (auto e = check_finite(coefficients, N_("coefficient[{index}] is not a finite number"))) return *e;
    return PiecewisePolynomial(std::move(breaks), degree, std::move(coefficients));
}

template <class P>
PiecewisePolynomial<P> PiecewisePolynomial<P>::from_bspline(const BSpline<P>& curve) {
    const KnotVector& knots = curve.knots();
    const int p = curve.degree();
    const auto pu = static_cast<std::size_t>(p);
    std::vector<double> breaks{curve.domain_begin()};
    std::vector<P> coefficients;
    for (std::size_t span = pu; span < knots.control_count(); ++span) {
        const double t0 = knots[span], t1 = knots[span + 1];
        if (!(t0 < t1)) continue;
        const P* c = curve.control().data() + (span - pu);
        const double* t = detail::span_knots(knots, span);
        // Taylor coefficients at the span start, rescaled to s in [0, 1].
        double scale = 1.0;  // (t1 - t0)^j / j!
        for (int j = 0; j <= p; ++j) {
            coefficients.push_back(scale * detail::derivative_kernel(c, t, p, j, t0));
            scale *= (t1 - t0) / double(j + 1);
        }
        breaks.push_back(t1);
    }
    return PiecewisePolynomial(std::move(breaks), p, std::move(coefficients));
}

template <class P>
std::size_t PiecewisePolynomial<P>::find_piece(double u) const {
    const std::size_t last = breaks_.size() - 2;
    const double x = (u - breaks_.front()) * index_scale_;  // >= 0, u is clamped
    if (uniform_) {
        std::size_t k = std::min(last, static_cast<std::size_t>(x));
        if (k > 0 && u < breaks_[k]) --k;
        else if (k < last && u >= breaks_[k + 1]) ++k;
        return k;
    }
    const std::size_t bucket = std::min(bucket_first_.size() - 2, static_cast<std::size_t>(x));
    std::size_t k = bucket_first_[bucket];
    const std::size_t hi = std::min<std::size_t>(last, std::size_t{bucket_first_[bucket + 1]} + 2);
    if (hi - k > 4) {
        // Many pieces in one bucket (clustered knots): binary search instead.
        const auto first = breaks_.begin() + static_cast<std::ptrdiff_t>(k + 1);
        const auto end = breaks_.begin() + static_cast<std::ptrdiff_t>(hi + 1);
        return k + static_cast<std::size_t>(std::upper_bound(first, end, u) - first);
    }
    while (k < hi && breaks_[k + 1] <= u) ++k;
    return k;
}

template <class P>
P PiecewisePolynomial<P>::evaluate(double u) const {
    if (!(u >= breaks_.front())) u = breaks_.front();  // also catches NaN
    if (u > breaks_.back()) u = breaks_.back();
    const std::size_t k = find_piece(u);
    const std::size_t stride = static_cast<std::size_t>(degree_) + 1;
    return horner_dynamic(coefficients_.data() + k * stride, degree_, (u - breaks_[k]) * inverse_length_[k]);
}

template <class P>
void PiecewisePolynomial<P>::evaluate_many(const double* u, std::size_t count, P* out) const {
    for (std::size_t i = 0; i < count; ++i) out[i] = evaluate(u[i]);
}

template <class P>
void PiecewisePolynomial<P>::sample_uniform(std::size_t count, P* out) const {
    if (count == 0) return;
    if (count == 1) {
        out[0] = coefficients_[0];
        return;
    }
    const P* c = coefficients_.data();
    switch (degree_) {
        case 0: return sample_all<0>(breaks_, inverse_length_, c, count, out);
        case 1: return sample_all<1>(breaks_, inverse_length_, c, count, out);
        case 2: return sample_all<2>(breaks_, inverse_length_, c, count, out);
        case 3: return sample_all<3>(breaks_, inverse_length_, c, count, out);
        case 4: return sample_all<4>(breaks_, inverse_length_, c, count, out);
        case 5: return sample_all<5>(breaks_, inverse_length_, c, count, out);
        case 6: return sample_all<6>(breaks_, inverse_length_, c, count, out);
        default: return sample_all<7>(breaks_, inverse_length_, c, count, out);
    }
}

template class PiecewisePolynomial<glm::dvec2>;
template class PiecewisePolynomial<glm::dvec3>;

}  // namespace splinelab
