// Keyframe animation: a particle follows a path through draggable keys. The
// path (linear, Catmull-Rom, natural cubic) says where it goes; the timing
// (uniform parameter, constant speed by arc length, ease in/out) says when.
// Speed and acceleration over time show what each choice does to the motion.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "animation_timing.hpp"
#include "state/curve_scene.hpp"
#include "ui/legacy_demo.hpp"
#include "ui/function_plot.hpp"
#include "ui/point_editor.hpp"
#include "ui/tessellate.hpp"

namespace splinelab::ui {
namespace {

using anim::Interpolation;
using anim::KeyframeMotion;
using anim::MotionTable;
using anim::Timing;

const std::vector<std::pair<const char*, Interpolation>> kInterpolations = {
    {"linear", Interpolation::Linear}, {"catmull-rom", Interpolation::CatmullRom}, {"natural", Interpolation::Natural}};
const std::vector<std::pair<const char*, Timing>> kTimings = {
    {"uniform", Timing::Uniform}, {"arc-length", Timing::ArcLength}, {"ease", Timing::Ease}};

constexpr int kPlotSamples = 240;  // also the finite-difference step: h = T / 240
constexpr double kMinDuration = 0.5, kMaxDuration = 60.0;

// [SECTION] derived data: rebuilt whenever keys, interpolation, timing or duration change

struct Derived {
    std::vector<glm::dvec2> keys;
    Interpolation interpolation = Interpolation::Linear;
    Timing timing = Timing::Uniform;
    double duration = -1.0;

    std::optional<KeyframeMotion> motion;
    std::string error;
    MotionTable table;
    std::vector<glm::dvec2> ticks;  // positions at equal time steps
    std::vector<double> key_times;

    bool matches(const std::vector<glm::dvec2>& k, Interpolation i, Timing t, double d) const {
        return k == keys && i == interpolation && t == timing && d == duration;
    }
    void rebuild(const std::vector<glm::dvec2>& k, Interpolation i, Timing t, double d) {
        keys = k;
        interpolation = i;
        timing = t;
        duration = d;
        motion.reset();
        ticks.clear();
        key_times.clear();
        auto m = KeyframeMotion::build(keys, interpolation, timing, duration);
        error = m.error();
        if (!m) return;
        motion = std::move(m).value();
        table = anim::tabulate_motion(*motion, kPlotSamples);
        const int n = std::clamp(4 * static_cast<int>(motion->segments()), 12, 160);
        for (int k2 = 0; k2 <= n; ++k2) ticks.push_back(motion->position(duration * k2 / n));
        for (std::size_t j = 0; j <= motion->segments(); ++j) key_times.push_back(motion->key_time(j));
    }
};

class AnimationDemo final : public LegacyDemo {
public:
    AnimationDemo() {
        keys_ = {{-4, -1}, {-3.2, 0.6}, {-2.6, 1.2}, {0, 1.5}, {3.5, 0.5}, {4, -1.5}};
        time_ = 3.0;
    }

    void advance(double dt) override {
        if (!playing_) return;
        time_ += dt;
        if (time_ > duration_) time_ = std::fmod(time_, duration_);
    }

    // [SECTION] panel

