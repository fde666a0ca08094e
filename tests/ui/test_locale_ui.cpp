// The shell shows the declarations' texts in the active language: a
// control's label, help and options in the panel and in the page's mirror,
// the key map, the notices and the announcements, from a small hand-made
// catalog; and English again once the English catalog is back.
#include <string>

#include <doctest/doctest.h>
#include <imgui_internal.h>

#include "i18n/catalog.hpp"
#include "i18n/translate.hpp"
#include "test_catalog.hpp"
#include "ui/accessibility_model.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using splinelab::test::UiHarness;

namespace {

void install_english() { i18n::install(i18n::Catalog()); }

// English again when a test ends, also when a REQUIRE stopped it early.
struct EnglishAtEnd {
    ~EnglishAtEnd() { install_english(); }
};

const state::Json* control_entry(const state::Json& controls, const std::string& name) {
    for (const state::Json& c : controls)
        if (c["name"] == name) return &c;
    return nullptr;
}

std::string key_label(ui::App& app, char key) {
    const ui::KeyMap keys = app.key_map();
    for (const ui::KeyBinding& b : keys.bindings())
        if (b.key == key) return b.label;
    return {};
}

// The text draw_control puts on screen for `control`, as ImGui's log records it.
std::string drawn_text(const ui::Control& control) {
    ImGui::NewFrame();
    ImGui::Begin("##locale probe");
    ImGui::LogToBuffer();
    ui::Controls one{control};
    ui::draw_control(control, ui::label_column(one));
    const std::string text = GImGui->LogBuffer.c_str();
    ImGui::LogFinish();
    ImGui::End();
    ImGui::Render();
    return text;
}

}  // namespace

TEST_CASE("locale: the mirror, the key map, the notices and the announcements show the catalog's texts") {
    UiHarness ui("bezier");
    const EnglishAtEnd english_at_end;
    test::install_test_catalog("x-ui-shell", R"json(
        "Shape": "모양",
        "One curve": "곡선 하나",
        "One Bezier curve of any degree, or a path of cubic segments.": "임의 차수의 베지에 곡선 하나 또는 3차 구간의 경로.",
        "Elevate degree": "차수 올리기",
        "fit the view": "화면에 맞추기",
        "Could not load the state: {reason}.": "상태를 불러올 수 없습니다: {reason}.",
        "unknown demo \"{demo}\" (the demos here: {demos})": "알 수 없는 데모 \"{demo}\"",
        "Deleted a point; {count} point left.": ["점을 삭제했습니다. {count}개 남음."]
    )json");
    ui.frames(1);

    // The mirror: the id stays, the texts are translated.
    const state::Json controls = state::Json::parse(ui.app().controls_json());
    const state::Json* mode = control_entry(controls, "mode");
    REQUIRE(mode);
    CHECK((*mode)["label"] == "모양");
    CHECK((*mode)["help"] == "임의 차수의 베지에 곡선 하나 또는 3차 구간의 경로.");
    CHECK((*mode)["choices"][0] == "곡선 하나");
    CHECK((*mode)["choices"][1] == "Spline path");  // not in the catalog: English
    const state::Json a11y = state::Json::parse(ui::accessibility_json(ui.app()));
    const state::Json* mirrored = control_entry(a11y["controls"], "mode");
    REQUIRE(mirrored);
    CHECK((*mirrored)["label"] == "모양");

    // The key map: a shell key and a control's key.
    CHECK(key_label(ui.app(), 'f') == "화면에 맞추기");
    CHECK(key_label(ui.app(), 'e') == "차수 올리기");
    CHECK(ui::visible_label(ui.app().control("elevate")->spec) == "차수 올리기  [e]");

    // A notice with an error's translated template inside a translated sentence.
    CHECK(!ui.set_state(test::scene_doc("no-such-demo", state::Json::object())).empty());
    CHECK(ui.app().visible_notice() == "상태를 불러올 수 없습니다: 알 수 없는 데모 \"no-such-demo\".");

    // A plural through the catalog's table: 3 left takes form 0, the only one.
    REQUIRE(ui.app().select_handle(0));
    REQUIRE(ui.app().delete_handle(0).ok());
    bool heard = false;
    for (const std::string& a : ui.announcements(3)) heard = heard || a.find("점을 삭제했습니다. 3개 남음.") == 0;
    CHECK(heard);

    // English again.
    install_english();
    ui.frames(1);
    const state::Json english = state::Json::parse(ui.app().controls_json());
    CHECK((*control_entry(english, "mode"))["label"] == "Shape");
    CHECK((*control_entry(english, "mode"))["choices"][0] == "One curve");
    CHECK(key_label(ui.app(), 'f') == "fit the view");
    CHECK(key_label(ui.app(), 'e') == "Elevate degree");
    CHECK(!ui.set_state(test::scene_doc("no-such-demo", state::Json::object())).empty());
    CHECK(ui.app().visible_notice().rfind("Could not load the state: unknown demo \"no-such-demo\"", 0) == 0);
}

TEST_CASE("locale: the help overlay's canvas keys and the description follow the language") {
    UiHarness ui("bezier");
    const EnglishAtEnd english_at_end;
    const std::string english_title = ui.app().describe().substr(0, ui.app().describe().find('.'));
    test::install_test_catalog("x-ui-shell-keys", R"(
        "key\u0004arrows": "화살표",
        "undo / redo": "실행 취소 / 다시 실행",
        ")" + english_title + R"(": "베지에 곡선"
    )");
    CHECK(ui::App::canvas_keys().front().first == "화살표");
    CHECK(ui::App::canvas_keys().back().second == "실행 취소 / 다시 실행");
    CHECK(ui.app().describe().rfind("베지에 곡선. ", 0) == 0);
    ui.type("?");  // the help overlay draws them
    ui.frames(2);
    install_english();
    CHECK(ui::App::canvas_keys().front().first == "arrows");
    CHECK(ui.app().describe().rfind(english_title + ". ", 0) == 0);
}

TEST_CASE("locale: a '%' in a translation is shown as written, never read as a printf format") {
    UiHarness ui("bspline");
    const EnglishAtEnd english_at_end;
    test::install_test_catalog("x-ui-shell-percent", R"(
        "Closed": "100% %s %n 닫힘",
        "none": "%s%n 없음 100%",
        "fit the view": "%s %d %n"
    )");
    ui.type("?");  // the help overlay lists the key map
    ui.frames(3);  // the whole panel, the help and the mirror with the '%' texts
    CHECK(key_label(ui.app(), 'f') == "%s %d %n");
    CHECK(!ui::accessibility_json(ui.app()).empty());

    // The integer's "no selection" text goes through ImGui's printf-style
    // slider format: shown literally.
    ui::Control* knot = ui.app().control("knot");
    REQUIRE(knot);
    ui::Control probe = *knot;
    probe.get = [] { return -1.0; };
    probe.enabled = {};
    CHECK(drawn_text(probe).find("%s%n 없음 100%") != std::string::npos);

    ui::Control label_probe;
    label_probe.spec = {"probe", "Closed", ui::ControlKind::checkbox, 0, 1, 0, {}, "", 'o'};
    label_probe.get = [] { return 1.0; };
    CHECK(drawn_text(label_probe).find("100% %s %n 닫힘  [o]") != std::string::npos);
}
