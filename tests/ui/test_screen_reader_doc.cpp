// docs/accessibility.md's "## What a screen-reader user hears on each demo"
// is generated from what the mirror holds for each demo's default scene (its
// controls, result tables and description, accessibility_model.cpp) and the
// announcement of one keyboard move: this test regenerates it and compares.
// To update the doc after changing a description, run the UI tests with
// SPLINELAB_WRITE_SCREEN_READER_DOC=1.
#include <sstream>

#include <doctest/doctest.h>

#include "generated_doc_section.hpp"
#include "ui/accessibility_model.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using splinelab::test::UiHarness;

namespace {

std::string joined(const state::Json& list, const char* key) {
    std::string out;
    for (const auto& item : list) out += (out.empty() ? "" : ", ") + item[key].get<std::string>();
    return out.empty() ? "none" : out;
}

std::string screen_reader_section() {
    std::ostringstream out;
    out << "## What a screen-reader user hears on each demo\n\n"
        << "Generated from the declarations and each demo's default scene by\n"
        << "tests/ui/test_screen_reader_doc.cpp (run the UI tests with `SPLINELAB_WRITE_SCREEN_READER_DOC=1`\n"
        << "to rewrite it). For each demo: the mirror's controls (the panel's labels), its result tables, the\n"
        << "description (the canvas's accessible description and the app's explanation panel), and the\n"
        << "announcement after the arrow key moves the first point. Every demo also has the points table.\n";
    for (const auto* info : ui::DemoRegistry::instance().list()) {
        UiHarness ui(info->id);
        const state::Json mirror = state::Json::parse(ui::accessibility_json(ui.app()));
        ui.app().take_announcement();
        ui.type("]");
        ui.key(ImGuiKey_RightArrow);
        const std::string moved = ui.app().take_announcement();
        out << "\n### " << info->title << " (`" << info->id << "`)\n\n"
            << "- Controls: " << joined(mirror["controls"], "label") << "\n"
            << "- Result tables: " << joined(mirror["tables"], "caption") << "\n"
            << "- Description: \"" << mirror["description"].get<std::string>() << "\"\n"
            << "- After `]` and the right arrow: \"" << moved << "\"\n";
    }
    return out.str();
}

}  // namespace

TEST_CASE("docs/accessibility.md: what a screen reader hears on each demo is what the core says") {
    test::check_generated_section(SPLINELAB_ACCESSIBILITY_DOC, "## What a screen-reader user hears on each demo\n",
                                  screen_reader_section(), "SPLINELAB_WRITE_SCREEN_READER_DOC");
}
