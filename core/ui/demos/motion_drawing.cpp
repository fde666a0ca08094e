#include "motion_drawing.hpp"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "i18n/translate.hpp"
#include "ui/function_plot.hpp"
#include "ui/result_table.hpp"
#include "ui/tessellate.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui::motion {
namespace {

using anim::MotionSample;
using anim::MotionTable;

// One plot of a quantity over the motion's time, from the table's samples.
void plot_over_time(const std::string& title, const MotionTable& table, double T, double now, double y_max,
                    glm::dvec2 MotionSample::*field, const Canvas& canvas) {
    const int count = static_cast<int>(table.samples.size()) - 1;
    // x over [0, T], y over [0, y_max], one function, the marker at `now` without its values.
    const PlotSpec spec{title, 0.0, T, 0.0, y_max, 1, count, now, false, -1};
    function_plot(
        spec,
        [&](int, double x) {
            const int k = std::clamp(static_cast<int>(std::lround(x / T * count)), 0, count);
            return glm::length(table.samples[std::size_t(k)].*field);
        },
        canvas.theme(), canvas.ui_scale(), 110.0f * canvas.ui_scale());
}

}  // namespace

void draw_path(Canvas& canvas, const anim::KeyframeMotion& motion, ImU32 color, float width, int samples) {
    const auto& path = motion.path();
    canvas.polyline(sample_curve([&](double u) { return path.position(u); }, path.begin(), path.end(), samples), color,
                    width);
}

void draw_trail(Canvas& canvas, const MotionTable& table, double time, double duration) {
    const auto& samples = table.samples;
    const int count = static_cast<int>(samples.size()) - 1;
    const int now = std::clamp(static_cast<int>(std::floor(time / duration * count)), 0, count);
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

void draw_vector(Canvas& canvas, glm::dvec2 at, glm::dvec2 value, double largest, ImU32 color, const char* name) {
    if (!(largest > 0.0)) return;
    const float s = canvas.ui_scale();
    const double ppu = canvas.view().pixels_per_unit();
    const glm::dvec2 d = value * (110.0 * s / ppu / largest);
    if (!(glm::length(d) * ppu > 2.0)) return;  // shorter than 2 px: no arrow to see
    canvas.arrow(at, at + d, color, 2.5f * s);
    canvas.label(at + d, name, color);
}

void motion_plots(const Canvas& canvas, const anim::KeyframeMotion& m, const MotionTable& table, double time,
                  anim::Timing requested) {
    const auto now = m.exact_at(time);
    const std::size_t segments = m.segments();
    const std::string where = i18n::format(
        i18n::trn("u = {u} of {count} segment, path length {length}", "u = {u} of {count} segments, path length {length}",
                  segments),
        {{"u", format_cell(now.u, "%.3f")}, {"count", segments}, {"length", format_cell(m.length(), "%.2f")}});
    fitting_text(where);
    if (m.timing() != requested)
        fitting_text(i18n::tr("The path has no length: timing falls back to uniform."), true);
    const double T = m.duration();
    plot_over_time(i18n::tr("Speed |v(t)| over time"), table, T, time, std::max(table.max_speed * 1.2, 1e-9),
                   &MotionSample::velocity, canvas);
    const std::string speed =
        i18n::format(i18n::tr("|v| = {speed} units/s   (0 .. {max})"),
                     {{"speed", format_cell(glm::length(now.velocity), "%.3f")},
                      {"max", format_cell(table.max_speed, "%.3f")}});
    fitting_text(speed);
    plot_over_time(i18n::tr("Acceleration |a(t)|, exact (chain rule)"), table, T, time, table.acceleration_scale * 1.25,
                   &MotionSample::acceleration, canvas);
    const std::string acceleration = i18n::format(
        i18n::tr("|a| = {acceleration} units/s²"), {{"acceleration", format_cell(glm::length(now.acceleration), "%.3f")}});
    fitting_text(acceleration);
    if (!table.velocity_jumps) return;
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(canvas.theme().marker), "%s",
                       m.timing() == anim::Timing::KeyTimes
                           ? i18n::tr("Key times give each segment its own rate u̇ = 1/(tᵢ₊₁ − tᵢ), so the velocity "
                                      "jumps at a key where the rate changes (or at a corner): there a is an impulse, "
                                      "which no plot can draw.")
                           : i18n::tr("The velocity jumps at a corner key: there a is an impulse, which no plot can "
                                      "draw. Measured frame by frame, |a| ≈ |Δv|/Δt grows without bound as Δt → 0."));
    ImGui::PopTextWrapPos();
}

}  // namespace splinelab::ui::motion
