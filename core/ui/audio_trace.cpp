#include "audio_trace.hpp"

#include <algorithm>
#include <cmath>

namespace splinelab::ui {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Where `v` lies in [lo, hi] as 0..1 (0.5 when the range is empty).
double unit(double v, double lo, double hi) { return hi - lo > 1e-12 * std::max(1.0, std::abs(hi)) ? (v - lo) / (hi - lo) : 0.5; }

// Linear interpolation of a per-sample series at `time`.
double at_time(const AudioTrace& trace, const std::vector<double>& series, double time) {
    const auto& t = trace.times;
    if (t.size() < 2) return series.empty() ? 0.0 : series.front();
    const double s = std::clamp(time / trace.seconds, 0.0, 1.0) * double(t.size() - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(s), t.size() - 2);
    const double f = s - double(i);
    return series[i] + f * (series[i + 1] - series[i]);
}

// The mark's own short sound at `age` seconds after it starts (0 when over).
double mark_sound(AudioMark mark, double age) {
    switch (mark) {
        case AudioMark::tick:  // a 12 ms click at 2 kHz
            return age < 0.012 ? 0.5 * std::sin(2 * kPi * 2000 * age) * (1 - age / 0.012) : 0.0;
        case AudioMark::curvature_jump:  // two 15 ms blips at 1.2 kHz
            return (age < 0.015 || (age > 0.03 && age < 0.045)) ? 0.45 * std::sin(2 * kPi * 1200 * age) : 0.0;
        case AudioMark::corner:  // an 80 ms buzz: a square wave at 110 Hz
            return age < 0.08 ? (std::sin(2 * kPi * 110 * age) >= 0 ? 0.35 : -0.35) : 0.0;
    }
    return 0.0;
}

}  // namespace

AudioMark audio_mark(const ContinuityReport& joint) {
    if (!joint.c0 || !joint.g1) return AudioMark::corner;
    if (!joint.g2) return AudioMark::curvature_jump;
    return AudioMark::tick;
}

AudioTrace make_audio_trace(const PiecewiseCurve<glm::dvec2>& curve, const AudioTraceOptions& options) {
    AudioTrace trace;
    trace.seconds = options.seconds;
    const std::size_t n = std::max<std::size_t>(options.steps, 2);
    const double u0 = curve.begin(), u1 = curve.end();
    std::vector<glm::dvec2> p(n);
    for (std::size_t i = 0; i < n; ++i) p[i] = curve.position(u0 + (u1 - u0) * double(i) / double(n - 1));
    glm::dvec2 lo = p.front(), hi = p.front();
    for (const glm::dvec2& q : p) lo = glm::min(lo, q), hi = glm::max(hi, q);
    const double octaves = std::log2(options.high_hz / options.low_hz);
    for (std::size_t i = 0; i < n; ++i) {
        const bool finite = std::isfinite(p[i].x) && std::isfinite(p[i].y);
        trace.times.push_back(options.seconds * double(i) / double(n - 1));
        trace.pitch_hz.push_back(options.low_hz * std::exp2(octaves * (finite ? unit(p[i].y, lo.y, hi.y) : 0.5)));
        trace.pan.push_back(finite ? 2.0 * unit(p[i].x, lo.x, hi.x) - 1.0 : 0.0);
    }
    if (u1 > u0)
        for (const auto& j : curve.joints())
            trace.events.push_back({options.seconds * (j.u - u0) / (u1 - u0), audio_mark(j.continuity)});
    return trace;
}

std::vector<float> render_audio_trace(const AudioTrace& trace, int sample_rate) {
    if (sample_rate <= 0 || !(trace.seconds > 0) || trace.times.empty()) return {};
    const auto frames = static_cast<std::size_t>(std::lround(trace.seconds * sample_rate));
    std::vector<float> out(2 * frames);
    const double dt = 1.0 / sample_rate, fade = 0.01;
    double phase = 0.0;  // continuous, so pitch changes glide without clicks
    std::size_t next_event = 0;
    for (std::size_t f = 0; f < frames; ++f) {
        const double time = double(f) * dt;
        phase += 2 * kPi * at_time(trace, trace.pitch_hz, time) * dt;
        const double envelope = std::min({1.0, time / fade, (trace.seconds - time) / fade});
        double v = 0.3 * envelope * std::sin(phase);
        while (next_event < trace.events.size() && trace.events[next_event].time + 0.1 < time) ++next_event;
        for (std::size_t e = next_event; e < trace.events.size() && trace.events[e].time <= time; ++e)
            v += mark_sound(trace.events[e].mark, time - trace.events[e].time);
        // Equal-power panning: the loudness stays the same across the field.
        const double angle = (at_time(trace, trace.pan, time) + 1.0) * kPi / 4.0;
        out[2 * f] = static_cast<float>(std::clamp(v * std::cos(angle), -1.0, 1.0));
        out[2 * f + 1] = static_cast<float>(std::clamp(v * std::sin(angle), -1.0, 1.0));
    }
    return out;
}

}  // namespace splinelab::ui
