// Every example document in docs/state-format.md loads into the app as it
// stands, for every demo, and round-trips: load -> save -> load gives the same
// scene. The documentation and the validator cannot drift apart.
#include <doctest/doctest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "ui_harness.hpp"

TEST_CASE("every JSON example in docs/state-format.md loads into its demo") {
    std::ifstream in(SPLINELAB_STATE_FORMAT_DOC);
    REQUIRE(in);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string doc = ss.str();
    const std::regex block("```json\\n([\\s\\S]*?)```");
    std::set<std::string> demos;
    splinelab::test::UiHarness ui("bezier");
    for (auto it = std::sregex_iterator(doc.begin(), doc.end(), block); it != std::sregex_iterator(); ++it) {
        const std::string text = (*it)[1].str();
        const auto json = splinelab::state::Json::parse(text, nullptr, false);
        REQUIRE_MESSAGE(!json.is_discarded(), text);
        CAPTURE(text);
        CHECK(ui.app().set_state_json(text).error() == "");
        CHECK(ui.app().demo_id() == json["demo"].get<std::string>());
        ui.frames(2);  // and it draws
        // What the app saves loads back to the same scene (saved again: equal).
        const std::string saved = ui.app().state_json();
        splinelab::test::UiHarness again("bezier");
        CHECK(again.app().set_state_json(saved).error() == "");
        CHECK(again.app().state_json() == saved);
        demos.insert(json["demo"].get<std::string>());
    }
    // One example at least for every registered demo.
    for (const auto* info : splinelab::ui::DemoRegistry::instance().list()) CHECK_MESSAGE(demos.count(info->id) == 1, info->id);
}

// A page's module carries its own demo only (web/CMakeLists.txt), so a scene
// saved on another page must be refused by name, with the demos that are here.
TEST_CASE("a scene for a demo that is not here is refused, naming the demos that are") {
    splinelab::test::UiHarness ui("hermite");
    const std::string before = ui.app().state_json();
    const std::string error = ui.set_state(splinelab::state::Json{{"version", 1}, {"demo", "spirograph"}});
    CHECK(error.find("unknown demo \"spirograph\"") != std::string::npos);
    CHECK(error.find("the demos here: ") != std::string::npos);
    for (const auto* info : splinelab::ui::DemoRegistry::instance().list()) CHECK(error.find(info->id) != std::string::npos);
    CHECK(ui.app().demo_id() == "hermite");
    CHECK(ui.app().state_json() == before);
}
