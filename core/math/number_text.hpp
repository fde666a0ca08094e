// A number as a short text for messages and SVG attributes: printf's %g, the
// same digits as an ostream's default, without pulling iostreams and locales
// into the web module (about 80 KiB of code before gzip).
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace splinelab {

inline std::string number_text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// A number with `decimals` decimals as people read it: U+2212 for minus
// (a screen reader says "minus", a hyphen it may skip), never "−0.00";
// "undefined" for NaN and infinity.
inline std::string decimal_text(double v, int decimals) {
    if (!std::isfinite(v)) return "undefined";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v));
    const bool zero = std::string(buf).find_first_not_of("0.") == std::string::npos;
    return (v < 0 && !zero ? "\u2212" : "") + std::string(buf);
}

}  // namespace splinelab
