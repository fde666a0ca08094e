// A number typed by a person, the inverse of decimal_text (number_text.hpp):
// the pages and the panel show negatives with U+2212, so a value copied from
// them must read back, and so must the ASCII hyphen a keyboard types.
#pragma once

#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

namespace splinelab {

// "-1.5", "−1.5", " 2e−3 " and the like; nothing for an empty text, trailing
// words, or a value that is not finite. strtod reads in the "C" locale, which
// no part of the program changes, so the decimal point is always ".".
inline std::optional<double> parse_decimal_text(std::string_view text) {
    std::string ascii;
    ascii.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text.compare(i, 3, "\u2212") == 0) {
            ascii += '-';
            i += 2;
        } else {
            ascii += text[i];
        }
    }
    const std::size_t first = ascii.find_first_not_of(" \t");
    if (first == std::string::npos) return std::nullopt;
    const char* begin = ascii.c_str() + first;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    while (end && (*end == ' ' || *end == '\t')) ++end;
    if (end == begin || !end || *end != '\0' || !std::isfinite(v)) return std::nullopt;
    return v;
}

}  // namespace splinelab
