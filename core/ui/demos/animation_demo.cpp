// Keyframe animation: a particle follows a path through draggable keys. The
// path (linear, Catmull-Rom, natural cubic) says where it goes; the timing
// (uniform parameter, constant speed by arc length, ease in/out, or each
// key's own time, moved on the timeline) says when.
// Speed and acceleration over time show what each choice does to the motion.
#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "exercise/scene_support.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "state/scenes/animation.hpp"
#include "state/scenes/key_timeline.hpp"
#include "ui/scene_description.hpp"
#include "ui/demos/motion_drawing.hpp"
#include "ui/handles.hpp"
#include "ui/scene_demo.hpp"
#include "ui/tessellate.hpp"
#include "ui/timed_notice.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

using state::AnimationDoc;
using state::AnimationScene;
using anim::KeyframeMotion;
using anim::MotionTable;

enum Overlay : std::size_t { ticks, trail, velocity, acceleration };

constexpr int kPlotSamples = 240;
constexpr double kKeyTimeStep = 0.05;  // seconds per , or . (the time slider's step)
using anim::Timing;

// What is built from the scene: the timed motion, its table, the
// equal-time ticks and when the particle passes each key; or why there is none.
struct Built {
    std::optional<KeyframeMotion> motion;
    Error error;  // why there is no motion (translated when shown)
    MotionTable table;
    std::vector<glm::dvec2> ticks;
    std::vector<double> key_times;  // the times in use, as the scene's own key times would hold them
};

Built build(const AnimationScene& s) {
    Built b;
    auto m = KeyframeMotion::build(s.keys, s.interpolation, s.timing, s.duration, s.key_times);
    if (!m) {
        b.error = m.failure();
        return b;
    }
    b.motion = std::move(m).value();
    b.table = anim::tabulate_motion(*b.motion, kPlotSamples);
    const int n = std::clamp(4 * static_cast<int>(b.motion->segments()), 12, 160);
    for (int k = 0; k <= n; ++k) b.ticks.push_back(b.motion->position(s.duration * k / n));
    for (std::size_t i = 0; i < s.keys.size(); ++i) b.key_times.push_back(b.motion->key_time(i));
    return b;
}

class AnimationDemo final : public SceneDemo<AnimationDoc> {
public:
    AnimationDemo() {
        doc_.scene.keys = {{-4, -1}, {-3.2, 0.6}, {-2.6, 1.2}, {0, 1.5}, {3.5, 0.5}, {4, -1.5}};
        doc_.time = 3.0;
        declare_handles({{"K", N_("keyframe"), {}}});
        bind({"interpolation", N_("Path through the keys"), ControlKind::choice, 0, 2, 1,
              {N_("Linear"), N_("Catmull-Rom"), N_("Natural")}, N_("How the path runs through the keys."), 'i'},
             doc_.scene.interpolation);
        add_control({"timing", N_("Timing u(t)"), ControlKind::choice, 0, 3, 1,
                     {N_("Uniform u"), N_("Arc length"), N_("Ease"), N_("Key times")},
                     N_("When the particle is where on the path; key times start from the times in use."), 't'},
                    [this] { return double(doc_.scene.timing); },
                    [this](double v) { state::switch_timing(doc_.scene, Timing(int(v)), times_in_use()); })
            .check = [this](double v) { return anim::Timing(int(v)) == Timing::KeyTimes ? can_time_keys() : Result<void>{}; };
        ControlSpec time{"time", N_("time"), ControlKind::slider, 0, 6, 0.05, {}, N_("Seconds since the start.")};
        time.format = "%.2f s";
        declare_parameter(time, &AnimationDoc::time, [this] { return ControlRange{0.0, doc_.scene.duration}; }, 1.0);
        ControlSpec duration{"duration", N_("duration"), ControlKind::slider, state::limits::kMinDuration,
                             state::limits::kMaxDuration, 0.5, {},
                             N_("Seconds for the whole motion; the time keeps its fraction.")};
        duration.format = "%.1f s";
        add_control(duration, [this] { return doc_.scene.duration; }, [this](double v) {
            if (!state::change_duration(doc_, v))
                notice_.show(i18n::tr("At this duration two keys would be closer in time than the format allows: timed "
                                      "uniformly again."));
        });
        add_button("delete", N_("Delete key"), N_("Deletes the selected (else the last) key."), 'x',
                   [this] { return doc_.scene.keys.size() > 2; }, [this] { delete_key(); });
        const auto timed = [this] { return built().motion.has_value(); };
        add_button("previous_key", N_("Previous key"), N_("Selects the key passed last before now and goes to its time."),
                   '{',
                   timed, [this] { go_to_key(-1); });
        add_button("next_key", N_("Next key"), N_("Selects the key passed next after now and goes to its time."), '}',
                   timed,
                   [this] { go_to_key(+1); });
        declare_key_time();
    }

