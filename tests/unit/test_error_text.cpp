// Errors in the active locale: a state document that fails to read keeps its
// English message byte for byte (the CLI prints it, other tests compare it),
// and i18n::error_text shows the same failure translated, with the same
// values filled in, including the place an entry's message is wrapped in.
#include <doctest/doctest.h>

#include <string>

#include "i18n/catalog.hpp"
#include "i18n/error_text.hpp"
#include "state/curve_scene.hpp"
#include "state/scenes/inverse_kinematics.hpp"
#include "state/scenes/surface.hpp"

using namespace splinelab;
using namespace splinelab::state;

namespace {

// A catalog as the build makes it from a PO file: Korean's one plural form,
// under a locale of its own so that no other test's catalog stands in for it.
i18n::Catalog test_catalog() {
    Json messages = {
        {"{place} must be a pair of numbers [x, y]", "{place}은(는) 숫자 쌍 [x, y]여야 한다"},
        {"unknown field {field}", "알 수 없는 필드 {field}"},
        {"unsupported state version {version} (this build reads version {supported})",
         "지원하지 않는 상태 버전 {version} (이 빌드는 버전 {supported}을 읽는다)"},
        {"state must be a JSON object", "상태는 JSON 객체여야 한다"},
        {"{place}: {message}", "{place} — {message}"},
        {"{field} must be a number", "{field}은(는) 수여야 한다"},
        {"{field} must be a number from {low} to {high}, got {value}", "{field}은(는) {low}부터 {high}까지의 수여야 하는데 {value}이다"},
        {"expected a JSON object", "JSON 객체가 필요하다"},
        {"need at least {count} control points, got {got} (degree {degree})",
         "제어점이 {count}개 이상 필요한데 {got}개이다 (차수 {degree})"},
    };
    Json doc = {{"format", "splinelab-catalog"}, {"version", 1}, {"locale", "ko-x-error-text"}, {"name", "한국어"},
                {"plural", Json(std::vector<int>(200, 0))}, {"messages", messages}};
    auto catalog = i18n::Catalog::parse(doc.dump());
    REQUIRE_MESSAGE(catalog.ok(), catalog.error());
    return std::move(catalog).value();
}

Error curve_failure(const std::string& text) {
    auto doc = parse_scene_document(text);
    if (!doc) return doc.failure();
    auto scene = parse_curve_scene<glm::dvec2>(doc.value());
    REQUIRE_FALSE(scene.ok());
    return scene.failure();
}

Error ik_failure(const char* links) {
    auto ik = read_inverse_kinematics(Json::parse(std::string(R"({"links": )") + links + "}"));
    REQUIRE_FALSE(ik.ok());
    return ik.failure();
}

Json flat_net() {
    Json rows = Json::array();
    for (int i = 0; i < 4; ++i) {
        Json row = Json::array();
        for (int j = 0; j < 4; ++j) row.push_back(Json::array({i, j, 0}));
        rows.push_back(row);
    }
    return rows;
}

// One failing document: its English message, and its text under the test catalog.
struct Case {
    Error error;
    std::string english, translated;
};

std::vector<Case> cases() {
    std::vector<Case> out;
    out.push_back({curve_failure(R"({"version": 1, "demo": "bezier", "points": [[0, 0], [1, "x"]]})"),
                   R"("points"[1] must be a pair of numbers [x, y])", R"("points"[1]은(는) 숫자 쌍 [x, y]여야 한다)"});
    out.push_back({curve_failure(R"({"version": 1, "demo": "bezier", "points": [[0, 0], [1, 1]], "tensoin": 1})"),
                   R"(unknown field "tensoin")", R"(알 수 없는 필드 "tensoin")"});
    out.push_back({curve_failure(R"({"version": 2, "demo": "bezier"})"),
                   "unsupported state version 2 (this build reads version 1)",
                   "지원하지 않는 상태 버전 2 (이 빌드는 버전 1을 읽는다)"});
    out.push_back({curve_failure("[1, 2]"), "state must be a JSON object", "상태는 JSON 객체여야 한다"});
    // A fixed-degree curve whose points are too few: a math-layer message.
    out.push_back({[] {
                       auto doc = parse_scene_document(
                           R"({"version": 1, "demo": "bspline", "points": [[0, 0], [1, 1]], "degree": 3})");
                       REQUIRE(doc.ok());
                       auto scene = parse_curve_scene<glm::dvec2>(doc.value());
                       REQUIRE(scene.ok());
                       auto curve = build_curve<glm::dvec2>(scene.value());
                       REQUIRE_FALSE(curve.ok());
                       return curve.failure();
                   }(),
                   "need at least 4 control points, got 2 (degree 3)", "제어점이 4개 이상 필요한데 2개이다 (차수 3)"});
    // Nested: an entry's message with the entry's place before it.
    out.push_back({ik_failure(R"([{"length": 1}, {"length": 1, "min": "a"}])"), R"("links"[1]: "min" must be a number)",
                   R"("links"[1] — "min"은(는) 수여야 한다)"});
    out.push_back({ik_failure(R"([{"length": 1, "bogus": 2}, {"length": 1}])"), R"("links"[0]: unknown field "bogus")",
                   R"("links"[0] — 알 수 없는 필드 "bogus")"});
    out.push_back({ik_failure(R"([5, {"length": 1}])"), R"("links"[0]: expected a JSON object)",
                   R"("links"[0] — JSON 객체가 필요하다)"});
    {
        Json fields = {{"net", flat_net()}, {"camera", {{"yaw", 500}}}};
        auto surface = surface::read_surface(fields, OrbitCamera{});
        REQUIRE_FALSE(surface.ok());
        out.push_back({surface.failure(), R"("camera": "yaw" must be a number from -180 to 180, got 500)",
                       R"("camera" — "yaw"은(는) -180부터 180까지의 수여야 하는데 500이다)"});
    }
    return out;
}

}  // namespace

