// A number as a short text for messages and SVG attributes: printf's %g, the
// same digits as an ostream's default, without pulling iostreams and locales
// into the web module (about 80 KiB of code before gzip).
#pragma once

#include <cstdio>
#include <string>

namespace splinelab {

inline std::string number_text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

}  // namespace splinelab
