// Spline Lab's own random numbers for seeded variants: SplitMix64 (Steele,
// Lea and Flood 2014), integer arithmetic only, so a seed gives the same
// values natively and in WebAssembly. The standard library's distributions
// differ between implementations, so none is used.
#pragma once

#include <cstdint>
#include <string>

namespace splinelab::exercise {

// Seeds are integers below 2^53, so that a page's JavaScript holds them exactly.
inline constexpr std::uint64_t kMaxSeed = (std::uint64_t(1) << 53) - 1;

class SeededRandom {
public:
    explicit SeededRandom(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next();
    // A double in [0, 1) from the top 53 bits: exact, the same everywhere.
    double unit();
    // lo + k * step within [lo, hi] for a uniformly drawn k (step 0: lo + (hi - lo) * unit()).
    double in_steps(double lo, double hi, double step);

private:
    std::uint64_t state_;
};

// A text seed (a learner id) as a seed: 64-bit FNV-1a of its bytes, masked to kMaxSeed.
std::uint64_t seed_from_text(const std::string& text);

}  // namespace splinelab::exercise
