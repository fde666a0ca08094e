// The spoken texts in another language: a point's move is announced and the
// scene described in whole translated sentences from a small hand-made
// catalog, the numbers still in the page's notation (decimal point, U+2212
// minus); a list is joined by the catalog's separator; and English again once
// the English catalog is back.
#include <string>

#include <doctest/doctest.h>

#include "i18n/catalog.hpp"
#include "test_catalog.hpp"
#include "ui/description.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using splinelab::test::install_test_catalog;
using splinelab::test::UiHarness;

namespace {

// English again when the test ends, also when a REQUIRE stopped it early.
struct EnglishAtEnd {
    ~EnglishAtEnd() { i18n::install(i18n::Catalog()); }
};

}  // namespace

TEST_CASE("locale: a point's move is announced and the scene described in the catalog's sentences") {
    UiHarness ui("bezier");
    const EnglishAtEnd english_at_end;
    ui.frames(2);
    ui.app().take_announcement();
    const std::size_t n = ui.app().handle_infos().size();
    REQUIRE(n >= 2);
    install_test_catalog("x-descriptions", R"(
        "{name} moved to {point}.": "{name}을(를) {point}(으)로 옮겼습니다.",
        "control point": "제어점",
        "counted noun\u0004{count} {noun}": "{noun} {count}개",
        "list separator\u0004, ": " · ",
        "No exercise is open": "열린 연습 문제가 없습니다",
        "{points}, from {first} {first_point} to {last} {last_point}.": "{points}: {first} {first_point}부터 {last} {last_point}까지."
    )");

    REQUIRE(ui.app().move_handle(0, {-1.5, 2.0}).ok());
    ui.frames(1);
    const std::string said = ui.app().take_announcement();
    CHECK_MESSAGE(said.rfind("P0을(를) (\u22121.50, 2.00)(으)로 옮겼습니다.", 0) == 0, said);
    CHECK(said.find("moved to") == std::string::npos);

    // The first sentence after the title: the points by role, the first and
    // the last one where they are, in the catalog's word order.
    const std::string described = ui.app().describe();
    const std::string points = "제어점 " + std::to_string(n) + "개: P0 (\u22121.50, 2.00)부터 P" + std::to_string(n - 1) + " (";
    CHECK_MESSAGE(described.find(points) != std::string::npos, described);
    CHECK(described.find(std::to_string(n) + " control points") == std::string::npos);
    CHECK(ui::listed({"P0", "P1", "P2"}) == "P0 · P1 · P2");
    // A refusal is said in the catalog's words too, its English kept for the host.
    const Result<void> refused = ui.app().exercise_command(R"({"action": "check"})");
    CHECK(refused.error() == "No exercise is open");
    CHECK(ui.app().visible_notice() == "열린 연습 문제가 없습니다.");

    // English again, word for word as before.
    i18n::install(i18n::Catalog());
    REQUIRE(ui.app().move_handle(0, {-1.25, 2.0}).ok());
    ui.frames(1);
    CHECK(ui.app().take_announcement().rfind("P0 moved to (\u22121.25, 2.00).", 0) == 0);
    CHECK(ui.app().describe().find(std::to_string(n) + " control points, from P0 (\u22121.25, 2.00) to P") != std::string::npos);
    CHECK(ui::listed({"P0", "P1", "P2"}) == "P0, P1, P2");
}