    void panel(Canvas& canvas, const Overlays&) override {
        point_editing_hint();
        const Built& b = built();
        if (!b.motion) return;
        motion::motion_plots(canvas, *b.motion, b.table, doc_.time, doc_.scene.timing);
    }

    // When the particle passes each key.
    std::vector<ResultTable> tables() const override {
        ResultTable t{"keys",
                      i18n::tr("Keys and when the particle passes them"),
                      // TRANSLATORS: a keyframe, not a key of the keyboard.
                      {i18n::trc("keyframe", "Key"), "x", "y", i18n::tr("time")},
                      {}};
        const std::vector<double>& times = times_in_use();
        for (std::size_t i = 0; i < doc_.scene.keys.size(); ++i)
            t.rows.push_back({"K" + std::to_string(i), format_cell(doc_.scene.keys[i].x, "%.2f"),
                              format_cell(doc_.scene.keys[i].y, "%.2f"), times.empty() ? "–" : format_cell(times[i], "%.2f s")});
        return {t};
    }

    void draw(Canvas& canvas, const Overlays& ov) override {
        EditorOptions opts;
        opts.min_points = 2;
        const EditEvents ev = editor_.update(canvas, doc_.scene.keys, opts);
        if (ev.added >= 0 && !state::key_inserted(doc_.scene, std::size_t(ev.added)))
            notice_.show(i18n::tr("No room on the timeline for the new key: the keys are timed uniformly again."));
        if (ev.deleted >= 0) {
            state::key_erased(doc_.scene, std::size_t(ev.deleted));
            editor_.select(-1);
        }
        clamp_parameter();
        notice_.draw(canvas);
        const Built& b = built();
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        if (!b.motion) {
            canvas.notice(i18n::format(i18n::tr("This path cannot be built: {reason}"),
                                       {{"reason", i18n::error_text(b.error)}}));
            draw_keys(canvas);
            return;
        }
        const KeyframeMotion& m = *b.motion;
        const int samples =
            std::max(samples_for_polygon(canvas.view(), doc_.scene.keys) * 2, 16 * static_cast<int>(m.segments()));
        motion::draw_path(canvas, m, th.curve, 2.5f * s, std::min(samples, 16384));
        if (ov[ticks])
            for (const auto& p : b.ticks) canvas.point(p, 2.5f * s, th.polygon, th.background);
        if (ov[trail]) motion::draw_trail(canvas, b.table, doc_.time, doc_.scene.duration);
        draw_keys(canvas);
        const auto now = m.exact_at(doc_.time);
        if (ov[velocity]) motion::draw_vector(canvas, now.position, now.velocity, b.table.max_speed, th.tangent, "v");
        if (ov[acceleration])
            motion::draw_vector(canvas, now.position, now.acceleration, b.table.acceleration_scale, th.series_color(3), "a");
        canvas.point(now.position, 9.0f * s, th.marker, th.point_outline);
        if (m.length() <= 0.0)
            canvas.notice(i18n::tr("All keys sit at the same spot, so the particle has nowhere to go. Drag a key away."));
    }

    std::optional<PiecewiseCurve<glm::dvec2>> inspected_curve() const override {
        auto path = anim::keyframe_path(doc_.scene.keys, doc_.scene.interpolation);
        if (!path) return std::nullopt;
        return path.value();
    }

    std::vector<glm::dvec2> handles(const Overlays&) const override { return doc_.scene.keys; }

    void advance(double dt) override {
        notice_.advance(dt);
        SceneDemo::advance(dt);
    }

private:
    Result<AnimationDoc> read(const state::Json& fields) const override { return state::read_animation(fields); }
    state::Json write(const AnimationDoc& doc) const override { return state::write_animation(doc); }

