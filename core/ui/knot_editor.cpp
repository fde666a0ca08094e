#include "knot_editor.hpp"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "canvas.hpp"
#include "function_plot.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "math/bspline_basis.hpp"
#include "state/json_fields.hpp"
#include "state/limits.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::tr;

namespace {

ImU32 with_alpha(ImU32 color, int alpha) {
    return (color & ~IM_COL32_A_MASK) | (static_cast<ImU32>(std::clamp(alpha, 0, 255)) << IM_COL32_A_SHIFT);
}

// "N" followed by the index in subscript digits (U+2080..U+2089).
std::string subscript_name(const char* letter, std::size_t index) {
    std::string out = letter;
    for (char c : std::to_string(index)) {
        out += "\xE2\x82";
        out += static_cast<char>(0x80 + (c - '0'));
    }
    return out;
}

// The p+1 functions non-zero on `span` at u; with weights the rational
// R_i = N_i w_i / Σ N_j w_j.
BasisValues active_basis(const KnotVector& kv, std::size_t span, double u, const std::vector<double>* weights) {
    BasisValues at = cox_de_boor_basis(kv, span, u);
    if (!weights) return at;
    const auto pu = static_cast<std::size_t>(kv.degree());
    double sum = 0;
    for (std::size_t j = 0; j <= pu; ++j) sum += at[j] * (*weights)[span - pu + j];
    for (std::size_t j = 0; j <= pu; ++j) at[j] *= (*weights)[span - pu + j] / sum;
    return at;
}

}  // namespace

// [SECTION] knot vectors

Result<void> check_knots(const std::vector<double>& knots, int degree, std::size_t control_count) {
    if (auto read = state::read_parameters(state::Json{{"knots", knots}}, "knots"); !read) return read.failure();
    if (auto kv = KnotVector::from_values(knots, degree, control_count); !kv) return kv.failure();
    return {};
}

KnotWindow knot_window(const KnotVector& knots, double u) {
    const std::vector<double>& t = knots.values();
    if (t.size() <= 48) return {t.front(), t.back()};
    const std::size_t s = knots.find_span(u);
    const std::size_t lo = s >= 16 ? s - 16 : 0;
    const std::size_t hi = std::min(t.size() - 1, s + 17);
    return {t[lo], t[hi]};
}

// [SECTION] basis plot

