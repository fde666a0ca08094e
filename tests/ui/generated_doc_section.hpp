// A "## " section of a Markdown document that a test generates from the
// declarations: the test compares the document's section with the generated
// one, or rewrites it when the environment variable `rewrite_env` is set.
#pragma once

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <doctest/doctest.h>

namespace splinelab::test {

// The section from its heading to the next "## " heading (or the end);
// begin = end = the document's size when there is none.
inline std::string section_of(const std::string& doc, const std::string& heading, std::size_t* begin,
                              std::size_t* end) {
    *begin = doc.find(heading);
    if (*begin == std::string::npos) {
        *begin = *end = doc.size();
        return {};
    }
    *end = doc.find("\n## ", *begin + heading.size());
    *end = *end == std::string::npos ? doc.size() : *end + 1;
    return doc.substr(*begin, *end - *begin);
}

// `expected` starts with `heading` ("## Keyboard map\n"). A missing section
// is appended at the end when rewriting.
inline void check_generated_section(const char* path, const std::string& heading, const std::string& expected,
                                    const char* rewrite_env) {
    std::string doc;
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        doc = s.str();
    }
    std::size_t begin = 0, end = 0;
    const std::string actual = section_of(doc, heading, &begin, &end);
    if (std::getenv(rewrite_env)) {
        if (doc.empty()) doc = "# Accessibility\n\n";
        const std::string before = doc.substr(0, begin), after = doc.substr(end);
        std::ofstream(path, std::ios::binary) << before << (before.empty() || before.back() == '\n' ? "" : "\n")
                                              << expected << (after.empty() ? "" : "\n") << after;
        MESSAGE("rewrote \"" << heading.substr(0, heading.size() - 1) << "\" in " << path);
        return;
    }
    const auto trimmed = [](std::string s) {
        while (!s.empty() && s.back() == '\n') s.pop_back();
        return s;
    };
    INFO("regenerate with " << rewrite_env << "=1; expected:\n" << expected);
    CHECK(trimmed(actual) == trimmed(expected));
}

}  // namespace splinelab::test
