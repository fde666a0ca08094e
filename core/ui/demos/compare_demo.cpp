// Spline desiderata side by side: the same points through several families
// (Lagrange, Catmull-Rom uniform and centripetal, natural cubic, cubic
// B-spline, Bezier), and a table that measures on these very points whether
// each one interpolates, how smooth its joints are and how local its control
// is (compare_measure.hpp). Dragging a point shows live how many pieces of
// each curve change.
#include <algorithm>

#include <imgui.h>

#include "exercise/scene_support.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "state/scenes/compare.hpp"
#include "state/scenes/compare_measure.hpp"
#include "ui/scene_description.hpp"
#include "ui/handles.hpp"
#include "ui/legend.hpp"
#include "ui/demos/compare_table.hpp"
#include "ui/scene_demo.hpp"
#include "ui/tessellate.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

namespace compare = state::compare;

using P = glm::dvec2;
using compare::CompareScene;
using compare::FamilyInfo;

enum Overlay : std::size_t { polygon, joints, changed, ghost, legend };

// Above this many points the O(n²) interpolation measurement waits for the
// end of a drag instead of running every frame.
constexpr std::size_t kLiveMeasureLimit = 60;

std::size_t family_count() { return compare::all_families().size(); }

ImU32 family_color(const Theme& th, const FamilyInfo& info) {
    return th.series_color(th.dark ? info.color_dark : info.color_light);
}

struct Built {
    std::optional<PiecewiseCurve<P>> curve;
    Error error;  // why there is no curve
};
using Curves = std::vector<Built>;

Curves build_all(const CompareScene& scene) {
    Curves out(family_count());
    for (std::size_t f = 0; f < out.size(); ++f) {
        if (!scene.enabled[f]) continue;
        auto c = compare::build_family(compare::all_families()[f].family, scene.points);
        if (c) out[f].curve = std::move(c).value();
        else out[f].error = c.failure();
    }
    return out;
}

// What the table measures: the scene and the point it moves.
struct MeasureKey {
    CompareScene scene;
    int moved = -1;
};
bool operator==(const MeasureKey& a, const MeasureKey& b) { return a.moved == b.moved && a.scene == b.scene; }

// Each piece sampled on its own interval, so changed pieces can be drawn apart.
std::vector<std::vector<P>> sample_pieces(const PiecewiseCurve<P>& curve, int total) {
    const std::size_t n = curve.piece_count();
    const int per_piece = std::max(6, total / static_cast<int>(std::max<std::size_t>(n, 1)));
    std::vector<std::vector<P>> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        out[i] = sample_curve([&](double u) { return curve.evaluate_piece(i, u).position; }, curve.piece_begin(i),
                              curve.piece_end(i), per_piece);
    }
    return out;
}

class CompareDemo final : public SceneDemo<CompareScene> {
public:
    CompareDemo() {
        doc_ = compare::default_scene();
        for (std::size_t f = 0; f < family_count(); ++f) {
            const FamilyInfo& info = compare::all_families()[f];
            ControlSpec spec{info.id, info.label, ControlKind::checkbox, 0, 1, 0, {},
                             // TRANSLATORS: {family} is a family's name, as its checkbox says it.
                             N_("Draws the {family} curve and measures it in the table."), static_cast<char>('1' + f)};
            spec.help_args = {{"family", info.label}};  // translated with the help, where it is shown
            add_control(std::move(spec),
                        [this, f] { return doc_.enabled[f] ? 1.0 : 0.0; },
                        [this, f](double v) { doc_.enabled[f] = v != 0.0; });
        }
    }

