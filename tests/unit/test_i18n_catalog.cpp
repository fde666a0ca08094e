// The runtime side of translation: the catalog the build makes of a PO file
// is read as input (a bad one is refused with a message naming the field),
// tr/trc/trn look messages up with English as the fallback, plurals follow
// the locale's table, and format fills named placeholders.
#include <string>

#include <doctest/doctest.h>

#include "i18n/catalog.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"

using namespace splinelab;

namespace {

// A Russian-like rule, so the table's three forms and its n >= 200 rule are
// exercised: form 0 for n % 10 == 1 (not 11), 1 for 2-4 (not 12-14), else 2.
std::string three_form_table() {
    std::string t = "[";
    for (int n = 0; n < 200; ++n) {
        const int form = n % 10 == 1 && n % 100 != 11 ? 0 : n % 10 >= 2 && n % 10 <= 4 && (n % 100 < 10 || n % 100 >= 20) ? 1 : 2;
        t += (n ? "," : "") + std::to_string(form);
    }
    return t + "]";
}

std::string catalog_json(const std::string& plural, const std::string& messages) {
    return R"({"format": "splinelab-catalog", "version": 1, "locale": "xx", "name": "Test", "plural": )" + plural +
           R"(, "messages": )" + messages + "}";
}

struct EnglishAfter {
    ~EnglishAfter() { i18n::install(i18n::Catalog()); }
};

}  // namespace

TEST_CASE("tr, trc and trn read the installed catalog and fall back to English") {
    EnglishAfter english;
    const std::string messages = R"({"Closed curve": "Kurve zu", "overlay\u0004Points": "Punkte",
        "{count} point": ["{count} Punkt-A", "{count} Punkt-B", "{count} Punkt-C"]})";
    Result<i18n::Catalog> c = i18n::Catalog::parse(catalog_json(three_form_table(), messages));
    REQUIRE_MESSAGE(c.ok(), c.error());
    CHECK(c->locale() == "xx");
    i18n::install(std::move(c).value());
    CHECK(i18n::active_locale() == "xx");
    CHECK(std::string(i18n::tr("Closed curve")) == "Kurve zu");
    CHECK(std::string(i18n::tr("Not in the catalog")) == "Not in the catalog");
    CHECK(std::string(i18n::trc("overlay", "Points")) == "Punkte");
    CHECK(std::string(i18n::tr("Points")) == "Points");  // the context is part of the key
    CHECK(std::string(i18n::trn("{count} point", "{count} points", 1)) == "{count} Punkt-A");
    CHECK(std::string(i18n::trn("{count} point", "{count} points", 3)) == "{count} Punkt-B");
    CHECK(std::string(i18n::trn("{count} point", "{count} points", 11)) == "{count} Punkt-C");
    // Past the table: the entry for 100 + n % 100.
    CHECK(std::string(i18n::trn("{count} point", "{count} points", 1001)) == "{count} Punkt-A");
    CHECK(std::string(i18n::trn("{count} point", "{count} points", 1012)) == "{count} Punkt-C");
    CHECK(std::string(i18n::trn("{count} point", "{count} points", 1022)) == "{count} Punkt-B");
    i18n::install(i18n::Catalog());
    CHECK(i18n::active_locale() == "en");
    CHECK(std::string(i18n::tr("Closed curve")) == "Closed curve");
    CHECK(std::string(i18n::trn("{count} point", "{count} points", 1)) == "{count} point");
    CHECK(std::string(i18n::trn("{count} point", "{count} points", 0)) == "{count} points");
}

TEST_CASE("a pointer tr returned stays valid after another catalog is installed") {
    EnglishAfter english;
    i18n::install(i18n::Catalog::parse(catalog_json(three_form_table(), R"({"Hull": "Huelle"})")).value());
    const char* hull = i18n::tr("Hull");
    i18n::install(i18n::Catalog());
    i18n::install(i18n::Catalog::parse(catalog_json(three_form_table(), R"({"Hull": "Enveloppe"})")).value());
    CHECK(std::string(hull) == "Huelle");
    CHECK(std::string(i18n::tr("Hull")) == "Enveloppe");
}

TEST_CASE("format fills named placeholders, keeps escaped braces and unknown names") {
    CHECK(i18n::format("P{index} moved to ({x}, {y}).", {{"index", 2}, {"x", "1.50"}, {"y", "\u22122.00"}}) ==
          "P2 moved to (1.50, \u22122.00).");
    CHECK(i18n::format("{y} then {x}", {{"x", "a"}, {"y", "b"}}) == "b then a");  // the translator's order
    CHECK(i18n::format("{{literal}} {n}", {{"n", 3u}}) == "{literal} 3");
    CHECK(i18n::format("{missing} stays", {}) == "{missing} stays");
    CHECK(i18n::format("{unclosed", {{"unclosed", "x"}}) == "{unclosed");
}

TEST_CASE("an Error's template is translated with its values; its English message is unchanged") {
    EnglishAfter english;
    const Error e = make_error(ErrorCode::too_few_points, "points", N_("{field} needs at least {count} points"),
                               {{"field", "\"points\""}, {"count", "2"}});
    CHECK(e.message == "\"points\" needs at least 2 points");
    CHECK(i18n::error_text(e) == e.message);
    const Error fixed = make_error(ErrorCode::invalid, N_("The knots must not decrease."), "knots");
    i18n::install(i18n::Catalog::parse(catalog_json(three_form_table(),
        R"({"{field} needs at least {count} points": "{field}: mindestens {count} Punkte",
            "The knots must not decrease.": "Knoten fallen nicht."})")).value());
    CHECK(i18n::error_text(e) == "\"points\": mindestens 2 Punkte");
    CHECK(i18n::error_text(fixed) == "Knoten fallen nicht.");
    CHECK(e.message == "\"points\" needs at least 2 points");
}

TEST_CASE("a bad catalog is refused with a message naming the field") {
    const auto refused = [](const std::string& json, const char* field) {
        Result<i18n::Catalog> c = i18n::Catalog::parse(json);
        REQUIRE_FALSE(c.ok());
        CHECK(c.failure().field == field);
        CHECK_FALSE(c.error().empty());
    };
    refused("not json", "");
    refused("[]", "");
    refused(R"({"format": "other", "version": 1})", "format");
    refused(R"({"format": "splinelab-catalog", "version": 2})", "format");
    refused(R"({"format": "splinelab-catalog", "version": 1, "locale": "", "name": "x"})", "locale");
    refused(R"({"format": "splinelab-catalog", "version": 1, "locale": "xx", "name": "x", "plural": [0, 1]})", "plural");
    std::string big_form = "[9";
    for (int n = 1; n < 200; ++n) big_form += ",0";
    refused(catalog_json(big_form + "]", "{}"), "plural");
    refused(catalog_json(three_form_table(), "[]"), "messages");
    refused(catalog_json(three_form_table(), R"({"a": 3})"), "messages");
    refused(catalog_json(three_form_table(), R"({"a": [1]})"), "messages");
    refused(catalog_json(three_form_table(), R"({"a": []})"), "messages");
    refused(std::string(5u << 20, ' '), "");
}
