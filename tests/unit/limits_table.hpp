// A format document's "Limits" table against the header that holds the
// bounds: the same names, and each value as the compiler sees it. The state
// format (test_state_limits.cpp) and the exercise format
// (test_exercise_doc.cpp) keep their tables in step this way.
#pragma once

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include <doctest/doctest.h>

namespace splinelab::test {

inline std::string read_text(const char* path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// `values`: every constant of the header by name, as the test compiles it.
inline void check_limits_table(const std::string& doc, const std::string& header,
                               const std::map<std::string, double>& values) {
    const auto limits = doc.find("## Limits");
    REQUIRE(limits != std::string::npos);
    REQUIRE(!header.empty());
    const std::string section = doc.substr(limits);
    std::map<std::string, double> in_doc;
    const std::regex row(R"(\n\| `(k[A-Za-z]+)` \| ([0-9.e+-]+) \|)");
    for (std::sregex_iterator it(section.begin(), section.end(), row), end; it != end; ++it)
        in_doc[(*it)[1]] = std::stod((*it)[2]);
    std::map<std::string, bool> in_header;
    const std::regex constant(R"(inline constexpr [A-Za-z0-9:_ ]+ (k[A-Za-z]+) =)");
    for (std::sregex_iterator it(header.begin(), header.end(), constant), end; it != end; ++it)
        in_header[(*it)[1]] = true;

    CHECK(in_header.size() == values.size());
    CHECK(in_doc.size() == in_header.size());
    for (const auto& entry : in_header) {
        const std::string& name = entry.first;  // not a structured binding: CAPTURE is a lambda
        CAPTURE(name);
        REQUIRE(values.count(name) == 1);
        REQUIRE(in_doc.count(name) == 1);
        const double want = values.at(name);
        CHECK(std::abs(in_doc.at(name) - want) <= 1e-15 * std::abs(want));
    }
}

}  // namespace splinelab::test