    void panel(Canvas&, const Overlays&) override {
        point_editing_hint();
        refresh_measures();
        ImGui::PushTextWrapPos(0.0f);
        if (measure_pending_) fitting_text(i18n::tr("(many points: the table updates when the drag ends)"), true);
        // TRANSLATORS: explains the table's columns "Through?", "Joints" and "Local?"; P{index} is a point's name.
        // xgettext:no-c-format
        const char* explanation = i18n::tr("Through?: does the curve pass through every point (else the largest "
                                           "distance). Joints: the weakest continuity where pieces meet. Local?: "
                                           "pieces that change when P{index} moves by 5% of the picture; click a "
                                           "point to choose it.");
        const std::string columns = i18n::format(explanation, {{"index", measured_.moved}});
        fitting_text(columns, true);
        if (!live_valid_) fitting_text(i18n::tr("Drag a point to count the pieces that change, live."), true);
        ImGui::PopTextWrapPos();
    }

    std::vector<ResultTable> tables() const override {
        ResultTable t{"desiderata",
                      "",
                      {i18n::tr("Family"), i18n::tr("Through?"), i18n::tr("Joints"), i18n::tr("Local?")},
                      {}};
        t.caption = doc_.points.size() < 2
                        ? i18n::tr("The table needs at least 2 points.")
                        : i18n::format(i18n::tr("Measured on these points (moving P{index}):"),
                                       {{"index", measured_.moved}});
        if (doc_.points.size() < 2) return {t};
        for (std::size_t f = 0; f < family_count() && f < measures_.size(); ++f) {
            if (!measured_.scene.enabled[f]) continue;
            t.rows.push_back({i18n::tr(compare::all_families()[f].short_label)});
            for (std::string& cell : measure_cells(measures_[f])) t.rows.back().push_back(std::move(cell));
        }
        if (!live_valid_) return {t};
        ResultTable live{"live",
                         i18n::format(i18n::tr("Dragging P{index}, pieces changed so far:"), {{"index", editor_.active()}}),
                         {i18n::tr("Family"), i18n::tr("Changed"), i18n::tr("Pieces")},
                         {}};
        for (std::size_t f = 0; f < family_count(); ++f)
            if (doc_.enabled[f] && live_[f].total > 0)
                live.rows.push_back({i18n::tr(compare::all_families()[f].short_label), std::to_string(live_[f].changed),
                                     std::to_string(live_[f].total)});
        return {t, live};
    }

    void draw(Canvas& canvas, const Overlays& ov) override {
        if (editor_.active() < 0) drag_base_ = doc_;
        editor_.update(canvas, doc_.points);
        const Curves& built = curves();
        // The curves as they were when the drag started.
        const Curves* base = editor_.active() >= 0 ? &base_curves_.get(drag_base_, build_all) : nullptr;
        refresh_measures();

        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        if (ov[polygon]) canvas.control_polygon(doc_.points);
        if (doc_.points.size() < 2)
            canvas.notice(i18n::tr("Every family needs at least 2 points. Double-click to add one."));
        else if (std::none_of(doc_.enabled.begin(), doc_.enabled.end(), [](bool b) { return b; }))
            canvas.notice(i18n::tr("All families are switched off: tick one in the panel, or press 1-6."));

        const int total = std::clamp(2 * samples_for_polygon(canvas.view(), doc_.points), 64, 8192);
        live_.assign(family_count(), compare::PieceChanges{});
        live_valid_ = base != nullptr;
        for (std::size_t f = 0; f < family_count(); ++f) {
            if (!doc_.enabled[f] || !built[f].curve) continue;
            const ImU32 color = family_color(th, compare::all_families()[f]);
            const PiecewiseCurve<P>& curve = *built[f].curve;
            if (base && (*base)[f].curve) {
                live_[f] = compare::changed_pieces(*(*base)[f].curve, curve,
                                                   1e-13 * compare::picture_scale(drag_base_.points));
                if (ov[ghost])
                    for (const auto& piece : sample_pieces(*(*base)[f].curve, total))
                        canvas.polyline(piece, with_alpha(color, 0.35f), 1.5f * s);
            }
            const auto pieces = sample_pieces(curve, total);
            for (std::size_t i = 0; i < pieces.size(); ++i) {
                const bool hot = ov[changed] && live_valid_ && i < live_[f].piece_changed.size() &&
                                 live_[f].piece_changed[i];
                canvas.polyline(pieces[i], color, (hot ? 5.0f : 2.5f) * s);
            }
            if (ov[joints])
                for (std::size_t i = 0; i + 1 < curve.piece_count(); ++i)
                    canvas.point(curve.position(curve.piece(i).end), 3.0f * s, color, th.background);
        }
        // The legend under the handles, so that no point is ever hidden by it.
        if (ov[legend]) draw_legend(canvas, built);
        // The point the locality column moves wears the marker's ring (under its handle).
        if (const auto moved = std::size_t(moved_index()); moved < doc_.points.size())
            canvas.point(doc_.points[moved], canvas.handle_radius() * 1.15f, th.point, th.marker);
        draw_handles(canvas, doc_.points, editor_, {"P", 0, 40, {8, -8}});
    }