void basis_plot(const BasisPlotSpec& spec, const Theme& theme, float ui_scale, float height) {
    ImGui::TextWrapped("%s", spec.title.c_str());
    if (!spec.knots) return;
    const KnotVector& kv = *spec.knots;
    const std::vector<double>& t = kv.values();
    const int p = kv.degree();
    const auto pu = static_cast<std::size_t>(p);
    const std::size_t n = kv.control_count();
    const bool rational = spec.weights && spec.weights->size() == n;

    const PlotArea area = reserve_plot_area(height, theme, false);
    const ImVec2 p0 = area.p0, p1 = area.p1;
    const float width = area.width;
    ImDrawList* dl = area.draw_list;
    const double x0 = spec.window.x0, x1 = spec.window.x1;
    const float pad = 8 * ui_scale;
    const auto sx = [&](double x) { return p0.x + pad + float((x - x0) / (x1 - x0)) * (width - 2 * pad); };
    const auto sy = [&](double y) { return p1.y - pad - float(y / 1.08) * (height - 2 * pad); };
    dl->PushClipRect(p0, p1, true);

    // Outside the domain [t_p, t_n] the functions do not sum to one: shade it.
    const double d0 = kv.domain_begin(), d1 = kv.domain_end();
    if (x0 < d0) dl->AddRectFilled(p0, {sx(d0), p1.y}, theme.grid);
    if (x1 > d1) dl->AddRectFilled({sx(d1), p0.y}, p1, theme.grid);
    dl->AddLine({p0.x, sy(0)}, {p1.x, sy(0)}, theme.axis);
    dl->AddLine({p0.x, sy(1)}, {p1.x, sy(1)}, theme.grid);
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= x0 && t[i] <= x1 && (i == 0 || t[i] != t[i - 1]))
            dl->AddLine({sx(t[i]), sy(0)}, {sx(t[i]), sy(0) - 6 * ui_scale}, theme.axis, 1.5f * ui_scale);

    // The plain basis outside the domain comes from the same knots padded by p
    // extra knots at each end: N_(i,p) depends only on t_i..t_(i+p+1), so it is
    // N_(i+p,p) of the padded vector, whose domain covers every knot.
    std::vector<double> padded_values;
    const double h = (t.back() - t.front()) / double(t.size());
    for (std::size_t k = pu; k >= 1; --k) padded_values.push_back(t.front() - double(k) * h);
    padded_values.insert(padded_values.end(), t.begin(), t.end());
    for (std::size_t k = 1; k <= pu; ++k) padded_values.push_back(t.back() + double(k) * h);
    const auto padded = KnotVector::from_values(std::move(padded_values), p, n + 2 * pu);

    // Samples: evenly spaced plus every knot in the window, so corners are exact.
    const int count = std::clamp(static_cast<int>(width / (2 * ui_scale)), 60, 400);
    std::vector<double> xs;
    for (int k = 0; k <= count; ++k) xs.push_back(x0 + (x1 - x0) * k / count);
    for (double v : t)
        if (v > x0 && v < x1) xs.push_back(v);
    std::sort(xs.begin(), xs.end());
    struct Sample {
        double x;
        long first;  // function index of values[0]; values cover first..first+p
        BasisValues values;
        bool valid;
    };
    std::vector<Sample> samples;
    samples.reserve(xs.size());
    for (double x : xs) {
        Sample s{x, 0, {}, true};
        if (rational) {
            if (x < d0 || x > d1) s.valid = false;
            else {
                const std::size_t span = kv.find_span(x);
                const BasisValues nv = cox_de_boor_basis(kv, span, x);
                double sum = 0;
                for (std::size_t j = 0; j <= pu; ++j) sum += nv[j] * (*spec.weights)[span - pu + j];
                for (std::size_t j = 0; j <= pu; ++j) s.values[j] = nv[j] * (*spec.weights)[span - pu + j] / sum;
                s.first = static_cast<long>(span) - p;
            }
        } else if (padded) {
            const std::size_t span = padded->find_span(x);
            s.values = cox_de_boor_basis(padded.value(), span, x);
            s.first = static_cast<long>(span) - 2 * p;
        } else if (x < d0 || x > d1) {
            s.valid = false;
        } else {
            const std::size_t span = kv.find_span(x);
            s.values = cox_de_boor_basis(kv, span, x);
            s.first = static_cast<long>(span) - p;
        }
        samples.push_back(s);
    }

    const double u = kv.clamp(spec.u);
    const std::size_t span_u = kv.find_span(u);
    const auto is_active = [&](std::size_t i) { return i + pu >= span_u && i <= span_u; };
    const auto owner = [&](std::size_t i) { return spec.wrap ? i % spec.wrap : i; };
    // Functions whose support [t_i, t_(i+p+1)] meets the window.
    const auto lo_it = std::upper_bound(t.begin(), t.end(), x0);
    const std::size_t first_visible = static_cast<std::size_t>(std::max<long>(0, (lo_it - t.begin()) - p - 2));
    const auto hi_it = std::lower_bound(t.begin(), t.end(), x1);
    const std::size_t last_visible = std::min(n - 1, static_cast<std::size_t>(hi_it - t.begin()));
    std::vector<ImVec2> line;
    for (int pass = 0; pass < 2; ++pass)  // faded ones first, the active and hovered ones on top
        for (std::size_t i = first_visible; i <= last_visible; ++i) {
            const bool hot = spec.hovered >= 0 && owner(i) == static_cast<std::size_t>(spec.hovered);
            const bool bold = is_active(i) || hot;
            if (bold != (pass == 1)) continue;
            const double s0 = t[i], s1 = t[i + pu + 1];
            line.clear();
            for (const Sample& s : samples) {
                if (!s.valid || s.x < s0 || s.x > s1) continue;
                const long j = static_cast<long>(i) - s.first;
                const double v = (j >= 0 && j <= p) ? s.values[static_cast<std::size_t>(j)] : 0.0;
                line.push_back({sx(s.x), sy(v)});
            }
            if (line.size() < 2) continue;
            const ImU32 c = theme.series_color(static_cast<int>(owner(i)));
            const float w = (hot ? 4.0f : bold ? 2.5f : 1.5f) * ui_scale;
            dl->AddPolyline(line.data(), static_cast<int>(line.size()), bold ? c : with_alpha(c, 80), ImDrawFlags_None,
                            w);
        }

    // The marker at u on the p+1 non-zero functions (their values: basis_table).
    const BasisValues at_u = active_basis(kv, span_u, u, rational ? spec.weights : nullptr);
    if (u >= x0 && u <= x1) {
        dl->AddLine({sx(u), p0.y}, {sx(u), p1.y}, theme.marker, 1.5f * ui_scale);
        for (std::size_t j = 0; j <= pu; ++j)
            dl->AddCircleFilled({sx(u), sy(at_u[j])}, 4 * ui_scale,
                                theme.series_color(static_cast<int>(owner(span_u - pu + j))));
    }
    dl->PopClipRect();
    dl->AddRect(p0, p1, theme.axis);
}

