#include "seeded_random.hpp"

#include <algorithm>
#include <cmath>

namespace splinelab::exercise {

std::uint64_t SeededRandom::next() {
    // SplitMix64: a Weyl sequence through a 64-bit mixing function.
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

double SeededRandom::unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double SeededRandom::in_steps(double lo, double hi, double step) {
    if (!(hi > lo)) return lo;
    if (!(step > 0.0)) return lo + (hi - lo) * unit();
    // k in 0..n uniformly; n + 1 values, by rejection-free scaling of 53 bits.
    const double n = std::floor((hi - lo) / step + 1e-9);
    const double k = std::floor(unit() * (n + 1.0));
    return lo + std::min(k, n) * step;
}

std::uint64_t seed_from_text(const std::string& text) {
    std::uint64_t h = 0xCBF29CE484222325ull;  // FNV-1a 64 offset basis
    for (const char c : text) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001B3ull;  // FNV prime
    }
    return h & kMaxSeed;
}

}  // namespace splinelab::exercise
