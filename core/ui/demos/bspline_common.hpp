// What the B-spline and NURBS demos share: the scene edits that keep custom
// knots valid, and KnotSceneDemo, the base that declares the degree, the knot
// mode, u with Play, and the knot editor's controls and commands (select a
// knot, nudge it, change its multiplicity), draws the basis plot and the knot
// line, and gives the basis values at u and the knot vector as tables.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <imgui.h>

#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "state/limits.hpp"
#include "knot_scene.hpp"
#include "ui/knot_editor.hpp"
#include "state/curve_scene.hpp"
#include "state/scene_equality.hpp"
#include "ui/canvas.hpp"
#include "ui/curve_demo.hpp"
#include "ui/scene_demo.hpp"
#include "ui/timed_notice.hpp"

namespace splinelab::ui {

using KnotScene = state::BSplineScene<glm::dvec2>;

constexpr int kMaxDegree = state::limits::kMaxDegree;

// [SECTION] scene edits (each returns the notice to show, or "")

// Custom knots follow a change of the point count or degree (n + p + 1
// knots); when they cannot, the curve falls back to open-uniform knots.
std::string refit_custom_knots(KnotScene& scene, int old_degree);
// Sets the degree (clamped to 1..kMaxDegree) and refits custom knots.
std::string set_scene_degree(KnotScene& scene, int p);
// Switches the knot mode; Custom starts from the knots in use.
std::string set_scene_knot_mode(KnotScene& scene, state::KnotMode mode);

// [SECTION] reading

// The scene of `demo` as the state reader reads it (custom knots checked
// against the points), in the plane.
Result<KnotScene> read_knot_scene(const char* demo, const state::Json& fields,
                                  const std::vector<std::string>& extra_fields);

// [SECTION] canvas

// The point C(u), labelled with u.
void draw_point_at_u(Canvas& canvas, glm::dvec2 c, double u);

// [SECTION] the shared base

// Doc holds `scene` (a KnotScene) and `t`, the position 0..1 along the domain
// (the state format's "t"); the u slider shows it as u in [t_p, t_n].
template <class Doc>
class KnotSceneDemo : public SceneDemo<Doc> {
public:
    void advance(double dt) override {
        notice_.advance(dt);
        SceneDemo<Doc>::advance(dt);
    }

protected:
    using SceneDemo<Doc>::doc_;
    using SceneDemo<Doc>::editor_;

    void declare_knot_controls() {
        KnotScene& sc = doc_.scene;
        this->add_control({"degree", N_("degree p"), ControlKind::integer, 1, kMaxDegree, 1, {},
                           N_("The degree of every polynomial piece; p+1 points act at each u.")},
                          [&sc] { return double(sc.degree); },
                          [this](double v) {
                              knot_editor_.select(-1);
                              notice_.show(set_scene_degree(doc_.scene, static_cast<int>(v)));
                          });
        this->add_control({"knot_mode", N_("knots"), ControlKind::choice, 0, 2, 1,
                           {N_("uniform"), N_("open uniform"), N_("custom")},
                           N_("How the knots are spaced: open uniform repeats the end knots p+1 times.")},
                          [&sc] { return double(static_cast<int>(sc.knot_mode)); },
                          [this](double v) { set_knot_mode(static_cast<state::KnotMode>(static_cast<int>(v))); })
            .enabled = [&sc] { return !sc.closed; };
        this->declare_parameter({"u", "u", ControlKind::slider, 0, 1, 0.001, {}, N_("The parameter of the point C(u).")},
                                &Doc::t, [] { return ControlRange{0.0, 1.0}; }, 0.08);
        Control& u = this->controls()[this->controls().size() - 2];  // the slider before Play
        u.get = [this] { return current_u(); };
        u.set = [this](double v) {
            const ControlRange d = domain();
            doc_.t = d.max > d.min ? std::clamp((v - d.min) / (d.max - d.min), 0.0, 1.0) : 0.0;
        };
        u.range = [this] { return domain(); };
        // The basis plot and the knot line, then the controls that edit the knots.
        this->place_panel_here();
        declare_knot_editor_controls();
    }

