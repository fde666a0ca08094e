// Blend shapes: a face as a neutral point list plus four targets; the shown
// face is neutral + Σ wᵢ (targetᵢ − neutral), with each weight a key curve
// over time. Play it, edit the keys, drag the points of any shape, and push
// a weight past [0, 1] to exaggerate or invert its target.
#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "blend_face.hpp"
#include "exercise/scene_support.hpp"
#include "i18n/translate.hpp"
#include "math/blend_shapes.hpp"
#include "ui/function_plot.hpp"
#include "ui/handles.hpp"
#include "ui/scene_demo.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

using Doc = state::BlendShapesDoc;
namespace limits = state::limits;

enum Overlay : std::size_t { neutral_ghost, target_ghosts, offsets };

constexpr double kMinKeyGap = 0.01;  // seconds between neighbouring keys the controls keep
// The demo opens mid-performance, as the preset "A short performance" does: at
// t = 0 every weight is 0 and the face is the neutral one, which shows no
// blend at all; at 1.2 s the smile is nearly full and the raised brows are
// still coming down, two targets mixed.
constexpr double kOpeningTime = 1.2;

class BlendShapesDemo final : public SceneDemo<Doc> {
public:
    BlendShapesDemo() {
        doc_.scene = blend::face_scene(doc_.duration);
        doc_.time = kOpeningTime;
        bind({"shape", N_("Drag the points of"), ControlKind::integer, 0, double(limits::kMaxBlendTargets), 1, {},
              N_("0: the neutral shape; i: target i.")}, shape_)
            .range = [this] { return ControlRange{0, double(targets().size())}; };
        add_control({"curve", N_("Weight curve"), ControlKind::integer, 1, double(limits::kMaxBlendTargets), 1, {},
                     N_("The target whose weight keys you edit.")},
                    [this] { return double(curve_ + 1); }, [this](double v) { select_curve(std::size_t(v) - 1); })
            .range = [this] { return ControlRange{1, double(targets().size())}; };
        bind({"key", N_("Key"), ControlKind::integer, 0, double(limits::kMaxAnimationKeys - 1), 1, {},
              N_("The key of that curve you edit.")}, key_)
            .range = [this] { return ControlRange{0, double(keys().size() - 1)}; };
        ControlSpec key_time{"key_time", N_("key time"), ControlKind::slider, 0, limits::kMaxDuration, 0.05, {},
                             N_("When the key is, between its neighbours.")};
        key_time.format = "%.2f s";
        add_control(key_time, [this] { return keys()[key_].time; }, [this](double v) { keys()[key_].time = v; })
            .range = [this] { return key_time_range(); };
        add_control({"key_weight", N_("key weight"), ControlKind::slider, limits::kMinBlendWeight, limits::kMaxBlendWeight,
                     0.05, {}, N_("The weight at the key; beyond 0..1 the target exaggerates or inverts.")},
                    [this] { return keys()[key_].value; }, [this](double v) { keys()[key_].value = v; });
        add_button("add_key", N_("Key the weight now"), N_("Adds a key at the current time on the weight curve."), 'k',
                   [this] { return keys().size() < limits::kMaxAnimationKeys; }, [this] { add_key(); });
        add_button("delete_key", N_("Delete key"), N_("Deletes the selected key (one stays)."), 'x',
                   [this] { return keys().size() > 1; }, [this] {
                       keys().erase(keys().begin() + std::ptrdiff_t(key_));
                       key_ = std::min(key_, keys().size() - 1);
                   });
        declare_clock(&Doc::time, &Doc::duration);
        declare_handles({{"P", N_("shape point"), {}}});
    }

    void panel(Canvas& canvas, const Overlays&) override {
        double lo = -0.2, hi = 1.2;
        for (const auto& t : targets())
            for (const auto& k : t.keys) lo = std::min(lo, k.value - 0.1), hi = std::max(hi, k.value + 0.1);
        PlotSpec spec{i18n::tr("Weights wᵢ(t): key curves"), 0, doc_.duration, lo, hi, int(targets().size()), 240, doc_.time, true,
                      int(curve_)};
        function_plot(spec, [&](int i, double t) { return evaluate_key_curve(targets()[std::size_t(i)].keys, t); },
                      canvas.theme(), canvas.ui_scale(), 120.0f * canvas.ui_scale());
        for (std::size_t i = 0; i < targets().size(); ++i) {
            // Notation and the target's name: nothing here is a sentence to translate.
            const std::string line = std::string(i == curve_ ? "▶" : " ") + " w" + std::to_string(i + 1) + " = " +
                                     format_cell(weights()[i], "%.2f") + "  " + target_name(i);
            fitting_text_colored(canvas.theme().series_color(int(i)), line);
        }
    }