TEST_CASE("error_text: state errors keep their English message and translate as a whole") {
    const std::vector<Case> all = cases();
    for (const Case& c : all) {
        CAPTURE(c.english);
        CHECK(c.error.message == c.english);
        CHECK(i18n::error_text(c.error) == c.english);  // English installed: the message itself
    }
    i18n::install(test_catalog());
    for (const Case& c : all) {
        CAPTURE(c.english);
        CHECK(c.error.message == c.english);  // the CLI's text does not follow the locale
        CHECK(i18n::error_text(c.error) == c.translated);
    }
    i18n::install(i18n::Catalog());
    for (const Case& c : all) CHECK(i18n::error_text(c.error) == c.english);
}

TEST_CASE("error_text: a wrapped place keeps its field and code, and wraps compose") {
    const Error inner = make_error(ErrorCode::out_of_range, "min", "{field} must be a number", {{"field", "\"min\""}});
    const Error once = within_error(inner, "links[1]", "{place}: {message}", {{"place", "\"links\"[1]"}});
    const Error twice = within_error(once, "chain", "{place}: {message}", {{"place", "\"chain\""}});
    CHECK(once.code == ErrorCode::out_of_range);
    CHECK(once.field == "links[1]");
    CHECK(twice.field == "chain");
    CHECK(twice.message == R"("chain": "links"[1]: "min" must be a number)");
    i18n::install(test_catalog());
    CHECK(i18n::error_text(twice) == R"("chain" — "links"[1] — "min"은(는) 수여야 한다)");
    // A value that looks like a placeholder is filled in as it is, not read again.
    const Error odd = within_error(make_error(ErrorCode::invalid, N_("state must be a JSON object")), "",
                                   "{place}: {message}", {{"place", "{message}"}});
    CHECK(odd.message == "{message}: state must be a JSON object");
    CHECK(i18n::error_text(odd) == "{message} — 상태는 JSON 객체여야 한다");
    i18n::install(i18n::Catalog());
    CHECK(i18n::error_text(twice) == twice.message);
}
