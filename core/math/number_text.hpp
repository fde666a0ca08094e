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

// printf's text of one number ("-0.25", "1.5e-07") as people read it:
// U+2212 for the sign and for an exponent's minus (a screen reader says
// "minus", a hyphen it may skip), never "−0.00" for a value that rounds to
// zero, nor "−nan".
inline std::string minus_sign_text(std::string printed) {
    if (!printed.empty() && printed[0] == '-') {
        const std::string mantissa = printed.substr(1, printed.find_first_of("eE") - 1);
        if (mantissa.find_first_not_of("0.") == std::string::npos || mantissa.find("nan") != std::string::npos)
            printed.erase(0, 1);
    }
    std::string out;
    for (char c : printed) out += c == '-' ? std::string("\u2212") : std::string(1, c);
    return out;
}

// A number with `decimals` decimals as people read it (minus_sign_text);
// "undefined" for NaN and infinity.
inline std::string decimal_text(double v, int decimals) {
    if (!std::isfinite(v)) return "undefined";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return minus_sign_text(buf);
}

}  // namespace splinelab