    // The basis plot over the knot line, and the selected knot. `title` is
    // shown as given (translated by the caller).
    void knot_panel(Canvas& canvas, const std::string& title, const std::vector<double>* weights, int hovered) {
        const auto kv = knots();
        if (!kv) return;
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        const bool closed = doc_.scene.closed;
        BasisPlotSpec spec{title, &kv.value(), knot_window(*kv, current_u()), current_u(), hovered,
                           closed ? doc_.scene.points.size() : 0, weights};
        basis_plot(spec, th, s, 130.0f * s);
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled("%s", closed ? i18n::tr("Knots (uniform while closed)")
                                         // TRANSLATORS: the keys are { } , . ( ) and i; keep them as written.
                                         : i18n::tr("Knots: drag a marker; stacked = multiple. Keys { } select, , . "
                                                    "move, ( ) fine, i insert at u"));
        ImGui::PopTextWrapPos();
        std::vector<double> values = kv->values();
        if (knot_editor_.update(values, doc_.scene.degree, kv->control_count(), current_u(), spec.window, !closed, th,
                                s))
            set_custom_knots(values);
        const int k = knot_editor_.selected();
        if (closed || k < 0 || k >= static_cast<int>(values.size())) return;
        const double v = values[std::size_t(k)];
        const int mult = static_cast<int>(std::count(values.begin(), values.end(), v));
        const int p = doc_.scene.degree;
        // TRANSLATORS: t{index} is the knot tᵢ; C{continuity} is its continuity class (C2, C1, C0).
        const std::string info =
            mult > p ? i18n::format(i18n::tr("t{index} = {value}, multiplicity {multiplicity}: C⁻¹ (a break) there"),
                                    {{"index", k}, {"value", format_cell(v, "%.3f")}, {"multiplicity", mult}})
                     : i18n::format(i18n::tr("t{index} = {value}, multiplicity {multiplicity}: C{continuity} there"),
                                    {{"index", k},
                                     {"value", format_cell(v, "%.3f")},
                                     {"multiplicity", mult},
                                     {"continuity", p - mult}});
        ImGui::TextUnformatted(info.c_str());
    }

    std::vector<ResultTable> knot_tables(const std::vector<double>* weights) const {
        const auto kv = knots();
        if (!kv) return {};
        const double u = current_u();
        return {basis_table(*kv, u, weights, doc_.scene.closed ? doc_.scene.points.size() : 0),
                knot_table(*kv, knot_window(*kv, u), knot_editor_.selected())};
    }

    template <class Run, class Enabled>
    void button(const char* name, const char* label, const char* help, Run run, Enabled enabled, char key = 0) {
        this->add_button(name, label, help, key, enabled, run);
    }

    int hovered_point() const { return editor_.hovered() >= 0 ? editor_.hovered() : editor_.active(); }
    void clear_selection() {
        editor_.select(-1);
        knot_editor_.select(-1);
    }

    // After the point editor added or deleted a point.
    void point_count_changed() {
        knot_editor_.select(-1);
        notice_.show(refit_custom_knots(doc_.scene, doc_.scene.degree));
    }

    Result<KnotVector> knots() const { return scene_knots(doc_.scene); }
    ControlRange domain() const {
        const auto kv = knots();
        return kv ? ControlRange{kv->domain_begin(), kv->domain_end()} : ControlRange{0.0, 1.0};
    }
    double current_u() const {
        const ControlRange d = domain();
        return d.min + std::clamp(doc_.t, 0.0, 1.0) * (d.max - d.min);
    }
    // Why the scene makes no curve, in the active locale; `why` is the curve's failure.
    std::string degenerate_message(const Error& why) const {
        const std::size_t n = doc_.scene.points.size();
        if (doc_.scene.closed && n < 3)
            return i18n::tr("A closed curve needs at least 3 control points. Double-click to add one.");
        const int p = doc_.scene.degree;
        if (!doc_.scene.closed && n < static_cast<std::size_t>(p) + 1)
            // TRANSLATORS: {needed} (p + 1, at least 2) and {count} are numbers of control points.
            return i18n::format(i18n::tr("Degree {degree} needs at least {needed} control points, there are {count}. "
                                         "Double-click to add points, or lower the degree."),
                                {{"degree", p}, {"needed", p + 1}, {"count", n}});
        return i18n::format(i18n::tr("These knots cannot make a curve: {reason}."), {{"reason", i18n::error_text(why)}});
    }

    // Boehm's insertion at u made the scene (the button Insert knot at u, key i).
    void insert_knot_at_u() {
        auto refined = insert_scene_knot(doc_.scene, current_u());
        if (!refined)
            return notice_.show(i18n::format(i18n::tr("Cannot insert a knot here: {reason}."),
                                             {{"reason", i18n::error_text(refined.failure())}}));
        doc_.scene = std::move(refined).value();
        clear_selection();
        knot_inserted();
        notice_.show(i18n::tr("One more control point, the same curve."));
    }
    virtual void knot_inserted() {}

    TimedNotice notice_;
    KnotEditor knot_editor_;

private:
    void set_custom_knots(std::vector<double> values) {
        doc_.scene.knot_mode = state::KnotMode::Custom;
        doc_.scene.knots = std::move(values);
    }

    void set_knot_mode(state::KnotMode mode) {
        if (const std::string err = set_scene_knot_mode(doc_.scene, mode); !err.empty()) return notice_.show(err);
        knot_editor_.select(-1);
    }

    // An edit of the knots in use (any mode; the result is custom knots).
    // `refused`: the notice's template (marked N_) for the editor's {reason}.
    template <class Edit>
    void edit_knots(const char* refused, Edit edit) {
        const auto kv = knots();
        if (!kv || doc_.scene.closed) return;
        std::vector<double> values = kv->values();
        const std::string err = edit(values, kv->control_count());
        if (!err.empty()) return notice_.show(i18n::format(i18n::tr(refused), {{"reason", err}}));
        set_custom_knots(std::move(values));
    }