    void legacy_controls(Canvas& canvas) override {
        refresh();
        ImGui::TextUnformatted("Path through the keys");
        radio_row(interpolation_, {{"Linear", Interpolation::Linear},
                                   {"Catmull-Rom", Interpolation::CatmullRom},
                                   {"Natural", Interpolation::Natural}});
        ImGui::TextUnformatted("Timing u(t)");
        radio_row(timing_, {{"Uniform u", Timing::Uniform}, {"Arc length", Timing::ArcLength}, {"Ease", Timing::Ease}});

        if (ImGui::Button(playing_ ? "Pause" : "Play")) playing_ = !playing_;
        ImGui::SameLine();
        float t = static_cast<float>(time_);
        if (ImGui::SliderFloat("time", &t, 0.0f, static_cast<float>(duration_), "%.2f s")) time_ = t;
        float d = static_cast<float>(duration_);
        if (ImGui::SliderFloat("duration", &d, float(kMinDuration), float(kMaxDuration), "%.1f s",
                               ImGuiSliderFlags_Logarithmic)) {
            const double fraction = time_ / duration_;
            duration_ = std::clamp(double(d), kMinDuration, kMaxDuration);
            time_ = fraction * duration_;
        }
        const bool can_delete = keys_.size() > 2;
        if (!can_delete) ImGui::BeginDisabled();
        if (ImGui::Button("Delete key")) {
            const int sel = editor_.selected();
            keys_.erase(keys_.begin() + (sel >= 0 ? sel : static_cast<int>(keys_.size()) - 1));
            editor_.select(-1);
        }
        if (!can_delete) ImGui::EndDisabled();
        ImGui::TextDisabled("Double-click: add, right-click: delete");

        refresh();
        if (!derived_.motion) return;
        const KeyframeMotion& m = *derived_.motion;
        const MotionTable& table = derived_.table;
        const auto now = m.sample_at(time_, table.step);
        ImGui::Text("u = %.3f of %d segments, path length %.2f", now.u, static_cast<int>(m.segments()), m.length());
        if (m.timing() != timing_) ImGui::TextDisabled("The path has no length: timing falls back to uniform.");

        const float plot_h = 110.0f * canvas.ui_scale();
        const int count = static_cast<int>(table.samples.size()) - 1;
        const double T = duration_;
        const auto at = [&table, count, T](double x) -> const anim::MotionSample& {
            const int k = std::clamp(static_cast<int>(std::lround(x / T * count)), 0, count);
            return table.samples[std::size_t(k)];
        };
        PlotSpec speed;
        speed.title = "Speed |v(t)| over time";
        speed.x_max = T;
        speed.y_max = std::max(table.max_speed * 1.2, 1e-9);
        speed.function_count = 1;
        speed.samples = count;
        speed.marker = time_;
        speed.show_marker_values = false;
        function_plot(speed, [&](int, double x) { return glm::length(at(x).velocity); }, canvas.theme(),
                      canvas.ui_scale(), plot_h);
        ImGui::Text("|v| = %.3f units/s   (0 .. %.3f)", glm::length(now.velocity), table.max_speed);

        PlotSpec accel;
        accel.title = "Acceleration |a(t)|, finite differences";
        accel.x_max = T;
        accel.y_max = table.acceleration_scale * 1.25;
        accel.function_count = 1;
        accel.samples = count;
        accel.marker = time_;
        accel.show_marker_values = false;
        function_plot(accel, [&](int, double x) { return glm::length(at(x).acceleration); }, canvas.theme(),
                      canvas.ui_scale(), plot_h);
        ImGui::Text("|a| = %.3f units/s²   (Δt = T/%d = %.3f s)", glm::length(now.acceleration), count, table.step);
        if (table.acceleration_spikes) {
            ImGui::PushTextWrapPos(0.0f);
            ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(canvas.theme().marker),
                               "Spikes cut off at the top: the velocity jumps at a key, so |a| ≈ |Δv|/Δt grows "
                               "without bound as Δt → 0.");
            ImGui::PopTextWrapPos();
        }
    }

    // [SECTION] canvas

    void legacy_draw(Canvas& canvas) override {
        EditorOptions opts;
        opts.min_points = 2;
        editor_.update(canvas, keys_, opts);
        refresh();

        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        if (!derived_.motion) {
            canvas.notice("This path cannot be built: " + derived_.error);
            draw_keys(canvas);
            return;
        }
        const KeyframeMotion& m = *derived_.motion;
        const auto& path = m.path();
        const int samples = std::max(samples_for_polygon(canvas.view(), keys_) * 2, 16 * static_cast<int>(m.segments()));
        canvas.polyline(sample_curve([&](double u) { return path.position(u); }, path.begin(), path.end(),
                                     std::min(samples, 16384)),
                        th.curve, 2.5f * s);

        if (show_ticks_)
            for (const auto& p : derived_.ticks) canvas.point(p, 2.5f * s, th.polygon, th.background);
        if (show_trail_) draw_trail(canvas);
        draw_keys(canvas);

        const auto now = m.sample_at(time_, derived_.table.step);
        // Arrows at a fixed scale for the whole motion: the fastest moment
        // (or the largest finite acceleration) is 110 pixels long.
        const double ppu = canvas.view().pixels_per_unit();
        const double limit = 160.0 * s / ppu;
        const auto vector_arrow = [&](glm::dvec2 value, double largest, ImU32 color, const char* name) {
            if (!(largest > 0.0)) return;
            glm::dvec2 d = value * (110.0 * s / ppu / largest);
            const double len = glm::length(d);
            if (!(len * ppu > 2.0)) return;
            const bool clipped = len > limit;
            if (clipped) d *= limit / len;
            canvas.arrow(now.position, now.position + d, color, 2.5f * s);
            canvas.label(now.position + d, clipped ? std::string(name) + " (spike, cut off)" : name, color);
        };
        if (show_velocity_) vector_arrow(now.velocity, derived_.table.max_speed, th.tangent, "v");
        if (show_acceleration_)
            vector_arrow(now.acceleration, derived_.table.acceleration_scale, th.series_color(3), "a");
        canvas.point(now.position, 9.0f * s, th.marker, th.point_outline);
        if (m.length() <= 0.0)
            canvas.notice("All keys sit at the same spot, so the particle has nowhere to go. Drag a key away.");
    }

