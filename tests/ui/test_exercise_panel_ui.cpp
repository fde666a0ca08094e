// The exercise panel: nothing it draws runs past the panel's edge at lecture scale 2 (a long prompt, long
// options), its keys clash with no demo's, and every shipped exercise opens
// in the app, fails Check at its start and passes at its solution.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <vector>

#include <doctest/doctest.h>
#include <imgui_internal.h>

#include "exercise_fixture.hpp"
#include "ui/exercise_panel.hpp"

using namespace splinelab;
using namespace splinelab::test;
using Json = state::Json;

namespace {

ImGuiWindow* panel_window() {
    for (ImGuiWindow* w : GImGui->Windows)
        if (std::string(w->Name).find("##splinelab/##panel") == 0) return w;
    return nullptr;
}

// How far the widest item of the last frame reaches past the panel's row
// (0 when everything fits): ImGui's cursor-max is the right edge of every
// item drawn, wrapped text included.
float overflow(ImGuiWindow* w) { return std::max(0.0f, w->DC.CursorMaxPos.x - w->WorkRect.Max.x); }

std::string long_text(const char* word, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += (i ? " " : "") + std::string(word);
    return out;
}

// Where the panel's widget `id` (made as ImGui makes it: the exercise
// section's ID scope, then the labels) is: the mouse goes down the panel's
// left part until ImGui reports the widget as hovered.
std::optional<glm::dvec2> find_widget(UiHarness& ui, const std::vector<std::string>& labels, int index = -1) {
    ImGuiWindow* w = panel_window();
    REQUIRE(w != nullptr);
    ImGuiID id = ImHashStr("exercise", 0, w->IDStack.front());
    if (index >= 0) id = ImHashData(&index, sizeof index, id);
    for (const std::string& l : labels) id = ImHashStr(l.c_str(), 0, id);
    for (float y = w->InnerRect.Min.y + 2; y < w->InnerRect.Max.y; y += 6)
        for (float x : {w->InnerRect.Min.x + 20, w->InnerRect.Min.x + 120}) {
            ui.move_to({x, y});
            ui.frames(1);
            if (GImGui->HoveredIdPreviousFrame == id) return glm::dvec2(x, y);
        }
    return std::nullopt;
}

std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("exercise panel: at UI scale 2 nothing runs past the panel's edge, long texts wrap") {
    UiHarness ui("bezier");
    ui.app().set_ui_scale(2.0f);
    ui.frames(3);
    const Json questions = Json::parse(R"([
      {"id": "x", "kind": "number", "prompt": "What is the x coordinate of $C(0.5)$ for your curve, to two decimals?",
       "answer": {"measure": "point", "u": 0.5, "component": "x"}, "tolerance": 0.01},
      {"id": "n", "kind": "choice", "prompt": "How many control points does the curve have?",
       "options": [{"text": "three, one for each power of t up to the square", "value": 3},
                   {"text": "four, because a cubic Bezier curve has n + 1 control points for degree n", "value": 4}],
       "answer": {"measure": "point_count"}}])");
    const std::string prompt = long_text("Drag $P_1$ until $p'(0) = 3(P_1 - P_0)$ equals (3, 6).", 6);
    REQUIRE(ui.app().open_exercise(tangent_exercise_with({{"prompt", prompt}, {"questions", questions}}), 0));
    ui.frames(2);
    command(ui, {{"action", "check"}});
    command(ui, {{"action", "check"}});
    command(ui, {{"action", "hint"}});
    ui.frames(2);
    ImGuiWindow* w = panel_window();
    REQUIRE(w != nullptr);
    CHECK(w->WorkRect.GetWidth() > 300.0f);
    INFO("the panel's row is " << w->WorkRect.GetWidth() << " px; the widest item reaches " << overflow(w)
                               << " px past it");
    CHECK(overflow(w) < 1.0f);
    CHECK(w->DC.CursorMaxPos.y - w->DC.CursorStartPos.y > 800.0f);  // it wrapped onto many lines

    // The measure sees an item too wide for the panel.
    ImGui::NewFrame();
    ImGui::SetNextWindowSize({300, 200});
    ImGui::Begin("##probe");
    ImGui::TextUnformatted(long_text("unwrapped", 20).c_str());
    CHECK(overflow(ImGui::GetCurrentWindow()) > 100.0f);
    ImGui::End();
    ImGui::Render();
}

TEST_CASE("exercise panel: the Check button and the answer field work with the mouse and the keys") {
    UiHarness ui("bezier", {1280, 1000});
    const Json questions = Json::parse(R"([{"id": "x", "kind": "number", "prompt": "What is the x of $P_3$?",
      "answer": {"measure": "value", "field": "points[3][0]"}, "tolerance": 0.01}])");
    REQUIRE(ui.app().open_exercise(tangent_exercise_with({{"questions", questions}}), 0));
    ui.frames(2);
    const auto field = find_widget(ui, {"##answer"}, 0);
    REQUIRE(field);
    ui.click(*field);
    ui.type("6");
    ui.key(ImGuiKey_Enter);
    CHECK(exercise_of(ui)["questions"][0]["answer"] == 6.0);
    CHECK(ui.state()["points"].size() == 4);  // Enter in the field adds no point
    REQUIRE(ui.app().move_handle(1, {1, 2}));
    ui.frames(2);
    const auto check = find_widget(ui, {"Check  [!]"});
    REQUIRE(check);
    ui.click(*check);
    const Json e = exercise_of(ui);
    CHECK(e["attempt"] == 1);
    CHECK(e["passed"] == true);
    CHECK(e["score"] == 3.0);
}

