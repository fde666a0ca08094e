// Spline desiderata side by side: the same points through several families
// (Lagrange, Catmull-Rom uniform and centripetal, natural cubic, cubic
// B-spline, Bezier), and a table that measures on these very points whether
// each one interpolates, how smooth its joints are and how local its control
// is (compare_measure.hpp). Dragging a point shows live how many pieces of
// each curve change.
#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "compare_measure.hpp"
#include "state/curve_scene.hpp"
#include "ui/legacy_demo.hpp"
#include "ui/legend.hpp"
#include "ui/point_editor.hpp"
#include "ui/tessellate.hpp"

namespace splinelab::ui {
namespace {

using P = glm::dvec2;
using compare::Family;
using compare::FamilyInfo;
using compare::FamilyMeasure;
using compare::PieceChanges;

// Above this many points the O(n²) interpolation measurement waits for the
// end of a drag instead of running every frame.
constexpr std::size_t kLiveMeasureLimit = 60;
// Point names are drawn up to this many points; more would bury the picture.
constexpr std::size_t kMaxLabels = 40;

std::size_t family_count() { return compare::all_families().size(); }

ImU32 family_color(const Theme& th, const FamilyInfo& info) {
    return th.series_color(th.dark ? info.color_dark : info.color_light);
}

struct Built {
    std::optional<PiecewiseCurve<P>> curve;
    std::string error;
};

std::vector<Built> build_all(const std::vector<P>& points, const std::vector<bool>& enabled) {
    std::vector<Built> out(family_count());
    for (std::size_t f = 0; f < out.size(); ++f) {
        if (!enabled[f]) continue;
        auto c = compare::build_family(compare::all_families()[f].family, points);
        if (c) out[f].curve = std::move(c).value();
        else out[f].error = c.error();
    }
    return out;
}

// Each piece sampled on its own interval, so changed pieces can be drawn apart.
std::vector<std::vector<P>> sample_pieces(const PiecewiseCurve<P>& curve, int total) {
    const std::size_t n = curve.piece_count();
    const int per_piece = std::max(6, total / static_cast<int>(std::max<std::size_t>(n, 1)));
    std::vector<std::vector<P>> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const CurvePiece<P>& piece = curve.piece(i);
        out[i] = sample_curve([&](double u) { return piece.evaluate(u).position; }, piece.begin, piece.end, per_piece);
    }
    return out;
}

class CompareDemo final : public LegacyDemo {
public:
    CompareDemo() { reset(); }

    void reset() {
        points_ = {{-3.5, -1.0}, {-2.5, 1.2}, {-1.0, 1.6}, {0.0, -0.6}, {1.2, -1.4}, {2.4, 0.8}, {3.5, 1.2}};
        enabled_ = {true, true, false, true, true, true};
    }

    void legacy_controls(Canvas& canvas) override {
        const Theme& th = canvas.theme();
        refresh(editor_.active() >= 0);
        ImGui::TextDisabled("Families (keys 1-%zu)", family_count());
        for (std::size_t f = 0; f < family_count(); ++f) {
            const FamilyInfo& info = compare::all_families()[f];
            ImGui::PushID(static_cast<int>(f));
            ImGui::ColorButton("##swatch", ImGui::ColorConvertU32ToFloat4(family_color(th, info)),
                               ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoDragDrop,
                               {ImGui::GetFrameHeight(), ImGui::GetFrameHeight()});
            ImGui::SameLine();
            char label[96];
            std::snprintf(label, sizeof label, "%s  [%zu]", info.label, f + 1);
            bool on = enabled_[f];
            if (ImGui::Checkbox(label, &on)) enabled_[f] = on;
            ImGui::PopID();
        }
        ImGui::TextDisabled("Double-click: add, right-click: delete");
        ImGui::Spacing();
        measure_table(th);
    }

