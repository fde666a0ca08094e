#include "accessibility_model.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "continuity_panel.hpp"

namespace splinelab::ui {

namespace {

std::string two_decimals(double v) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.2f", std::abs(v) < 0.005 ? 0.0 : v);  // no "-0.00"
    return buf;
}

// The continuity inspector's joints as a result table, so the page shows the
// same verdicts the panel does.
std::optional<ResultTable> joints_table(const Demo& demo) {
    const auto curve = demo.inspected_curve();
    if (!curve) return std::nullopt;
    ResultTable t{"joints", "Continuity at the joints", {"joint", "u", "class", "C0", "C1", "C2", "G1", "G2", "angle"}, {}};
    const auto joints = curve->joints();
    if (joints.empty()) t.caption += ": none, the curve is one polynomial piece";
    for (std::size_t j = 0; j < joints.size() && j < kMirrorMaxRows; ++j) {
        const ContinuityReport& c = joints[j].continuity;
        std::vector<std::string> row{"Joint " + std::to_string(j + 1), format_cell(joints[j].u, "%.3g"), continuity_label(c)};
        for (bool v : {c.c0, c.c1, c.c2, c.g1, c.g2}) row.emplace_back(v ? "yes" : "no");
        row.push_back(format_cell(c.tangent_angle * 57.29577951308232, "%.2f°"));
        t.rows.push_back(std::move(row));
    }
    return t;
}

// A number from the mirror: a JSON number, or the text of a table cell
// (anything but a whole finite number becomes NaN, which move_handle refuses
// with the state reader's message).
double number_from(const state::Json& v) {
    if (v.is_number()) return v.get<double>();
    if (!v.is_string()) return std::numeric_limits<double>::quiet_NaN();
    const std::string text = v.get<std::string>();
    char* end = nullptr;
    const double d = std::strtod(text.c_str(), &end);
    while (end && (*end == ' ' || *end == '\t')) ++end;
    return text.empty() || !end || *end != '\0' ? std::numeric_limits<double>::quiet_NaN() : d;
}

// ---- TEMPORARY until a11y-core's API is merged (Demo::handle_name/role,
// App::select_handle/move_handle/add_handle/delete_handle/describe).
std::string handle_name(const Demo&, std::size_t i) { return "P" + std::to_string(i); }
std::string handle_role(const Demo&, std::size_t) { return "point"; }
int selected_handle(const App&) { return -1; }
void select_handle(App&, int) {}
std::string describe(App& app) { return app.demo_info().summary; }
Result<void> move_handle(App&, std::size_t, glm::dvec2) { return make_error("moving a point needs the core's move_handle"); }
Result<void> add_handle(App&, glm::dvec2) { return make_error("adding a point needs the core's add_handle"); }
Result<void> delete_handle(App&, std::size_t) { return make_error("deleting a point needs the core's delete_handle"); }

}  // namespace

std::string accessibility_json(App& app) {
    Demo& demo = app.demo();
    const auto handles = demo.handles(app.overlay_values());
    state::Json points = state::Json::array();
    for (std::size_t i = 0; i < handles.size() && i < kMirrorMaxRows; ++i) {
        const glm::dvec2 p = handles[i];
        points.push_back({{"index", i}, {"name", handle_name(demo, i)}, {"role", handle_role(demo, i)},
                          {"x", p.x}, {"y", p.y}, {"value", "x " + two_decimals(p.x) + ", y " + two_decimals(p.y)},
                          {"selected", selected_handle(app) == static_cast<int>(i)}});
    }
    state::Json tables = state::Json::array();
    for (const ResultTable& t : demo.tables()) tables.push_back(result_table_json(t));
    if (auto joints = joints_table(demo)) tables.push_back(result_table_json(*joints));
    state::Json keys = state::Json::array();
    for (const KeyBinding& k : app.key_map().bindings()) keys.push_back({{"key", key_name(k.key)}, {"label", k.label}});
    const state::Json out = {{"title", app.demo_info().title}, {"description", describe(app)},
                             {"revision", app.state_revision()}, {"points", std::move(points)},
                             {"point_count", handles.size()}, {"controls", state::Json::parse(app.controls_json())},
                             {"tables", std::move(tables)}, {"keys", std::move(keys)}};
    return out.dump();
}

std::string run_accessibility_command(App& app, const std::string& json) {
    const state::Json cmd = state::Json::parse(json, nullptr, false);
    if (!cmd.is_object() || !cmd.contains("cmd") || !cmd["cmd"].is_string()) return "a mirror command must be an object with \"cmd\"";
    const std::string what = cmd["cmd"].get<std::string>();
    const auto index = [&]() -> long {
        const auto it = cmd.find("index");
        return it != cmd.end() && it->is_number_integer() ? it->get<long>() : -1;
    };
    const auto field = [&](const char* key) { return cmd.contains(key) ? number_from(cmd[key]) : std::numeric_limits<double>::quiet_NaN(); };
    const long i = index();
    const auto handles = app.demo().handles(app.overlay_values());
    const std::size_t count = handles.size();
    const bool needs_index = what == "select" || what == "move" || what == "nudge" || what == "delete";
    if (needs_index && (i < 0 || static_cast<std::size_t>(i) >= count)) return "no point " + std::to_string(i) + " in this scene";
    const auto ui = static_cast<std::size_t>(i);
    Result<void> done;
    if (what == "select") {
        select_handle(app, static_cast<int>(i));
    } else if (what == "move") {
        done = move_handle(app, ui, {field("x"), field("y")});
    } else if (what == "nudge") {
        // World steps for the mirror's arrow keys (the canvas's own arrow
        // keys are the core's, which follow the grid).
        const double step = cmd.value("fine", false) ? 0.01 : 0.1;
        select_handle(app, static_cast<int>(i));
        done = move_handle(app, ui, handles[ui] + step * glm::dvec2(field("dx"), field("dy")));
    } else if (what == "add") {
        done = add_handle(app, {field("x"), field("y")});
    } else if (what == "delete") {
        done = delete_handle(app, ui);
    } else if (what == "control") {
        if (!cmd.contains("name") || !cmd["name"].is_string()) return "a control command needs a \"name\"";
        done = app.set_control(cmd["name"].get<std::string>(), field("value"));
    } else {
        return "unknown mirror command \"" + what.substr(0, 40) + "\"";
    }
    return done ? std::string() : done.error();
}

}  // namespace splinelab::ui
