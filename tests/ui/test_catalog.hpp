// A small hand-made catalog for tests that run the UI in another language
// without the build's catalogs: the messages as the catalog's JSON writes
// them ("msgid": "text", "ctx\u0004msgid": "text", "singular": ["form 0"]).
#pragma once

#include <string>
#include <utility>

#include <doctest/doctest.h>

#include "i18n/catalog.hpp"

namespace splinelab::test {

// A one-form language (every n takes form 0, as Korean does): 200 zeros.
inline std::string zero_plural_table() {
    std::string table = "[";
    for (int n = 0; n < 200; ++n) table += n ? ",0" : "0";
    return table + "]";
}

// Installs the catalog of `messages` (the inside of its "messages" object).
// install() keeps one catalog per locale, so each test's catalog has a
// locale of its own. i18n::install(i18n::Catalog()) brings English back.
inline void install_test_catalog(const std::string& locale, const std::string& messages) {
    const std::string json = R"({"format": "splinelab-catalog", "version": 1, "locale": ")" + locale +
                             R"(", "name": "Test", "plural": )" + zero_plural_table() + R"(, "messages": {)" +
                             messages + "}}";
    Result<i18n::Catalog> catalog = i18n::Catalog::parse(json);
    REQUIRE_MESSAGE(catalog.ok(), catalog.error());
    i18n::install(std::move(catalog).value());
}

}  // namespace splinelab::test