    void legacy_draw(Canvas& canvas) override {
        family_shortcuts();
        if (editor_.active() < 0) drag_base_ = points_;
        EditorOptions opts;
        opts.min_points = 1;
        editor_.update(canvas, points_, opts);
        const bool dragging = editor_.active() >= 0;
        if (dragging && !drag_base_built_) {
            drag_base_curves_ = build_all(drag_base_, enabled_);
            drag_base_built_ = true;
        } else if (!dragging) {
            drag_base_built_ = false;
            drag_base_curves_.clear();
        }
        refresh(dragging);

        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        if (show_polygon_) canvas.dashed_polyline(points_, th.polygon, 1.2f * s, 5.0f * s);
        if (points_.size() < 2) {
            canvas.notice("Every family needs at least 2 points. Double-click to add one.");
        } else if (std::none_of(enabled_.begin(), enabled_.end(), [](bool b) { return b; })) {
            canvas.notice("All families are switched off: tick one in the panel, or press 1-6.");
        }

        const int total = std::clamp(2 * samples_for_polygon(canvas.view(), points_), 64, 8192);
        live_.assign(family_count(), PieceChanges{});
        live_valid_ = dragging && drag_base_curves_.size() == family_count();
        for (std::size_t f = 0; f < family_count(); ++f) {
            if (!enabled_[f] || !built_[f].curve) continue;
            const FamilyInfo& info = compare::all_families()[f];
            const ImU32 color = family_color(th, info);
            const PiecewiseCurve<P>& curve = *built_[f].curve;
            if (live_valid_ && drag_base_curves_[f].curve) {
                live_[f] = compare::changed_pieces(*drag_base_curves_[f].curve, curve,
                                                   1e-13 * compare::picture_scale(drag_base_));
                if (show_ghost_)
                    for (const auto& piece : sample_pieces(*drag_base_curves_[f].curve, total))
                        canvas.polyline(piece, with_alpha(color, 0.35f), 1.5f * s);
            }
            const auto pieces = sample_pieces(curve, total);
            for (std::size_t i = 0; i < pieces.size(); ++i) {
                const bool hot = show_changed_ && live_valid_ && i < live_[f].piece_changed.size() &&
                                 live_[f].piece_changed[i];
                canvas.polyline(pieces[i], color, (hot ? 5.0f : 2.5f) * s);
            }
            if (show_joints_)
                for (std::size_t i = 0; i + 1 < curve.piece_count(); ++i)
                    canvas.point(curve.position(curve.piece(i).end), 3.0f * s, color, th.background);
        }

        for (std::size_t i = 0; i < points_.size(); ++i) {
            const int idx = static_cast<int>(i);
            const bool hot = idx == editor_.hovered() || idx == editor_.active();
            const bool sel = idx == moved_index();
            const float r = canvas.handle_radius() * (hot ? 1.35f : sel ? 1.15f : 1.0f);
            canvas.point(points_[i], r, idx == editor_.active() ? th.point_active : hot ? th.point_hover : th.point,
                         sel ? th.marker : th.point_outline);
            if (points_.size() <= kMaxLabels) canvas.label(points_[i], "P" + std::to_string(i), th.text);
        }
        if (show_legend_) draw_legend(canvas);
    }

    state::Json save_state() const override {
        state::Json families = state::Json::array();
        for (std::size_t f = 0; f < family_count(); ++f)
            if (enabled_[f]) families.push_back(compare::all_families()[f].id);
        return {{"points", state::write_points(points_)}, {"families", families}};
    }

    std::string load_state(const state::Json& doc) override {
        if (auto known = state::check_known_fields(doc, with_common({"points", "families"})); !known)
            return known.error();
        if (auto t = state::read_number(doc, "t", 0.0, -1e9, 1e9); !t) return t.error();
        auto points = state::read_points<P>(doc, "points");
        if (!points) return points.error();
        if (points->empty()) return "\"points\" must hold at least 1 point";
        std::vector<bool> enabled(family_count(), false);
        if (!doc.contains("families")) {
            enabled = {true, true, false, true, true, true};
        } else {
            const state::Json& list = doc["families"];
            if (!list.is_array()) return "\"families\" must be an array of family names";
            std::string choices;
            for (const auto& f : compare::all_families())
                choices += (choices.empty() ? "\"" : ", \"") + std::string(f.id) + "\"";
            for (std::size_t i = 0; i < list.size(); ++i) {
                const std::string where = "\"families\"[" + std::to_string(i) + "]";
                const auto family = list[i].is_string() ? compare::family_from_id(list[i].get<std::string>())
                                                        : std::nullopt;
                if (!family) return where + " must be one of " + choices + ", got " + list[i].dump();
                const auto at = static_cast<std::size_t>(family_index(*family));
                if (enabled[at]) return "\"families\" lists " + list[i].dump() + " twice";
                enabled[at] = true;
            }
        }
        points_ = std::move(points).value();
        enabled_ = enabled;
        editor_.select(-1);
        key_valid_ = false;
        return "";
    }