    // The continuity inspector shows the first switched-on family with joints.
    std::optional<PiecewiseCurve<P>> inspected_curve() const override {
        for (const auto& b : curves())
            if (b.curve && b.curve->piece_count() > 1) return b.curve;
        return std::nullopt;
    }

    std::vector<P> handles(const Overlays&) const override { return doc_.points; }

private:
    Result<CompareScene> read(const state::Json& fields) const override { return compare::read_scene(fields); }
    state::Json write(const CompareScene& scene) const override { return compare::write_scene(scene); }

    const Curves& curves() const { return curves_.get(doc_, build_all); }

    // The point the locality column moves: the selected one, else the middle one.
    int moved_index() const {
        const int sel = editor_.selected();
        if (sel >= 0 && sel < static_cast<int>(doc_.points.size())) return sel;
        return static_cast<int>(doc_.points.size()) / 2;
    }

    // The table follows the points, families and moved point; while many
    // points are dragged it waits for the end of the drag.
    void refresh_measures() {
        const MeasureKey key{doc_, moved_index()};
        const bool stale = measures_.empty() || !(key == measured_);
        measure_pending_ = stale && editor_.active() >= 0 && doc_.points.size() > kLiveMeasureLimit;
        if (!stale || measure_pending_) return;
        measures_.assign(family_count(), compare::FamilyMeasure{});
        for (std::size_t f = 0; f < family_count(); ++f)
            if (doc_.enabled[f])
                measures_[f] = compare::measure_family(compare::all_families()[f].family, doc_.points,
                                                       static_cast<std::size_t>(std::max(key.moved, 0)));
        measured_ = key;
    }

    // The legend; during a drag each row shows how many of its pieces changed.
    void draw_legend(Canvas& canvas, const Curves& built) {
        const Theme& th = canvas.theme();
        std::vector<LegendRow> rows;
        // On a small canvas (large UI scale, phone) the short names keep the key out of the way.
        const glm::dvec2 canvas_size = canvas.view().viewport_size();
        const bool compact = canvas_size.x < 560.0 * canvas.ui_scale() || canvas_size.y < 480.0 * canvas.ui_scale();
        for (std::size_t k = 0; k < family_count(); ++k) {
            if (!doc_.enabled[k]) continue;
            const FamilyInfo& info = compare::all_families()[k];
            const std::string family = i18n::tr(compact ? info.short_label : info.label);
            std::string text = family;
            if (!built[k].curve) {
                // TRANSLATORS: a legend row: {family} is not drawn because its curve cannot be built ({reason}).
                text = i18n::format(i18n::tr("{family}: off ({reason})"),
                                    {{"family", family}, {"reason", i18n::error_text(built[k].error)}});
            } else if (live_valid_ && live_[k].total > 0) {
                const std::size_t total = live_[k].total;
                // TRANSLATORS: a legend row during a drag: {changed} of the curve's {count} pieces moved.
                text = i18n::format(i18n::trn("{family}: {changed} of {count} piece changed",
                                              "{family}: {changed} of {count} pieces changed", total),
                                    {{"family", family}, {"changed", live_[k].changed}, {"count", total}});
            }
            rows.push_back({text, family_color(th, info), false});
        }
        ui::draw_legend(canvas, rows, doc_.points);
    }

