// A number read back from a panel's table cell or label, as std::stod reads
// it (a unit after it is left): the panel writes minus as U+2212, the
// keyboard's hyphen is what stod knows.
#pragma once

#include <string>

namespace splinelab::test {

inline double cell_number(std::string text) {
    const std::string minus = "\u2212";
    for (std::size_t at = text.find(minus); at != std::string::npos; at = text.find(minus, at)) text.replace(at, minus.size(), "-");
    return std::stod(text);
}

}  // namespace splinelab::test