    OverlayList overlays() override {
        return {{"polygon", "Control polygon", 'p', &show_polygon_},
                {"joints", "Piece boundaries (joints)", 'j', &show_joints_},
                {"changed", "Thicken changed pieces", 'h', &show_changed_},
                {"ghost", "Curves before the drag", 'o', &show_ghost_},
                {"legend", "Legend on the canvas", 'k', &show_legend_}};
    }

    std::vector<std::string> formulas() const override {
        return {R"(C^k:\ p_-^{(j)}(u) = p_+^{(j)}(u)\ \text{for } j \le k)",
                R"(G^1:\ p_-'(u) = \lambda\,p_+'(u),\ \lambda > 0)"};
    }

    std::string explanation() const override {
        return "What do we want from a curve? It should pass through the points (interpolation), be smooth "
               "where its pieces meet (continuity), and let one point change only the nearby part "
               "(locality). No cubic family gives all three at once.\n\n"
               "Catmull-Rom interpolates and is local: segment i depends on pᵢ₋₁ … pᵢ₊₂, so moving one point "
               "changes at most 4 segments, but it is only C¹. The natural cubic spline interpolates and is "
               "C², but its tangents come from one global tridiagonal system: moving one point changes every "
               "segment. The uniform cubic B-spline is C² and local (each point weights 4 spans), but it only "
               "passes near its points. Lagrange and Bezier curves are one polynomial: perfectly smooth, but "
               "every point moves the whole curve, and high-degree Lagrange oscillates (Runge).\n\n"
               "The table measures this on your points: the largest distance from a point to the curve, the "
               "weakest class at the joints, and how many pieces change when the selected point moves a little.";
    }

    std::vector<Preset> presets() const override {
        const auto families = [](std::initializer_list<const char*> ids) {
            state::Json a = state::Json::array();
            for (const char* id : ids) a.push_back(id);
            return a;
        };
        const state::Json wave = {{-3.5, -1.0}, {-2.5, 1.2}, {-1.0, 1.6}, {0.0, -0.6},
                                  {1.2, -1.4}, {2.4, 0.8}, {3.5, 1.2}};
        return {{"All six families", {{"points", wave}, {"families", families({"lagrange", "catmull-rom", "centripetal",
                                                                              "natural", "bspline", "bezier"})}}},
                {"Local or global: Catmull-Rom, natural, B-spline",
                 {{"points", {{-4, 0}, {-3, 1}, {-2, 0}, {-1, 1}, {0, 0}, {1, 1}, {2, 0}, {3, 1}, {4, 0}}},
                  {"families", families({"catmull-rom", "natural", "bspline"})}}},
                {"Interpolating or approximating",
                 {{"points", wave}, {"families", families({"natural", "bspline", "bezier"})}}},
                {"Uniform vs centripetal Catmull-Rom",
                 {{"points", {{-3, -1}, {-2.8, 1.5}, {-2.6, -1}, {0.5, 0.5}, {3, -1}, {3.2, 1.2}}},
                  {"families", families({"catmull-rom", "centripetal"})}}},
                {"Runge: Lagrange on 11 points",
                 {{"points", {{-5, 0}, {-4, 0}, {-3, 0.1}, {-2, 0.3}, {-1, 1.5}, {0, 3}, {1, 1.5}, {2, 0.3},
                              {3, 0.1}, {4, 0}, {5, 0}}},
                  {"families", families({"lagrange", "natural"})}}}};
    }

    // The continuity inspector shows the first switched-on family with joints.
    std::optional<PiecewiseCurve<P>> inspected_curve() const override {
        const bool fresh = key_valid_ && key_points_ == points_ && key_enabled_ == enabled_;
        std::vector<Built> rebuilt;
        if (!fresh) rebuilt = build_all(points_, enabled_);
        for (const auto& b : fresh ? built_ : rebuilt)
            if (b.curve && b.curve->piece_count() > 1) return b.curve;
        return std::nullopt;
    }

    std::vector<P> legacy_handles() const override { return points_; }

private:
    static std::vector<std::string> with_common(std::vector<std::string> own) {
        own.insert(own.end(), state::kCommonFields.begin(), state::kCommonFields.end());
        return own;
    }