    mutable Cached<CompareScene, Curves> curves_;
    Cached<CompareScene, Curves> base_curves_;
    CompareScene drag_base_;
    MeasureKey measured_;
    std::vector<compare::FamilyMeasure> measures_;
    bool measure_pending_ = false;
    std::vector<compare::PieceChanges> live_;
    bool live_valid_ = false;
};

DemoDescriptor describe() {
    const auto families = [](std::vector<std::string> ids) { return state::Json(std::move(ids)); };
    const state::Json wave = {{-3.5, -1.0}, {-2.5, 1.2}, {-1.0, 1.6}, {0.0, -0.6}, {1.2, -1.4}, {2.4, 0.8}, {3.5, 1.2}};
    return {
        "compare",
        N_("Comparing splines"),
        N_("Interpolation, continuity and locality measured side by side on the same points"),
        90,
        N_("What do we want from a curve? It should pass through the points (interpolation), be smooth "
        "where its pieces meet (continuity), and let one point change only the nearby part "
        "(locality). No cubic family gives all three at once.\n\n"
        "Catmull-Rom interpolates and is local: segment i depends on pᵢ₋₁ … pᵢ₊₂, so moving one point "
        "changes at most 4 segments, but it is only C¹. The natural cubic spline interpolates and is "
        "C², but its tangents come from one global tridiagonal system: moving one point changes every "
        "segment. The uniform cubic B-spline is C² and local (each point weights 4 spans), but it only "
        "passes near its points. Lagrange and Bezier curves are one polynomial: perfectly smooth, but "
        "every point moves the whole curve, and high-degree Lagrange oscillates (Runge).\n\n"
        "The table measures this on your points: the largest distance from a point to the curve, the "
        "weakest class at the joints, and how many pieces change when the selected point moves a little."),
        {N_(R"(C^k:\ p_-^{(j)}(u) = p_+^{(j)}(u)\ \text{for } j \le k)"),
         R"(G^1:\ p_-'(u) = \lambda\,p_+'(u),\ \lambda > 0)"},
        {{N_("All six families"),
          {{"points", wave},
           {"families", families({"lagrange", "catmull-rom", "centripetal", "natural", "bspline", "bezier"})}}},
         {N_("Local or global: Catmull-Rom, natural, B-spline"),
          {{"points", {{-4, 0}, {-3, 1}, {-2, 0}, {-1, 1}, {0, 0}, {1, 1}, {2, 0}, {3, 1}, {4, 0}}},
           {"families", families({"catmull-rom", "natural", "bspline"})}}},
         {N_("Interpolating or approximating"),
          {{"points", wave}, {"families", families({"natural", "bspline", "bezier"})}}},
         {N_("Uniform vs centripetal Catmull-Rom"),
          {{"points", {{-3, -1}, {-2.8, 1.5}, {-2.6, -1}, {0.5, 0.5}, {3, -1}, {3.2, 1.2}}},
           {"families", families({"catmull-rom", "centripetal"})}}},
         {N_("Runge: Lagrange on 11 points"),
          {{"points",
            {{-5, 0}, {-4, 0}, {-3, 0.1}, {-2, 0.3}, {-1, 1.5}, {0, 3}, {1, 1.5}, {2, 0.3}, {3, 0.1}, {4, 0}, {5, 0}}},
           {"families", families({"lagrange", "natural"})}}}},
        {{"polygon", N_("Control polygon"), 'p', true},
         {"joints", N_("Piece boundaries (joints)"), 'j', true},
         {"changed", N_("Thicken changed pieces"), 'h', true},
         {"ghost", N_("Curves before the drag"), 'o', true},
         {"legend", N_("Legend on the canvas"), 'k', true}}};
}

}  // namespace

SPLINELAB_REGISTER_DEMO(CompareDemo, describe);
SPLINELAB_USE_EXERCISE_SUPPORT(compare_scene_support);

// Its scene in words (core/ui/demos/compare_description.cpp), linked with this demo only.
const DescriberRegistration kDescriber{"compare", describe_compare};

}  // namespace splinelab::ui