ResultTable basis_table(const KnotVector& kv, double u, const std::vector<double>* weights, std::size_t wrap) {
    const bool rational = weights && weights->size() == kv.control_count();
    const auto pu = static_cast<std::size_t>(kv.degree());
    const double at = kv.clamp(u);
    const std::size_t span = kv.find_span(at);
    const BasisValues values = active_basis(kv, span, at, rational ? weights : nullptr);
    const char* letter = rational ? "R" : "N";
    // TRANSLATORS: {functions} is "Nᵢ,ₚ" or "Rᵢ,ₚ" (the basis functions), {u} a number.
    ResultTable table{"basis-at-u",
                      format(tr("The p+1 non-zero {functions} at u = {u}"),
                             {{"functions", rational ? "Rᵢ,ₚ" : "Nᵢ,ₚ"}, {"u", format_cell(at)}}),
                      // TRANSLATORS: the header of a column of basis function values.
                      {"", i18n::trc("column", "value")}, {}};
    for (std::size_t j = 0; j <= pu; ++j) {
        const std::size_t i = span - pu + j;
        table.rows.push_back({subscript_name(letter, wrap ? i % wrap : i), format_cell(values[j])});
    }
    return table;
}

ResultTable knot_table(const KnotVector& kv, const KnotWindow& window, int selected) {
    const std::vector<double>& t = kv.values();
    ResultTable table{"knots", tr("Knot vector (the knots in view; ▶ selected)"),
                      {"", "tᵢ", i18n::trc("column", "multiplicity")}, {}};
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] < window.x0 || t[i] > window.x1) continue;
        const std::string mark = static_cast<int>(i) == selected ? "▶ " : "";
        table.rows.push_back({mark + subscript_name("t", i), format_cell(t[i]), std::to_string(kv.multiplicity(t[i]))});
    }
    return table;
}

// [SECTION] knot editor

