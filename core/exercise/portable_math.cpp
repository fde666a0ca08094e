#include "portable_math.hpp"

#include <cmath>
#include <initializer_list>

namespace splinelab::exercise::portable {
namespace {

constexpr double kHalfPi = 0x1.921fb54442d18p+0;
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
// π/2 in three parts, the first two of 33 significant bits, so that k times
// each is exact for |k| < 2^20 (Cody and Waite's reduction).
constexpr double kHalfPi1 = 0x1.921fb544p+0;
constexpr double kHalfPi2 = 0x1.0b4611a6p-34;
constexpr double kHalfPi3 = 0x1.3198a2e037073p-69;

// x = k·π/2 + r with |r| <= π/4; k modulo 4 picks the quadrant.
double reduce(double x, long long& k) {
    const double n = std::floor(x * kTwoOverPi + 0.5);
    k = static_cast<long long>(std::fmod(n, 4.0));
    if (k < 0) k += 4;
    return ((x - n * kHalfPi1) - n * kHalfPi2) - n * kHalfPi3;
}

// Taylor series in r² on |r| <= π/4: the first omitted terms, r^19/19! and
// r^20/20!, are below 10^-19.
double sin_reduced(double r) {
    const double z = r * r;
    double p = -1.0 / 121645100408832000.0;  // -1/19!
    for (const double c : {1.0 / 355687428096000.0, -1.0 / 1307674368000.0, 1.0 / 6227020800.0, -1.0 / 39916800.0,
                           1.0 / 362880.0, -1.0 / 5040.0, 1.0 / 120.0, -1.0 / 6.0})
        p = p * z + c;
    return r + r * z * p;
}

double cos_reduced(double r) {
    const double z = r * r;
    double p = 1.0 / 2432902008176640000.0;  // 1/20!
    for (const double c : {-1.0 / 6402373705728000.0, 1.0 / 20922789888000.0, -1.0 / 87178291200.0,
                           1.0 / 479001600.0, -1.0 / 3628800.0, 1.0 / 40320.0, -1.0 / 720.0, 1.0 / 24.0})
        p = p * z + c;
    return 1.0 - 0.5 * z + z * z * p;
}

// atan on [−1, 1]: two half-angle steps, atan t = 2 atan(t / (1 + √(1 + t²))),
// bring |t| to at most tan(π/16) ≈ 0.199, where 14 terms of the series
// t − t³/3 + t⁵/5 − ... leave less than 10^-20.
double atan_unit(double t) {
    for (int i = 0; i < 2; ++i) t = t / (1.0 + std::sqrt(1.0 + t * t));
    const double z = t * t;
    double p = 0.0;
    for (int n = 13; n >= 1; --n) p = p * z + (n % 2 ? -1.0 : 1.0) / double(2 * n + 1);
    return 4.0 * (t + t * z * p);
}

}  // namespace

double sin(double x) {
    if (!std::isfinite(x)) return x - x;  // NaN
    long long k = 0;
    const double r = reduce(x, k);
    switch (k) {
        case 0: return sin_reduced(r);
        case 1: return cos_reduced(r);
        case 2: return -sin_reduced(r);
        default: return -cos_reduced(r);
    }
}

double cos(double x) {
    if (!std::isfinite(x)) return x - x;
    long long k = 0;
    const double r = reduce(x, k);
    switch (k) {
        case 0: return cos_reduced(r);
        case 1: return -sin_reduced(r);
        case 2: return -cos_reduced(r);
        default: return sin_reduced(r);
    }
}

double tan(double x) {
    if (!std::isfinite(x)) return x - x;
    long long k = 0;
    const double r = reduce(x, k);
    const double s = sin_reduced(r), c = cos_reduced(r);
    return k % 2 == 0 ? s / c : -c / s;
}

double atan2(double y, double x) {
    if (std::isnan(x) || std::isnan(y)) return x + y;
    if (x == 0.0 && y == 0.0) return std::signbit(x) ? std::copysign(2.0 * kHalfPi, y) : y;
    const double ax = std::fabs(x), ay = std::fabs(y);
    // The angle of (|x|, |y|) in [0, π/2], from the smaller over the larger ratio.
    double angle = ay <= ax ? atan_unit(ay / ax) : kHalfPi - atan_unit(ax / ay);
    if (std::signbit(x)) angle = 2.0 * kHalfPi - angle;
    return std::signbit(y) ? -angle : angle;
}

}  // namespace splinelab::exercise::portable
