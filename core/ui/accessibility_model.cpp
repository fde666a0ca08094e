#include "accessibility_model.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>

#include "continuity_panel.hpp"
#include "description.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "math/number_parse.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::tr;
using i18n::trc;

namespace {

// The continuity inspector's joints as a result table, so the page shows the
// same verdicts the panel does.
std::optional<ResultTable> joints_table(const Demo& demo) {
    const auto curve = demo.inspected_curve();
    if (!curve) return std::nullopt;
    const auto joints = curve->joints();
    // TRANSLATORS: the caption of the table of the curve's joints (the mirror's copy of the continuity inspector).
    const char* caption = joints.empty() ? tr("Continuity at the joints: none, the curve is one polynomial piece")
                                         : tr("Continuity at the joints");
    // TRANSLATORS: columns of the joints table; C0 … G2 are continuity classes.
    ResultTable t{"joints", caption,
                  {trc("table column", "joint"), "u", trc("table column", "class"), "C0", "C1", "C2", "G1", "G2",
                   trc("table column", "angle")},
                  {}};
    for (std::size_t j = 0; j < joints.size() && j < kMirrorMaxRows; ++j) {
        const ContinuityReport& c = joints[j].continuity;
        // TRANSLATORS: a row of the joints table; {index} numbers the joints from 1.
        std::vector<std::string> row{format(tr("Joint {index}"), {{"index", j + 1}}), format_cell(joints[j].u, "%.3g"),
                                     continuity_label(c)};
        for (bool v : {c.c0, c.c1, c.c2, c.g1, c.g2}) row.emplace_back(v ? trc("table cell", "yes") : trc("table cell", "no"));
        row.push_back(format_cell(c.tangent_angle * 57.29577951308232, "%.2f°"));
        t.rows.push_back(std::move(row));
    }
    return t;
}

// A number from the mirror: a JSON number, or the text of a table cell with
// either minus sign (anything but a whole finite number becomes NaN, which
// move_handle refuses with the state reader's message).
double number_from(const state::Json& v) {
    if (v.is_number()) return v.get<double>();
    if (!v.is_string()) return std::numeric_limits<double>::quiet_NaN();
    return parse_decimal_text(v.get<std::string>()).value_or(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace

std::string accessibility_json(App& app) {
    Demo& demo = app.demo();
    const std::vector<HandleInfo> handles = app.handle_infos();
    const bool three_d = demo.scene_points().has_value();
    state::Json points = state::Json::array();
    for (std::size_t i = 0; i < handles.size() && i < kMirrorMaxRows; ++i) {
        const HandleInfo& h = handles[i];
        // A 3D scene's points in its own coordinates, not their projections.
        const glm::dvec3 p = h.scene.value_or(glm::dvec3(h.world, 0.0));
        const std::string x = spoken_number(p.x), y = spoken_number(p.y);
        state::Json point = {{"index", h.index}, {"name", h.name}, {"role", h.role}, {"x", p.x}, {"y", p.y},
                             {"value", three_d ? format(tr("x {x}, y {y}, z {z}"), {{"x", x}, {"y", y}, {"z", spoken_number(p.z)}})
                                               : format(tr("x {x}, y {y}"), {{"x", x}, {"y", y}})},
                             {"selected", h.selected}};
        if (three_d) point["z"] = p.z;
        points.push_back(std::move(point));
    }
    state::Json tables = state::Json::array();
    for (const ResultTable& t : demo.tables()) tables.push_back(result_table_json(t));
    if (auto joints = joints_table(demo)) tables.push_back(result_table_json(*joints));
    state::Json keys = state::Json::array();
    const KeyMap key_map = app.key_map();  // a value: iterate a named copy, not a temporary's member
    for (const KeyBinding& k : key_map.bindings()) keys.push_back({{"key", key_name(k.key)}, {"label", k.label}});
    const state::Json out = {{"title", tr(app.demo_info().title)}, {"description", app.describe()},
                             {"revision", app.state_revision()}, {"dimensions", three_d ? 3 : 2}, {"points", std::move(points)},
                             {"point_count", handles.size()}, {"controls", state::Json::parse(app.controls_json())},
                             {"tables", std::move(tables)}, {"keys", std::move(keys)},
                             {"exercise", state::Json::parse(app.exercise_json(), nullptr, false)}};
    return out.dump();
}

std::string run_accessibility_command(App& app, const std::string& json) {
    const state::Json cmd = state::Json::parse(json, nullptr, false);
    if (!cmd.is_object() || !cmd.contains("cmd") || !cmd["cmd"].is_string()) return tr("a mirror command must be an object with \"cmd\"");
    const std::string what = cmd["cmd"].get<std::string>();
    const auto index = [&]() -> long {
        const auto it = cmd.find("index");
        return it != cmd.end() && it->is_number_integer() ? it->get<long>() : -1;
    };
    const auto field = [&](const char* key) { return cmd.contains(key) ? number_from(cmd[key]) : std::numeric_limits<double>::quiet_NaN(); };
    const long i = index();
    const auto handles = app.demo().handles(app.overlay_values());
    const std::optional<ScenePoints> scene = app.demo().scene_points();
    const std::size_t count = handles.size();
    const bool needs_index = what == "select" || what == "move" || what == "nudge" || what == "delete";
    if (needs_index && (i < 0 || static_cast<std::size_t>(i) >= count)) return format(tr("no point {index} in this scene"), {{"index", i}});
    const auto ui = static_cast<std::size_t>(i);
    Result<void> done;
    if (what == "select") {
        app.select_handle(static_cast<int>(i));
    } else if (what == "move") {
        done = scene ? app.move_scene_point(ui, {field("x"), field("y"), field("z")})
                     : app.move_handle(ui, {field("x"), field("y")});
    } else if (what == "nudge") {
        // World steps for the mirror's arrow keys (the canvas's own arrow
        // keys are the core's, which follow the grid).
        const double step = cmd.value("fine", false) ? 0.01 : 0.1;
        app.select_handle(static_cast<int>(i));
        done = scene ? app.move_scene_point(ui, scene->points[ui] + step * glm::dvec3(field("dx"), field("dy"),
                                                                                          cmd.contains("dz") ? field("dz") : 0.0))
                     : app.move_handle(ui, handles[ui] + step * glm::dvec2(field("dx"), field("dy")));
    } else if (what == "add") {
        done = app.add_handle({field("x"), field("y")});
    } else if (what == "delete") {
        done = app.delete_handle(ui);
    } else if (what == "control") {
        if (!cmd.contains("name") || !cmd["name"].is_string()) return tr("a control command needs a \"name\"");
        done = app.set_control(cmd["name"].get<std::string>(), field("value"));
    } else if (what == "exercise") {
        done = app.exercise_command(json);  // it says its own refusals
        return done ? std::string() : i18n::error_text(done.failure());
    } else {
        return format(tr("unknown mirror command \"{command}\""), {{"command", what.substr(0, 40)}});
    }
    if (done) return {};
    const std::string reason = i18n::error_text(done.failure());
    // TRANSLATORS: {reason} says why an edit from the accessible mirror was refused.
    app.show_notice(format(tr("Not changed: {reason}."), {{"reason", reason}}));  // the canvas says what the live region says
    return reason;
}

}  // namespace splinelab::ui