bool KnotEditor::update(std::vector<double>& knots, int degree, std::size_t control_count, double u,
                        const KnotWindow& window, bool editable, const Theme& theme, float ui_scale) {
    const float spacing = 9.0f * ui_scale;
    const float width = ImGui::GetContentRegionAvail().x;
    const float height = 26.0f * ui_scale + spacing * float(degree + 1);
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##knotline", {std::max(width, 1.0f), height});
    const bool hovered = editable && (ImGui::IsItemHovered() || ImGui::IsItemActive());
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p1{p0.x + width, p0.y + height};
    dl->AddRectFilled(p0, p1, theme.background);
    dl->AddRect(p0, p1, theme.axis);

    // Knot value on x, stack level on y: the axis near the bottom, the same
    // horizontal padding as basis_plot so the two line up.
    const double pad = 8.0 * ui_scale;
    view_.set_viewport({p0.x, p0.y}, {width, height});
    view_.fit(Bounds<glm::dvec2>{{window.x0, 0.0}, {window.x1, 0.0}}, pad);
    view_.pan_pixels({0.0, 0.5 * height - 18.0 * ui_scale});
    const double level_world = spacing / view_.pixels_per_unit();
    std::vector<glm::dvec2> markers(knots.size());
    for (std::size_t i = 0, level = 0; i < knots.size(); ++i) {
        level = (i > 0 && knots[i] == knots[i - 1]) ? level + 1 : 0;
        markers[i] = {knots[i], (double(level) + 0.8) * level_world};
    }

    Canvas canvas(view_, theme, ui_scale, dl, hovered);
    bool changed = false;
    if (editable) {
        EditorOptions opts;
        opts.allow_add = false;
        opts.allow_delete = false;
        std::vector<glm::dvec2> moved = markers;
        const int before = editor_.active();
        editor_.update(canvas, moved, opts);
        const int a = editor_.active();
        if (a >= 0 && before < 0) drag_target_ = -1;
        if (a >= 0) selected_ = a;
        if (a >= 0 && moved[std::size_t(a)].x != markers[std::size_t(a)].x) {
            const double x = moved[std::size_t(a)].x;
            if (drag_target_ < 0) {
                // Peel a knot off its stack: the top one to the right, the bottom one to the left.
                auto lo = static_cast<std::size_t>(a), hi = lo;
                while (lo > 0 && knots[lo - 1] == knots[std::size_t(a)]) --lo;
                while (hi + 1 < knots.size() && knots[hi + 1] == knots[std::size_t(a)]) ++hi;
                drag_target_ = static_cast<int>(x > knots[std::size_t(a)] ? hi : lo);
            }
            const auto k = static_cast<std::size_t>(drag_target_);
            const double lo = k > 0 ? knots[k - 1] : -1e300, hi = k + 1 < knots.size() ? knots[k + 1] : 1e300;
            std::vector<double> candidate = knots;
            candidate[k] = std::clamp(x, lo, hi);
            if (candidate[k] != knots[k] && check_knots(candidate, degree, control_count)) {
                knots = std::move(candidate);
                changed = true;
            }
            selected_ = drag_target_;
        }
    }
    if (selected_ >= static_cast<int>(knots.size())) selected_ = -1;

    // The axis: the domain [t_p, t_n] bold, the rest muted.
    const auto pu = static_cast<std::size_t>(degree);
    const double d0 = knots[pu], d1 = knots[knots.size() - 1 - pu];
    canvas.polyline({{window.x0, 0}, {window.x1, 0}}, theme.axis, 1.5f * ui_scale);
    canvas.polyline({{std::max(d0, window.x0), 0}, {std::min(d1, window.x1), 0}}, theme.curve, 3.0f * ui_scale);
    if (u >= window.x0 && u <= window.x1)
        canvas.polyline({{u, -0.6 * level_world}, {u, (double(degree) + 1.6) * level_world}}, theme.marker,
                        1.5f * ui_scale);
    // Markers are recomputed after the edit so a dragged knot is drawn where it now is.
    for (std::size_t i = 0, level = 0; i < knots.size(); ++i) {
        level = (i > 0 && knots[i] == knots[i - 1]) ? level + 1 : 0;
        if (knots[i] < window.x0 || knots[i] > window.x1) continue;
        const glm::dvec2 m{knots[i], (double(level) + 0.8) * level_world};
        const int idx = static_cast<int>(i);
        const bool hot = idx == editor_.hovered() || idx == editor_.active();
        const ImU32 fill = idx == selected_ ? theme.point_active : hot ? theme.point_hover : theme.point;
        canvas.point(m, (hot ? 5.0f : 4.0f) * ui_scale, editable ? fill : theme.polygon, theme.point_outline);
    }
    canvas.label({d0, 0}, format_cell(d0, "%.3g"), theme.muted_text, {-4, 18});
    canvas.label({d1, 0}, format_cell(d1, "%.3g"), theme.muted_text, {-4, 18});
    return changed;
}

namespace {

// The indices lo..hi of the knots equal to knots[s].
std::pair<std::size_t, std::size_t> knot_group(const std::vector<double>& knots, std::size_t s) {
    std::size_t lo = s, hi = s;
    while (lo > 0 && knots[lo - 1] == knots[s]) --lo;
    while (hi + 1 < knots.size() && knots[hi + 1] == knots[s]) ++hi;
    return {lo, hi};
}

}  // namespace