TEST_CASE("exercise panel: answers typed as commands show in the JSON and score") {
    UiHarness ui("bezier");
    const Json questions = Json::parse(R"([
      {"id": "n", "kind": "choice", "prompt": "How many control points?",
       "options": [{"text": "3", "value": 3}, {"text": "4", "value": 4}], "answer": {"measure": "point_count"}}])");
    REQUIRE(ui.app().open_exercise(tangent_exercise_with({{"questions", questions}}), 0));
    CHECK(command(ui, {{"action", "answer"}, {"id", "n"}, {"value", 5}}).find("index") != std::string::npos);
    CHECK(command(ui, {{"action", "answer"}, {"id", "nope"}, {"value", 0}}).find("nope") != std::string::npos);
    CHECK(command(ui, {{"action", "answer"}, {"id", "n"}, {"value", 1}}) == "");
    CHECK(exercise_of(ui)["questions"][0]["answer"] == 1.0);
    REQUIRE(ui.app().move_handle(1, {1, 2}));
    ui.frames(2);
    command(ui, {{"action", "check"}});
    const Json e = exercise_of(ui);
    CHECK(e["questions"][0]["pass"] == true);
    CHECK(e["score"] == 3.0);
    CHECK(e["passed"] == true);
}

TEST_CASE("exercise panel: its keys clash with no demo's, and show in the help while an exercise is open") {
    for (const auto* info : ui::DemoRegistry::instance().list()) {
        UiHarness ui(info->id);
        const ui::KeyMap keys = ui.app().key_map();  // a value: iterate a named copy
        for (const ui::KeyBinding& k : keys.bindings()) {
            INFO(info->id << ": key '" << k.key << "' is " << k.label);
            CHECK(k.key != ui::kCheckKey);
            CHECK(k.key != ui::kHintKey);
        }
    }
    UiHarness ui("bezier");
    REQUIRE(ui.app().open_exercise(tangent_exercise().dump(), 0));
    const ui::KeyMap keys = ui.app().key_map();
    for (const auto& clash : keys.clashes()) INFO(clash);
    CHECK(keys.clashes().empty());
    int exercise_keys = 0;
    for (const ui::KeyBinding& k : keys.bindings()) exercise_keys += k.source == "exercise";
    CHECK(exercise_keys == 2);
    ui.type("#");
    CHECK(exercise_of(ui)["hints"].empty());  // no failed check yet: no hint
    ui.type("!");
    ui.type("#");
    CHECK(exercise_of(ui)["attempt"] == 1);
    CHECK(exercise_of(ui)["hints"].size() == 1);
}

TEST_CASE("every shipped exercise opens in the app, fails Check at its start and passes its goals at its solution") {
    const std::filesystem::path dir = SPLINELAB_UI_EXERCISES_DIR;
    if (!std::filesystem::exists(dir)) return;  // none written yet
    int opened = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".json" || entry.path().filename() == "sets.json") continue;
        const std::string text = read_text(entry.path());
        const Json doc = Json::parse(text, nullptr, false);
        REQUIRE_MESSAGE(doc.is_object(), entry.path().string());
        if (!ui::DemoRegistry::instance().find(doc.value("demo", ""))) continue;
        INFO(entry.path().filename().string());
        UiHarness ui(doc["demo"].get<std::string>());
        for (const std::uint64_t seed : {0ull, 12345ull}) {
            const Result<void> open = ui.app().open_exercise(text, seed);
            REQUIRE_MESSAGE(open, open.error());
            ui.frames(2);
            CHECK(!exercise_of(ui)["title"].get<std::string>().empty());
            CHECK(command(ui, {{"action", "check"}}) == "");
            CHECK(exercise_of(ui)["passed"] == false);
            REQUIRE(ui.app().open_exercise(text, seed));  // a fresh start: the check above used an attempt
            ui.frames(1);
            const Json solution = ui.app().exercise_session()->variant().solution;
            const std::string loaded = ui.set_state(solution);
            CHECK_MESSAGE(loaded == "", "the solution breaks a lock: " << loaded);
            ui.frames(2);
            CHECK(command(ui, {{"action", "check"}}) == "");
            const Json checked = exercise_of(ui);  // kept: a loop over a temporary's member dangles
            for (const Json& g : checked["goals"]) {
                INFO(g.dump());
                CHECK(g["pass"] == true);
            }
            ++opened;
        }
    }
    MESSAGE(opened << " exercise variants opened");
}

TEST_CASE("exercise panel: a typed answer reads with either minus sign, and words are refused") {
    UiHarness ui("bezier");
    const Json questions = Json::parse(R"([{"id": "x", "kind": "number", "prompt": "What is the x of $P_0$?",
      "answer": {"measure": "value", "field": "points[0][0]"}, "tolerance": 0.01}])");
    REQUIRE(ui.app().open_exercise(tangent_exercise_with({{"questions", questions}}), 0));
    CHECK(command(ui, {{"action", "answer"}, {"id", "x"}, {"value", "\u22122.5"}}) == "");
    CHECK(exercise_of(ui)["questions"][0]["answer"] == -2.5);
    CHECK(command(ui, {{"action", "answer"}, {"id", "x"}, {"value", "-1.25"}}) == "");
    CHECK(exercise_of(ui)["questions"][0]["answer"] == -1.25);
    CHECK(command(ui, {{"action", "answer"}, {"id", "x"}, {"value", "two"}}).find("number") != std::string::npos);
    CHECK(exercise_of(ui)["questions"][0]["answer"] == -1.25);
}