    std::vector<ResultTable> tables() const override {
        using i18n::tr;
        using i18n::trc;
        ResultTable w{"weights", tr("The mix now"),
                      {trc("table column", "Target"), trc("table column", "name"), "w(t)", trc("table column", "keys")}, {}};
        const auto now = weights();
        for (std::size_t i = 0; i < targets().size(); ++i)
            w.rows.push_back({"T" + std::to_string(i + 1), target_name(i), format_cell(now[i], "%.3f"),
                              std::to_string(targets()[i].keys.size())});
        // TRANSLATORS: {index} numbers the blend targets from 1.
        ResultTable k{"keys", i18n::format(tr("Keys of weight curve {index}"), {{"index", curve_ + 1}}),
                      {trc("table column", "Key"), trc("table column", "time"), trc("table column", "weight")}, {}};
        const auto& ks = targets()[std::min(curve_, targets().size() - 1)].keys;
        for (std::size_t i = 0; i < ks.size(); ++i)
            k.rows.push_back({"K" + std::to_string(i), format_cell(ks[i].time, "%.2f s"), format_cell(ks[i].value, "%.2f")});
        return {w, k};
    }

    void draw(Canvas& canvas, const Overlays& ov) override {
        clamp_selection();
        auto& s = doc_.scene;
        std::vector<glm::dvec2>& edited = shape_ == 0 ? s.neutral : s.targets[shape_ - 1].points;
        editor_.update(canvas, edited, EditorOptions::drag_only());
        clamp_parameter();
        const Theme& th = canvas.theme();
        const float px = canvas.ui_scale();
        if (ov[neutral_ghost]) draw_shape(canvas, s.neutral, th.polygon, 1.5f * px, true);
        if (ov[target_ghosts])
            for (std::size_t i = 0; i < s.targets.size(); ++i)
                draw_shape(canvas, s.targets[i].points, with_alpha(th.series_color(int(i)), 0.45f), 1.2f * px, false);
        if (shape_ > 0) draw_shape(canvas, edited, th.series_color(int(shape_ - 1)), 1.8f * px, true);
        const auto mix = mixed();
        if (ov[offsets])
            for (std::size_t k = 0; k < mix.size(); ++k)
                if (glm::length(mix[k] - s.neutral[k]) > 0.02) canvas.arrow(s.neutral[k], mix[k], th.tangent, 1.2f * px);
        draw_shape(canvas, mix, th.curve, 3.0f * px, false);
        draw_handles(canvas, edited, editor_, {"", 0, 0, {8, -8}});
    }

    std::vector<glm::dvec2> handles(const Overlays&) const override {
        return shape_ == 0 ? doc_.scene.neutral : doc_.scene.targets[shape_ - 1].points;
    }

private:
    std::string describe_scene(const Overlays&) const override {
        std::string list;
        const auto w = weights();
        for (std::size_t i = 0; i < w.size(); ++i) list += (i ? ", " : "") + target_name(i) + " " + format_cell(w[i], "%.2f");
        // TRANSLATORS: {weights} lists each target's name and weight now, "smile 0.50, brows up 0.00".
        return i18n::format(i18n::tr("Weights now: {weights}."), {{"weights", list}});
    }

    Result<Doc> read(const state::Json& fields) const override { return state::read_blend_shapes(fields); }
    state::Json write(const Doc& doc) const override { return state::write_blend_shapes(doc); }
    void loaded() override {
        SceneDemo::loaded();
        clamp_selection();
    }

    const std::vector<state::BlendTarget>& targets() const { return doc_.scene.targets; }
    // A target's name as shown: the names of our own face (blend::face_scene) translated, a
    // name the scene's file gave that the catalog does not know as written.
    std::string target_name(std::size_t i) const {
        return i18n::trc("blend shape target", targets()[i].name);  // i18n: not shown (a context)
    }
    std::vector<CurveKey>& keys() { return doc_.scene.targets[curve_].keys; }
    const std::vector<CurveKey>& keys() const { return doc_.scene.targets[curve_].keys; }

    std::vector<double> weights() const {
        std::vector<double> w;
        for (const auto& t : targets()) w.push_back(evaluate_key_curve(t.keys, doc_.time));
        return w;
    }
    std::vector<glm::dvec2> mixed() const {
        std::vector<std::vector<glm::dvec2>> pts;
        for (const auto& t : targets()) pts.push_back(t.points);
        auto mix = blend_shapes(doc_.scene.neutral, pts, weights());
        return mix ? mix.value() : doc_.scene.neutral;
    }

    // A new document may have fewer targets or keys than the selection.
    void clamp_selection() {
        shape_ = std::min(shape_, targets().size());
        curve_ = std::min(curve_, targets().size() - 1);
        key_ = std::min(key_, keys().size() - 1);
    }
    void select_curve(std::size_t i) {
        curve_ = std::min(i, targets().size() - 1);
        key_ = std::min(key_, keys().size() - 1);
    }

