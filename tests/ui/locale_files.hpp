// The catalogs and locale fonts the build makes (cmake/Catalogs.cmake), for
// tests that run the UI in another language: the same files the site serves.
#pragma once

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "ui/app.hpp"

namespace splinelab::test {

inline std::string read_locale_file(const std::string& relative) {
    std::ifstream in(std::string(SPLINELAB_LOCALE_DIR) + "/" + relative, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Installs `locale` ("en": English) in the app, as the pages and --lang do;
// the font atlas is rebuilt at the next frame.
inline void use_locale(ui::App& app, const std::string& locale) {
    if (locale == "en") {
        REQUIRE(app.set_locale({}, {}).ok());
        return;
    }
    const std::string catalog = read_locale_file(locale + ".json");
    REQUIRE_MESSAGE(!catalog.empty(), "no catalog for " << locale << " in " << SPLINELAB_LOCALE_DIR);
    const std::string font = read_locale_file("fonts/" + locale + ".ttf");
    const Result<void> done = app.set_locale(catalog, std::vector<unsigned char>(font.begin(), font.end()));
    REQUIRE_MESSAGE(done.ok(), done.error());
}

}  // namespace splinelab::test
