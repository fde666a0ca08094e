// One rule set per format (docs/state-format.md, "There is one reader"): every
// document that the state reader accepts as the CLI reads it, the app
// accepts too, and a document that one refuses the other refuses with the
// same message. The documents are every example of docs/state-format.md, the
// fuzz regressions of both state targets, and the documents that once split
// the two (tests/fuzz/regression/app_load/).
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/curve_document.hpp"
#include "exercise/scene_model.hpp"
#include "exercise/scene_support.hpp"
#include "state/overlay_names.hpp"
#include "ui_harness.hpp"
#include "../unit/state_corpus.hpp"

namespace {

using splinelab::Result;

using Document = splinelab::test::StateDocument;
using splinelab::test::file_text;

// The verdict of the state reader as the CLI reads the document: a curve
// demo as `splinelab state` reads it (cli::with_curve_scene, before it
// prints), any other demo as `splinelab check --validate` reads an
// exercise's start (the exercise layer's SceneModel, through the demo's
// core/state reader). "" when accepted, else the message the CLI prints.
std::string state_verdict(const std::string& text) {
    namespace cli = splinelab::cli;
    auto doc = cli::parse_local_document(text);
    if (doc && !splinelab::state::is_curve_demo(doc->demo)) {
        const auto model = splinelab::exercise::SceneModel::load(splinelab::state::Json::parse(text));
        return model ? "" : model.error();
    }
    const auto read = cli::with_curve_scene<bool>(std::move(doc), [](const auto&, const auto&) -> Result<bool> {
        return true;
    });
    return read ? "" : read.error();
}

}  // namespace

TEST_CASE("the app and the CLI's state reader give every document the same verdict and message") {
    splinelab::exercise::use_every_scene_support();
    const auto docs = splinelab::test::state_corpus();
    REQUIRE(docs.size() > 40);
    int disagreements = 0;
    for (const Document& d : docs) {
        CAPTURE(d.name);
        CAPTURE(d.text);
        const std::string cli = state_verdict(d.text);
        splinelab::test::UiHarness ui("bezier");
        const std::string before = ui.app().state_json();
        const std::string app = ui.app().set_state_json(d.text).error();
        if (app != cli) {
            ++disagreements;
            MESSAGE(d.name << "\n  cli: " << (cli.empty() ? "accepted" : cli) << "\n  app: " << (app.empty() ? "accepted" : app));
        }
        CHECK(app == cli);
        if (app.empty()) {
            ui.frames(2);  // and it draws
        } else {
            CHECK(ui.app().state_json() == before);  // a refused document changes nothing
        }
    }
    CHECK(disagreements == 0);
}

// The names that the state reader accepts in "overlays" are the ones each
// demo declares (with their labels and shortcuts) for its checkboxes.
TEST_CASE("every demo's overlays are the state reader's overlay names") {
    for (const auto* info : splinelab::ui::DemoRegistry::instance().list()) {
        std::vector<std::string> declared;
        for (const auto& spec : info->overlays) declared.push_back(spec.key);
        CHECK_MESSAGE(declared == splinelab::state::overlay_names(info->id), info->id);
    }
}

// A valid document that a page cannot show as written loads anyway, and
// the notice says how it is shown (docs/state-format.md, "Shown otherwise
// than written").
TEST_CASE("a document shown otherwise than written loads with a notice") {
    const std::pair<const char*, const char*> cases[] = {
        {"bezier-3d-points.json", "points are 3D"},
        {"bezier-joints-outside-spline-mode.json", "are not used"},
        {"bezier-closed-outside-spline-mode.json", "are not used"},
        {"bezier-t-past-the-end.json", "t = 2.50 lies outside the curve's parameter range, so the point is shown at t = 1.00."},
        {"hermite-t-past-the-end.json", "t = 7.00 lies outside"},
        {"lagrange-t-outside-params.json", "t = 5.00 lies outside"},
        {"bspline-t-past-the-end.json", "t = 1.50 lies outside"},
    };
    for (const auto& c : cases) {
        // Named copies: clang 14 refuses a structured binding inside CAPTURE's lambda.
        const std::string file = c.first, notice = c.second;
        CAPTURE(file);
        splinelab::test::UiHarness ui("bezier");
        const auto path = std::filesystem::path(SPLINELAB_FUZZ_REGRESSION_DIR) / "app_load" / file;
        REQUIRE(ui.app().set_state_json(file_text(path)).error() == "");
        CHECK(ui.app().visible_notice().find(notice) != std::string::npos);
        // What the page saves is the scene as shown: it loads with no notice.
        splinelab::test::UiHarness again("bezier");
        REQUIRE(again.app().set_state_json(ui.app().state_json()).error() == "");
        CHECK(again.app().visible_notice() == "");
    }
}