    // [SECTION] state

    state::Json save_state() const override {
        return {{"points", state::write_points(keys_)},
                {"interpolation", state::choice_name(interpolation_, kInterpolations)},
                {"timing", state::choice_name(timing_, kTimings)},
                {"duration", duration_},
                {"time", time_}};
    }

    std::string load_state(const state::Json& doc) override {
        std::vector<std::string> known = {"points", "interpolation", "timing", "duration", "time"};
        known.insert(known.end(), state::kCommonFields.begin(), state::kCommonFields.end());
        if (auto ok = state::check_known_fields(doc, known); !ok) return ok.error();
        auto points = state::read_points<glm::dvec2>(doc, "points");
        if (!points) return points.error();
        if (points->size() < 2)
            return "\"points\" needs at least 2 keys, got " + std::to_string(points->size());
        auto interpolation = state::read_choice(doc, "interpolation", Interpolation::CatmullRom, kInterpolations);
        if (!interpolation) return interpolation.error();
        auto timing = state::read_choice(doc, "timing", Timing::Uniform, kTimings);
        if (!timing) return timing.error();
        auto duration = state::read_number(doc, "duration", 6.0, kMinDuration, kMaxDuration);
        if (!duration) return duration.error();
        auto time = state::read_number(doc, "time", 0.0, 0.0, duration.value());
        if (!time) return time.error();
        if (auto path = anim::keyframe_path(points.value(), interpolation.value()); !path) return path.error();
        keys_ = points.value();
        interpolation_ = interpolation.value();
        timing_ = timing.value();
        duration_ = duration.value();
        time_ = time.value();
        editor_.select(-1);
        return "";
    }

    OverlayList overlays() override {
        return {{"ticks", "Equal-time ticks along the path", 'k', &show_ticks_},
                {"trail", "Trail of past positions", 'r', &show_trail_},
                {"velocity", "Velocity vector v", 'v', &show_velocity_},
                {"acceleration", "Acceleration vector a", 'a', &show_acceleration_}};
    }

    std::vector<std::string> formulas() const override {
        return {R"(s(u) = \int_0^u \lVert p'(v) \rVert\,dv,\qquad u(t) = s^{-1}\!\left(\frac{t}{T}\,L\right)\ \text{(constant speed)})",
                R"(\text{ease in/out: } e(x) = \tfrac{1}{2}\,(1 - \cos \pi x))",
                R"(v(t) = \frac{dp}{dt} = p'(u)\,\frac{du}{dt},\qquad a(t) = \frac{dv}{dt})"};
    }

    std::string explanation() const override {
        return "Keyframing splits a motion in two. The path p(u) runs through the keys, one unit of u per "
               "segment; the timing u(t) decides where on the path the particle is at time t.\n\n"
               "Uniform timing, u = n·t/T, gives every segment the same time, so the particle rushes along "
               "long segments and crawls along short ones. For constant speed, measure the arc length "
               "s(u) = ∫₀ᵘ |p'(w)| dw and invert it: u(t) = s⁻¹(L·t/T). Easing keeps the arc-length idea but "
               "runs the distance through e(x) = (1 − cos πx)/2, so the particle starts and stops gently.\n\n"
               "By the chain rule v = p'(u)·u̇ and a = p''(u)·u̇² + p'(u)·ü. A linear path has a corner at every "
               "key: p' jumps, so the velocity jumps and the acceleration is an impulse there. The plot "
               "measures a by finite differences, (x(t+Δt) − 2x(t) + x(t−Δt))/Δt², which turns the impulse "
               "into a spike of height |Δv|/Δt. Catmull-Rom is C¹ (no jumps in v, a may jump); the natural "
               "cubic is C² (a is continuous too).";
    }