    const Built& built() const { return built_.get(doc_.scene, build); }

    void delete_key() {
        auto& keys = doc_.scene.keys;  // more than 2: the button is enabled
        const std::size_t k = editor_.selected_or_last(keys.size());
        keys.erase(keys.begin() + static_cast<std::ptrdiff_t>(k));
        state::key_erased(doc_.scene, k);
        editor_.select(-1);
    }

    // [SECTION] key times: each key's own time, moved on the timeline
    // (the rules are values in state/scenes/key_timeline.hpp)

    void declare_key_time() {
        ControlSpec spec{"key_time", N_("key time"), ControlKind::number, 0, state::limits::kMaxDuration, kKeyTimeStep, {},
                         N_("When the particle passes the selected key; the keys then keep their own times.")};
        spec.format = "%.2f s";
        Control& c = add_control(spec, [this] { return selected_key_time(); }, [this](double v) { set_key_time(v); });
        c.enabled = [this] { return selected_key() >= 0 && built().motion.has_value(); };
        c.range = [this] {
            const auto r = state::key_time_range(times_in_use(), std::size_t(selected_key()), doc_.scene.duration);
            return ControlRange{r.min, r.max};
        };
        c.check = [this](double v) { return check_key_time(v); };
        add_command(',', N_("move the selected key earlier"), [this] { nudge_key_time(-kKeyTimeStep); });
        add_command('.', N_("move the selected key later"), [this] { nudge_key_time(+kKeyTimeStep); });
    }

    int selected_key() const {
        const auto k = editor_.selected_of(doc_.scene.keys.size());
        return k ? static_cast<int>(*k) : -1;
    }
    double selected_key_time() const {
        const std::vector<double>& t = times_in_use();
        return selected_key() >= 0 && !t.empty() ? t[std::size_t(selected_key())] : 0.0;
    }
    const std::vector<double>& times_in_use() const { return built().key_times; }
    Result<void> can_time_keys() const {
        if (!built().motion)
            return make_error(ErrorCode::invalid, N_("the path cannot be built, so its keys have no times"));
        return state::check_key_times(times_in_use(), doc_.scene.keys.size(), doc_.scene.duration);
    }
    Result<void> check_key_time(double v) const {
        if (selected_key() < 0) return make_error(ErrorCode::invalid, N_("select a key first"));
        return state::check_moved_key(times_in_use(), std::size_t(selected_key()), v, doc_.scene);
    }
    void set_key_time(double v) {
        if (!check_key_time(v)) return;
        state::switch_timing(doc_.scene, Timing::KeyTimes, times_in_use());
        if (doc_.scene.timing == Timing::KeyTimes) doc_.scene.key_times[std::size_t(selected_key())] = v;
    }
    void nudge_key_time(double step) {
        if (selected_key() < 0)
            // TRANSLATORS: [ ] and { } select a key, , and . move its time; keep the keys as written.
            return notice_.show(i18n::tr("Select a key first ([ ] or { }), then , and . move its time."));
        if (Result<void> ok = can_time_keys(); !ok)
            return notice_.show(i18n::format(i18n::tr("These keys cannot take times of their own: {reason}."),
                                             {{"reason", i18n::error_text(ok.failure())}}));
        const double to = state::stepped_key_time(times_in_use(), std::size_t(selected_key()), doc_.scene.duration, step);
        if (to == selected_key_time()) {
            // TRANSLATORS: K{index} is a keyframe's name (K0, K1, ...).
            const char* text = step < 0 ? i18n::tr("K{index} is as early as its neighbours and the duration allow.")
                                        : i18n::tr("K{index} is as late as its neighbours and the duration allow.");
            return notice_.show(i18n::format(text, {{"index", selected_key()}}));
        }
        set_key_time(to);
    }
    void go_to_key(int direction) {
        const std::vector<double>& t = times_in_use();
        if (const auto k = state::next_key(t, doc_.time, direction)) {
            editor_.select(static_cast<int>(*k));
            doc_.time = t[*k];
        }
    }

