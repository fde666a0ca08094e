// docs/accessibility.md's "## Keyboard map" is generated from the
// declarations (the shell's keys, each demo's overlays, controls and
// commands): this test regenerates it and compares. To update the doc after
// changing a key, run the UI tests with SPLINELAB_WRITE_KEYBOARD_MAP=1.
#include <algorithm>
#include <sstream>

#include <doctest/doctest.h>

#include "generated_doc_section.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using splinelab::test::UiHarness;

namespace {

std::string code(const std::string& key) { return "`" + key + "`"; }

using Row = std::pair<std::string, std::string>;  // key, action

std::vector<Row> rows_of(const ui::KeyMap& keys) {
    std::vector<Row> rows;
    for (const ui::KeyBinding& b : keys.bindings()) rows.emplace_back(ui::key_name(b.key), b.label);
    return rows;
}

void table(std::ostringstream& out, const std::vector<Row>& rows) {
    out << "| Key | Action |\n| --- | --- |\n";
    for (const auto& [key, what] : rows) out << "| " << code(key) << " | " << what << " |\n";
}

std::string keyboard_map_section() {
    // Keys every demo has, then each demo's own.
    std::vector<std::pair<const ui::DemoInfo*, std::vector<Row>>> demos;
    for (const auto* info : ui::DemoRegistry::instance().list()) {
        UiHarness ui(info->id);
        demos.emplace_back(info, rows_of(ui.app().key_map()));
    }
    std::vector<Row> common;
    for (const Row& r : demos.front().second)
        if (std::all_of(demos.begin(), demos.end(), [&](const auto& d) {
                return std::find(d.second.begin(), d.second.end(), r) != d.second.end();
            }))
            common.push_back(r);
    std::ostringstream out;
    out << "## Keyboard map\n\n"
        << "Generated from the declarations by tests/ui/test_keyboard_map_doc.cpp (run the UI tests with\n"
        << "`SPLINELAB_WRITE_KEYBOARD_MAP=1` to rewrite it). The same keys work on the web page and in the\n"
        << "desktop app; the help overlay (`?`) lists them for the demo on screen.\n\n"
        << "### Every demo\n\n";
    std::vector<Row> every = ui::App::canvas_keys();
    every.insert(every.end(), common.begin(), common.end());
    table(out, every);
    for (const auto& [info, rows] : demos) {
        std::vector<Row> own;
        for (const Row& r : rows)
            if (std::find(common.begin(), common.end(), r) == common.end()) own.push_back(r);
        out << "\n### " << info->title << " (" << code(info->id) << ")\n\n";
        if (own.empty()) out << "No keys of its own.\n";
        else table(out, own);
    }
    return out.str();
}

}  // namespace

TEST_CASE("docs/accessibility.md: the keyboard map is the one the declarations make") {
    test::check_generated_section(SPLINELAB_ACCESSIBILITY_DOC, "## Keyboard map\n", keyboard_map_section(),
                                  "SPLINELAB_WRITE_KEYBOARD_MAP");
}