    std::vector<Preset> presets() const override {
        const state::Json uneven = {{-4, -1}, {-3.2, 0.6}, {-2.6, 1.2}, {0, 1.5}, {3.5, 0.5}, {4, -1.5}};
        const state::Json zigzag = {{-4, -1}, {-2, 1.5}, {0, -1}, {2, 1.5}, {4, -1}};
        return {{"Uneven keys, uniform timing",
                 {{"points", uneven}, {"interpolation", "catmull-rom"}, {"timing", "uniform"}, {"duration", 6.0}, {"time", 3.0}}},
                {"Constant speed (arc length)",
                 {{"points", uneven}, {"interpolation", "catmull-rom"}, {"timing", "arc-length"}, {"duration", 6.0}, {"time", 3.0}}},
                {"Ease in and out",
                 {{"points", uneven}, {"interpolation", "natural"}, {"timing", "ease"}, {"duration", 6.0}, {"time", 3.0}}},
                {"Corners: linear keys",
                 {{"points", zigzag}, {"interpolation", "linear"}, {"timing", "uniform"}, {"duration", 5.0}, {"time", 3.0}}},
                {"Smooth zig-zag (natural cubic)",
                 {{"points", zigzag}, {"interpolation", "natural"}, {"timing", "uniform"}, {"duration", 5.0}, {"time", 3.0}}}};
    }

    std::optional<PiecewiseCurve<glm::dvec2>> inspected_curve() const override {
        auto path = anim::keyframe_path(keys_, interpolation_);
        if (!path) return std::nullopt;
        return path.value();
    }

    std::vector<glm::dvec2> legacy_handles() const override { return keys_; }

private:
    template <class E>
    static void radio_row(E& value, const std::vector<std::pair<const char*, E>>& choices) {
        for (std::size_t i = 0; i < choices.size(); ++i) {
            if (i > 0) ImGui::SameLine();
            if (ImGui::RadioButton(choices[i].first, value == choices[i].second)) value = choices[i].second;
        }
    }

    void refresh() {
        if (!derived_.matches(keys_, interpolation_, timing_, duration_))
            derived_.rebuild(keys_, interpolation_, timing_, duration_);
        time_ = std::clamp(time_, 0.0, duration_);
    }

    void draw_keys(Canvas& canvas) {
        const Theme& th = canvas.theme();
        for (std::size_t i = 0; i < keys_.size(); ++i) {
            const int idx = static_cast<int>(i);
            const bool hot = idx == editor_.hovered() || idx == editor_.active();
            const float r = canvas.handle_radius() * (hot ? 1.35f : 1.0f);
            const ImU32 fill = idx == editor_.active() ? th.point_active : hot ? th.point_hover : th.point;
            canvas.point(keys_[i], r, fill, th.point_outline);
            char buf[48];
            if (i < derived_.key_times.size()) std::snprintf(buf, sizeof buf, "K%zu  %.2f s", i, derived_.key_times[i]);
            else std::snprintf(buf, sizeof buf, "K%zu", i);
            // Near the right edge the label goes to the left of its key.
            const float width = ImGui::CalcTextSize(buf).x / canvas.ui_scale();
            const bool flip = canvas.view().to_screen(keys_[i]).x + 12.0 * canvas.ui_scale() + ImGui::CalcTextSize(buf).x >
                              canvas.view().viewport_origin().x + canvas.view().viewport_size().x;
            canvas.label(keys_[i], buf, th.text, {flip ? -8.0 - width : 8.0, -8.0});
        }
    }

    // The last fifth of the duration, fading out towards the past.
    void draw_trail(Canvas& canvas) {
        const auto& samples = derived_.table.samples;
        const int count = static_cast<int>(samples.size()) - 1;
        const int now = std::clamp(static_cast<int>(std::floor(time_ / duration_ * count)), 0, count);
        const int first = std::max(0, now - count / 5);
        constexpr int kChunks = 6;
        const ImVec4 base = ImGui::ColorConvertU32ToFloat4(canvas.theme().marker);
        const int span = now - first;
        for (int c = 0; c < kChunks && span > 0; ++c) {
            const int a = first + span * c / kChunks, b = first + span * (c + 1) / kChunks;
            std::vector<glm::dvec2> pts;
            for (int k = a; k <= b; ++k) pts.push_back(samples[std::size_t(k)].position);
            ImVec4 col = base;
            col.w = 0.15f + 0.7f * float(c + 1) / float(kChunks);
            canvas.polyline(pts, ImGui::ColorConvertFloat4ToU32(col), 5.0f * canvas.ui_scale());
        }
    }

    std::vector<glm::dvec2> keys_;
    Interpolation interpolation_ = Interpolation::CatmullRom;
    Timing timing_ = Timing::Uniform;
    double duration_ = 6.0;
    double time_ = 0.0;
    bool playing_ = false;
    bool show_ticks_ = true;
    bool show_trail_ = true;
    bool show_velocity_ = true;
    bool show_acceleration_ = false;
    PointEditor editor_;
    Derived derived_;
};

}  // namespace

SPLINELAB_REGISTER_LEGACY_DEMO(100, "animation", "Keyframe animation",
                        "A particle through keyframes: path interpolation, arc-length timing, ease in/out", AnimationDemo);

}  // namespace splinelab::ui