    // The keys as handles, each named with the time the particle passes it.
    void draw_keys(Canvas& canvas) {
        const auto& keys = doc_.scene.keys;
        const std::vector<double>& times = times_in_use();
        for (std::size_t i = 0; i < keys.size(); ++i) {
            char buf[48];
            if (!times.empty()) std::snprintf(buf, sizeof buf, "K%zu  %.2f s", i, times[i]);
            else std::snprintf(buf, sizeof buf, "K%zu", i);
            draw_handle(canvas, keys[i], handle_state(editor_, static_cast<int>(i)), buf);
        }
    }

    mutable Cached<AnimationScene, Built> built_;
    TimedNotice notice_;
};

DemoDescriptor describe() {
    const state::Json uneven = {{-4, -1}, {-3.2, 0.6}, {-2.6, 1.2}, {0, 1.5}, {3.5, 0.5}, {4, -1.5}};
    const state::Json zigzag = {{-4, -1}, {-2, 1.5}, {0, -1}, {2, 1.5}, {4, -1}};
    const auto preset = [](const char* name, const state::Json& keys, const char* interpolation, const char* timing,
                           double duration) {
        return Preset{name,
                      {{"points", keys},
                       {"interpolation", interpolation},
                       {"timing", timing},
                       {"duration", duration},
                       {"time", 3.0}}};
    };
    return {
        "animation",
        N_("Keyframe animation"),
        N_("A particle through keyframes: path interpolation, arc-length timing, ease in/out"),
        100,
        N_("Keyframing splits a motion in two. The path p(u) runs through the keys, one unit of u per "
        "segment; the timing u(t) decides where on the path the particle is at time t.\n\n"
        "Uniform timing, u = n·t/T, gives every segment the same time, so the particle rushes along "
        "long segments and crawls along short ones. For constant speed, measure the arc length "
        "s(u) = ∫₀ᵘ |p'(w)| dw and invert it: u(t) = s⁻¹(L·t/T). Easing keeps the arc-length idea but "
        "runs the distance through e(x) = (1 − cos πx)/2, so the particle starts and stops gently.\n\n"
        "By the chain rule v = p'(u)·u̇ and a = p''(u)·u̇² + p'(u)·ü; the plots use these exact values "
        "(u̇ and ü follow from differentiating s(u(t)) twice). A linear path has a corner at every key: p' "
        "jumps, so the velocity jumps and the acceleration is an impulse there, which a frame-by-frame "
        "estimate (x(t+Δt) − 2x(t) + x(t−Δt))/Δt² shows as a spike of height |Δv|/Δt. Catmull-Rom is C¹ "
        "(no jumps in v, a may jump); the natural cubic is C² (a is continuous too)."),
        // TRANSLATORS: LaTeX; translate only the words inside \text{...}.
        {N_(R"(s(u) = \int_0^u \lVert p'(v) \rVert\,dv,\qquad u(t) = s^{-1}\!\left(\frac{t}{T}\,L\right)\ \text{(constant speed)})"),
         // TRANSLATORS: LaTeX; translate only the words inside \text{...}.
         N_(R"(\text{ease in/out: } e(x) = \tfrac{1}{2}\,(1 - \cos \pi x))"),
         R"(v(t) = p'(u)\,\dot u,\qquad a(t) = p''(u)\,\dot u^2 + p'(u)\,\ddot u)"},
        {preset(N_("Uneven keys, uniform timing"), uneven, "catmull-rom", "uniform", 6.0),
         preset(N_("Constant speed (arc length)"), uneven, "catmull-rom", "arc-length", 6.0),
         preset(N_("Ease in and out"), uneven, "natural", "ease", 6.0),
         preset(N_("Corners: linear keys"), zigzag, "linear", "uniform", 5.0),
         preset(N_("Smooth zig-zag (natural cubic)"), zigzag, "natural", "uniform", 5.0)},
        {{"ticks", N_("Equal-time ticks along the path"), 'k', true},
         {"trail", N_("Trail of past positions"), 'r', true},
         {"velocity", N_("Velocity vector v"), 'v', true},
         {"acceleration", N_("Acceleration vector a"), 'a', false}}};
}

}  // namespace

SPLINELAB_REGISTER_DEMO(AnimationDemo, describe);
SPLINELAB_USE_EXERCISE_SUPPORT(animation_scene_support);

// Its scene in words (core/ui/demos/animation_description.cpp), linked with this demo only.
const DescriberRegistration kDescriber{"animation", describe_animation};

}  // namespace splinelab::ui