    static int family_index(Family family) {
        for (std::size_t f = 0; f < family_count(); ++f)
            if (compare::all_families()[f].family == family) return static_cast<int>(f);
        return 0;
    }

    // The point the locality column moves: the selected one, else the middle one.
    int moved_index() const {
        const int sel = editor_.selected();
        if (sel >= 0 && sel < static_cast<int>(points_.size())) return sel;
        return static_cast<int>(points_.size()) / 2;
    }

    void family_shortcuts() {
        const ImGuiIO& io = ImGui::GetIO();
        if (io.WantTextInput || io.KeyCtrl || io.KeyAlt || io.KeySuper) return;
        for (int i = 0; i < io.InputQueueCharacters.Size; ++i) {
            const int k = static_cast<int>(io.InputQueueCharacters[i]) - '1';
            if (k >= 0 && k < static_cast<int>(family_count())) enabled_[std::size_t(k)] = !enabled_[std::size_t(k)];
        }
    }

    // Curves when the points or families change; the table when the points,
    // families or moved point change (during a drag of many points, after it).
    void refresh(bool dragging) {
        if (!key_valid_ || key_points_ != points_ || key_enabled_ != enabled_) {
            built_ = build_all(points_, enabled_);
            key_points_ = points_;
            key_enabled_ = enabled_;
            key_valid_ = true;
        }
        const int moved = moved_index();
        const bool stale = !measured_valid_ || measured_points_ != points_ || measured_enabled_ != enabled_ ||
                           measured_index_ != moved;
        measure_pending_ = stale && dragging && points_.size() > kLiveMeasureLimit;
        if (!stale || measure_pending_) return;
        measures_.assign(family_count(), FamilyMeasure{});
        for (std::size_t f = 0; f < family_count(); ++f)
            if (enabled_[f])
                measures_[f] = compare::measure_family(compare::all_families()[f].family, points_,
                                                       static_cast<std::size_t>(std::max(moved, 0)));
        measured_points_ = points_;
        measured_enabled_ = enabled_;
        measured_index_ = moved;
        measured_valid_ = true;
    }