std::string KnotEditor::raise_multiplicity(std::vector<double>& knots, int degree, std::size_t control_count) {
    if (selected_ < 0 || selected_ >= static_cast<int>(knots.size())) return tr("select a knot first");
    const auto s = static_cast<std::size_t>(selected_);
    const auto [lo, hi] = knot_group(knots, s);
    const auto pu = static_cast<std::size_t>(degree);
    const double v = knots[s];
    const bool end = v <= knots[pu] || v >= knots[knots.size() - 1 - pu];
    const std::size_t cap = end ? pu + 1 : pu;
    if (hi - lo + 1 >= cap)
        return format(end ? tr("this knot already has multiplicity {count} (the most at an end)")
                          : tr("this knot already has multiplicity {count} (the most inside the domain: the curve is "
                               "only C0 there)"),
                      {{"count", hi - lo + 1}});
    // Pull the nearer neighbouring knot onto this value.
    std::vector<std::size_t> order;
    if (lo > 0) order.push_back(lo - 1);
    if (hi + 1 < knots.size()) order.push_back(hi + 1);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return std::abs(knots[a] - v) < std::abs(knots[b] - v); });
    for (std::size_t k : order) {
        std::vector<double> candidate = knots;
        candidate[k] = v;
        if (KnotVector::from_values(candidate, degree, control_count)) {
            knots = std::move(candidate);
            return "";
        }
    }
    return tr("no neighbouring knot can join this one without emptying the domain");
}

std::string KnotEditor::nudge(std::vector<double>& knots, double delta, int degree, std::size_t control_count) {
    if (selected_ < 0 || selected_ >= static_cast<int>(knots.size())) return tr("select a knot first");
    const auto [lo, hi] = knot_group(knots, static_cast<std::size_t>(selected_));
    const std::size_t k = delta > 0 ? hi : lo;
    // The order never changes and distinct knots keep the state format's
    // minimum gap: stacking is m's job, so a nudge stops short of the neighbour.
    const double gap = state::limits::kMinParameterGap, side = delta > 0 ? 1.0 : -1.0;
    double v = knots[k] + delta;
    if (const std::size_t n = delta > 0 ? k + 1 : k - 1; n < knots.size()) {
        const double neighbour = knots[n];
        if (side * (neighbour - v) < gap) v = neighbour - side * gap;
        while (side * (neighbour - v) < gap) v = std::nextafter(v, -side * HUGE_VAL);  // rounding
    }
    if (!(delta > 0 ? v > knots[k] : v < knots[k]))
        // TRANSLATORS: t{index} names a knot; [m] is the key that stacks knots.
        return format(tr("t{index} is against its neighbour (m stacks them)"), {{"index", k}});
    std::vector<double> candidate = knots;
    candidate[k] = v;
    if (auto ok = check_knots(candidate, degree, control_count); !ok) return i18n::error_text(ok.failure());
    knots = std::move(candidate);
    select(static_cast<int>(k));
    return "";
}

std::string KnotEditor::set_value(std::vector<double>& knots, double v, int degree, std::size_t control_count) {
    if (selected_ < 0 || selected_ >= static_cast<int>(knots.size())) return tr("select a knot first");
    std::vector<double> candidate = knots;
    candidate[static_cast<std::size_t>(selected_)] = v;
    if (auto ok = check_knots(candidate, degree, control_count); !ok) return i18n::error_text(ok.failure());
    knots = std::move(candidate);
    return "";
}

std::string KnotEditor::lower_multiplicity(std::vector<double>& knots, int degree, std::size_t control_count) {
    if (selected_ < 0 || selected_ >= static_cast<int>(knots.size())) return tr("select a knot first");
    const auto s = static_cast<std::size_t>(selected_);
    const auto [lo, hi] = knot_group(knots, s);
    if (hi == lo) return tr("this knot is simple already (multiplicity 1)");
    const double v = knots[s];
    for (int side = 0; side < 2; ++side) {
        std::vector<double> candidate = knots;
        if (side == 0 && hi + 1 < knots.size()) candidate[hi] = 0.5 * (v + knots[hi + 1]);
        else if (side == 1 && lo > 0) candidate[lo] = 0.5 * (v + knots[lo - 1]);
        else continue;
        if (KnotVector::from_values(candidate, degree, control_count)) {
            knots = std::move(candidate);
            selected_ = static_cast<int>(side == 0 ? lo : hi);
            return "";
        }
    }
    return tr("there is no room to move a copy of this knot");
}

}  // namespace splinelab::ui