    ControlRange key_time_range() const {
        const auto& ks = keys();
        const double lo = key_ == 0 ? 0.0 : ks[key_ - 1].time + kMinKeyGap;
        const double hi = key_ + 1 == ks.size() ? doc_.duration : ks[key_ + 1].time - kMinKeyGap;
        return {std::min(lo, ks[key_].time), std::max(hi, ks[key_].time)};
    }

    void add_key() {
        auto& ks = keys();
        const double t = doc_.time, w = evaluate_key_curve(ks, t);
        const auto at = std::lower_bound(ks.begin(), ks.end(), t, [](const CurveKey& k, double x) { return k.time < x; });
        if (at != ks.end() && at->time - t < kMinKeyGap) return;
        if (at != ks.begin() && t - std::prev(at)->time < kMinKeyGap) return;
        // Two statements: in one, begin() may be read before insert() reallocates.
        const auto inserted = ks.insert(at, {t, w});
        key_ = std::size_t(inserted - ks.begin());
    }

    void draw_shape(Canvas& canvas, const std::vector<glm::dvec2>& pts, ImU32 color, float width, bool dashed) {
        for (const auto& st : doc_.scene.strokes) {
            std::vector<glm::dvec2> line(pts.begin() + std::ptrdiff_t(st.start),
                                         pts.begin() + std::ptrdiff_t(st.start + st.count));
            if (st.closed) line.push_back(line.front());
            if (dashed) canvas.dashed_polyline(line, color, width, 5.0f * canvas.ui_scale());
            else canvas.polyline(line, color, width);
        }
    }

    std::size_t shape_ = 0, curve_ = 0, key_ = 0;
};

DemoDescriptor describe() {
    DemoDescriptor d{"blend-shapes", N_("Blend shapes"),
                     N_("A face mixed from target expressions, each weight a key curve over time"), 104, {}, {}, {}, {}};
    d.overlays = {{"neutral", N_("Neutral shape"), 'n', true},
                  {"targets", N_("Target shapes"), 'o', false},
                  {"offsets", N_("Offsets from neutral"), 'v', false}};
    d.formulas = {R"(x(t) = n + \sum_i w_i(t)\,(t_i - n))",
                  R"(w_i(t_k) = w_{ik},\qquad w_i'(t_k) = \frac{w_{i,k+1} - w_{i,k-1}}{t_{k+1} - t_{k-1}})"};
    d.explanation =
        N_("Blend shapes skip the skeleton: an artist models the same outline several times, once neutral and "
           "once per expression, with the points in the same order. Any mix is then the neutral shape plus each "
           "target's offset from it, scaled by that target's weight. The mix is linear in the weights, so all "
           "zeros give the neutral face, a single 1 gives that target, and two targets at 1 add their offsets.\n\n"
           "Animation keys the weights. Each weight is a curve over time through its keys: a cubic Hermite piece "
           "between neighbouring keys, with tangents from the neighbours (Catmull-Rom), so it is smooth at the "
           "keys and can overshoot a little between them. Keys beyond 0..1 are allowed: 2 doubles the offset (a "
           "caricature), −1 turns a smile into a frown.\n\n"
           "Pick a curve and a key in the panel to move it in time or in weight, key the current weight, and "
           "drag the points of the neutral shape or of any target to model your own expression.");
    const auto preset = [](const char* name, double duration, double time,
                           std::vector<std::vector<CurveKey>> keys) {
        Doc doc;
        doc.scene = blend::face_scene(duration);
        doc.duration = duration;
        doc.time = time;
        for (std::size_t i = 0; i < keys.size(); ++i) doc.scene.targets[i].keys = keys[i];
        return Preset{name, state::write_blend_shapes(doc)};
    };
    d.presets = {preset(N_("A short performance"), 4, kOpeningTime, {}),
                 preset(N_("Neutral: every weight 0"), 4, 0, {{{0, 0}}, {{0, 0}}, {{0, 0}}, {{0, 0}}}),
                 preset(N_("Exaggerated smile (w = 2)"), 4, 2, {{{0, 0}, {2, 2}, {4, 0}}, {{0, 0}}, {{0, 0}}, {{0, 0}}}),
                 preset(N_("Inverted smile (w = −1): a frown"), 4, 2,
                        {{{0, 0}, {2, -1}, {4, 0}}, {{0, 0}, {2, -0.6}, {4, 0}}, {{0, 0}}, {{0, 0}}}),
                 preset(N_("Surprise: brows and mouth added"), 4, 2,
                        {{{0, 0}}, {{0, 0}, {2, 1}, {4, 0}}, {{0, 0}, {2, 1}, {4, 0}}, {{0, 0}}})};
    return d;
}

}  // namespace

SPLINELAB_REGISTER_DEMO(BlendShapesDemo, describe);
SPLINELAB_USE_EXERCISE_SUPPORT(blend_shapes_scene_support);

}  // namespace splinelab::ui