    void select_knot(int step) {
        const auto kv = knots();
        if (!kv || doc_.scene.closed) return;
        const int last = static_cast<int>(kv->values().size()) - 1;
        const int k = knot_editor_.selected();
        knot_editor_.select(std::clamp(k < 0 ? (step > 0 ? 0 : last) : k + step, 0, last));
    }

    using KnotEdit = std::string (KnotEditor::*)(std::vector<double>&, int, std::size_t);
    void change_multiplicity(KnotEdit edit) {
        edit_knots(N_("Cannot change the multiplicity: {reason}."), [this, edit](std::vector<double>& v, std::size_t n) {
            return (knot_editor_.*edit)(v, doc_.scene.degree, n);
        });
    }

    // A step is a hundredth of the domain, a fine one a thousandth.
    void nudge_knot(double steps) {
        const ControlRange d = domain();
        edit_knots(N_("Cannot move the knot: {reason}."), [&](std::vector<double>& v, std::size_t n) {
            return knot_editor_.nudge(v, steps * 0.01 * (d.max - d.min), doc_.scene.degree, n);
        });
    }

    // The selected knot's neighbours: a knot keeps its place in the vector.
    ControlRange knot_value_range() const {
        const auto kv = knots();
        const auto k = static_cast<std::size_t>(knot_editor_.selected());
        if (!kv || k >= kv->values().size()) return {-state::limits::kMaxParameter, state::limits::kMaxParameter};
        const std::vector<double>& t = kv->values();
        return {k > 0 ? t[k - 1] : -state::limits::kMaxParameter,
                k + 1 < t.size() ? t[k + 1] : state::limits::kMaxParameter};
    }

    Result<void> check_knot_value(double value) const {
        const auto kv = knots();
        const int k = knot_editor_.selected();
        if (!kv || k < 0 || k >= static_cast<int>(kv->values().size()))
            return make_error(ErrorCode::invalid, N_("select a knot first"));
        std::vector<double> values = kv->values();
        values[std::size_t(k)] = value;
        return check_knots(values, doc_.scene.degree, kv->control_count());
    }

    // The knot editor's accessible equivalent: the knot table plus these.
    void declare_knot_editor_controls() {
        const auto editable = [this] { return !doc_.scene.closed && knots().ok(); };
        this->add_control({"knot", N_("selected knot"), ControlKind::integer, -1, 1, 1, {},
                           N_("The index i of the knot tᵢ that the keys and buttons edit; -1: none."), 0, "%.3f",
                           // TRANSLATORS: the selected knot's value when no knot is selected.
                           N_("none")},
                          [this] { return double(knot_editor_.selected()); },
                          [this](double v) { knot_editor_.select(static_cast<int>(v)); })
            .range = [this] {
            const auto kv = knots();
            return ControlRange{-1.0, kv ? double(kv->values().size()) - 1.0 : -1.0};
        };
        this->controls().back().enabled = editable;
        const auto selected = [this, editable] {
            const auto kv = knots();
            return editable() && knot_editor_.selected() >= 0 &&
                   knot_editor_.selected() < static_cast<int>(kv->values().size());
        };
        button("raise", N_("Raise multiplicity"),
               N_("Pulls the nearest other knot onto the selected one: one order less smooth there."),
               [this] { change_multiplicity(&KnotEditor::raise_multiplicity); }, selected, 'm');
        button("lower", N_("Lower"), N_("Moves one copy of the selected knot halfway to the next knot."),
               [this] { change_multiplicity(&KnotEditor::lower_multiplicity); }, selected, 'n');
        this->add_command('{', N_("select the previous knot"), [this] { select_knot(-1); });
        this->add_command('}', N_("select the next knot"), [this] { select_knot(+1); });
        Control& value = this->add_control(
            {"knot_value", N_("value of tᵢ"), ControlKind::number, -state::limits::kMaxParameter,
             state::limits::kMaxParameter, 0.01, {},
             N_("The selected knot, from one neighbour to the other (equal to one: stacked)."), 0, "%.4g"},
            [this] {
                const auto kv = knots();
                const int k = knot_editor_.selected();
                return kv && k >= 0 && k < static_cast<int>(kv->values().size()) ? kv->values()[std::size_t(k)] : 0.0;
            },
            [this](double v) {
                edit_knots(N_("Cannot move the knot: {reason}."), [&](std::vector<double>& values, std::size_t n) {
                    return knot_editor_.set_value(values, v, doc_.scene.degree, n);
                });
            });
        value.enabled = selected;
        value.range = [this] { return knot_value_range(); };
        value.check = [this](double v) { return check_knot_value(v); };
        this->add_command(',', N_("move the selected knot left"), [this] { nudge_knot(-1.0); });
        this->add_command('.', N_("move the selected knot right"), [this] { nudge_knot(+1.0); });
        this->add_command('(', N_("move the selected knot left, fine"), [this] { nudge_knot(-0.1); });
        this->add_command(')', N_("move the selected knot right, fine"), [this] { nudge_knot(+0.1); });
        button("insert_knot", N_("Insert knot at u"),
               N_("Boehm's insertion of a knot at u: one more control point, the same curve."),
               [this] { insert_knot_at_u(); }, editable, 'i');
    }
};

}  // namespace splinelab::ui