    void measure_table(const Theme& th) {
        if (points_.size() < 2) {
            ImGui::TextDisabled("The table needs at least 2 points.");
            return;
        }
        ImGui::TextWrapped("Measured on these points (moving P%d):", measured_index_);
        if (measure_pending_) ImGui::TextDisabled("(many points: the table updates when the drag ends)");
        // The cells first, so the table can tell whether it fits the panel.
        struct Row {
            const FamilyInfo* info;
            std::string cells[3];
            std::string tips[3];
        };
        std::vector<Row> rows;
        char buf[96];
        for (std::size_t f = 0; f < family_count(); ++f) {
            if (!enabled_[f] || f >= measures_.size()) continue;
            const FamilyMeasure& m = measures_[f];
            Row r{&compare::all_families()[f], {}, {}};
            if (!m.error.empty()) {
                r.cells[0] = "off";
                r.tips[0] = m.error;
            } else {
                if (!m.interpolation_measured) {
                    r.cells[0] = "not measured";
                    r.tips[0] = "more than " + std::to_string(compare::max_measured_points) + " points";
                } else {
                    std::snprintf(buf, sizeof buf, "%.2g", m.interpolation_error);
                    r.cells[0] = m.interpolates ? std::string("yes") : "no, " + std::string(buf);
                    std::snprintf(buf, sizeof buf, "largest distance from a point to the curve: %.3g",
                                  m.interpolation_error);
                    r.tips[0] = buf;
                }
                r.cells[1] = compare::continuity_text(m.continuity);
                r.tips[1] = std::to_string(m.continuity.joints) + " joints";
                std::snprintf(buf, sizeof buf, "%zu/%zu", m.locality.changed, m.locality.total);
                r.cells[2] = buf;
                std::snprintf(buf, sizeof buf, "moving P%d changes %zu of the %zu pieces", measured_index_,
                              m.locality.changed, m.locality.total);
                r.tips[2] = buf;
            }
            rows.push_back(std::move(r));
        }
        const char* headers[4] = {"Family", "Through?", "Joints", "Local?"};
        float width = 0.0f;
        for (int c = 0; c < 4; ++c) {
            float w = ImGui::CalcTextSize(headers[c]).x;
            for (const Row& r : rows)
                w = std::max(w, ImGui::CalcTextSize(c == 0 ? r.info->short_label : r.cells[c - 1].c_str()).x);
            width += w + 2.0f * ImGui::GetStyle().CellPadding.x + 1.0f;
        }
        // Scrolls sideways only when the panel is narrower than the table (large UI scale).
        const bool scroll = width > ImGui::GetContentRegionAvail().x;
        ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
        ImVec2 size{0.0f, 0.0f};
        if (scroll) {
            flags |= ImGuiTableFlags_ScrollX;
            size.y = float(rows.size() + 1) * (ImGui::GetTextLineHeight() + 2.0f * ImGui::GetStyle().CellPadding.y) +
                     ImGui::GetStyle().ScrollbarSize + 4.0f;
        }
        if (ImGui::BeginTable("##desiderata", 4, flags, size)) {
            for (const char* h : headers) ImGui::TableSetupColumn(h);
            ImGui::TableHeadersRow();
            for (const Row& r : rows) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(family_color(th, *r.info)), "%s", r.info->short_label);
                for (int c = 0; c < 3; ++c) {
                    ImGui::TableNextColumn();
                    ImGui::TextUnformatted(r.cells[c].c_str());
                    if (!r.tips[c].empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", r.tips[c].c_str());
                }
            }
            ImGui::EndTable();
        }
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled("Through?: does the curve pass through every point (else the largest distance). "
                            "Joints: the weakest continuity where pieces meet. Local?: pieces that change when "
                            "P%d moves by 5%% of the picture; click a point to choose it.",
                            measured_index_);
        if (live_valid_) {
            ImGui::Text("Dragging P%d, pieces changed so far:", editor_.active());
            for (std::size_t f = 0; f < family_count(); ++f)
                if (enabled_[f] && f < live_.size() && live_[f].total > 0)
                    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(family_color(th, compare::all_families()[f])),
                                       "  %s: %zu of %zu", compare::all_families()[f].short_label, live_[f].changed,
                                       live_[f].total);
        } else {
            ImGui::TextDisabled("Drag a point to count the pieces that change, live.");
        }
        ImGui::PopTextWrapPos();
    }

    // The legend; during a drag each row shows how many of its pieces changed.
    void draw_legend(Canvas& canvas) {
        const Theme& th = canvas.theme();
        std::vector<LegendRow> rows;
        // On a small canvas (large UI scale, phone) the short names keep the key out of the way.
        const glm::dvec2 canvas_size = canvas.view().viewport_size();
        const bool compact = canvas_size.x < 560.0 * canvas.ui_scale() || canvas_size.y < 480.0 * canvas.ui_scale();
        for (std::size_t k = 0; k < family_count(); ++k) {
            if (!enabled_[k]) continue;
            const FamilyInfo& info = compare::all_families()[k];
            std::string text = compact ? info.short_label : info.label;
            if (!built_[k].curve) text += ": off (" + built_[k].error + ")";
            else if (live_valid_ && live_[k].total > 0)
                text += ": " + std::to_string(live_[k].changed) + " of " + std::to_string(live_[k].total) +
                        " pieces changed";
            rows.push_back({text, family_color(th, info), false});
        }
        ui::draw_legend(canvas, rows);  // the shared card, not this member
    }

    std::vector<P> points_;
    std::vector<bool> enabled_;
    PointEditor editor_;
    bool show_polygon_ = true;
    bool show_joints_ = true;
    bool show_changed_ = true;
    bool show_ghost_ = true;
    bool show_legend_ = true;

    // derived: the curves, keyed on points + families
    bool key_valid_ = false;
    std::vector<P> key_points_;
    std::vector<bool> key_enabled_;
    std::vector<Built> built_;
    // the table, keyed on points + families + moved point
    bool measured_valid_ = false;
    bool measure_pending_ = false;
    std::vector<P> measured_points_;
    std::vector<bool> measured_enabled_;
    int measured_index_ = -1;
    std::vector<FamilyMeasure> measures_;
    // the drag in progress: the curves as they were when it started
    std::vector<P> drag_base_;
    bool drag_base_built_ = false;
    std::vector<Built> drag_base_curves_;
    std::vector<PieceChanges> live_;
    bool live_valid_ = false;
};

}  // namespace

SPLINELAB_REGISTER_LEGACY_DEMO(90, "compare", "Comparing splines",
                        "Interpolation, continuity and locality measured side by side on the same points",
                        CompareDemo);

}  // namespace splinelab::ui
