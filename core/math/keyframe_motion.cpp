#include "keyframe_motion.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

#include "i18n/translate.hpp"
#include "math/cardinal.hpp"
#include "math/natural_cubic.hpp"

namespace splinelab::anim {

double ease_in_out(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return 0.5 * (1.0 - std::cos(glm::pi<double>() * x));
}

double inverse_ease_in_out(double y) {
    y = std::clamp(y, 0.0, 1.0);
    return std::acos(1.0 - 2.0 * y) / glm::pi<double>();
}

struct KeyframeMotion::PathCurve {
    const PiecewiseCurve<glm::dvec2>* path;
    glm::dvec2 position(double u) const { return path->position(u); }
    glm::dvec2 derivative(double u) const { return path->evaluate(u).first; }
    double domain_start() const { return path->begin(); }
    double domain_end() const { return path->end(); }
};

Result<PiecewiseCurve<glm::dvec2>> keyframe_path(const std::vector<glm::dvec2>& keys, Interpolation interpolation) {
    if (keys.size() < 2)
        return make_error(ErrorCode::invalid, {}, N_("need at least {count} keys, got {got}"),
                          {{"count", "2"}, {"got", std::to_string(keys.size())}});
    switch (interpolation) {
        case Interpolation::Linear: return piecewise_polyline(keys, false);
        case Interpolation::CatmullRom: {
            auto s = catmull_rom_spline(keys, alpha_uniform, EndMode::Reflect);
            if (!s) return s.failure();
            return piecewise_from(s.value());
        }
        case Interpolation::Natural: {
            auto s = natural_cubic_spline(keys, Parameterization::Uniform);
            if (!s) return s.failure();
            return piecewise_from(s.value());
        }
    }
    return make_error(ErrorCode::invalid, N_("unknown interpolation"));
}

Result<KeyframeMotion> KeyframeMotion::build(const std::vector<glm::dvec2>& keys, Interpolation interpolation,
                                             Timing timing, double duration, std::vector<double> key_times) {
    if (!(duration > 0.0) || !std::isfinite(duration)) return make_error(ErrorCode::invalid, N_("the duration must be positive"));
    if (timing == Timing::KeyTimes) {
        if (key_times.size() != keys.size()) return make_error(ErrorCode::invalid, N_("key times need one time per key"));
        for (std::size_t i = 0; i < key_times.size(); ++i)
            if (!(key_times[i] >= 0.0 && key_times[i] <= duration) || (i > 0 && !(key_times[i] > key_times[i - 1])))
                return make_error(ErrorCode::invalid, N_("key times must increase strictly within the duration"));
    }
    auto path = keyframe_path(keys, interpolation);
    if (!path) return path.failure();
    KeyframeMotion motion(std::move(path).value(), duration);
    if (timing == Timing::KeyTimes) motion.key_times_ = std::move(key_times);
    std::vector<double> knots(motion.segments() + 1);
    for (std::size_t i = 0; i < knots.size(); ++i) knots[i] = double(i);
    auto table = ArcLengthTable::build(PathCurve{&motion.path_}, knots, motion.subdivisions_, 1e-10);
    if (!table) return table.failure();
    motion.length_ = table->total_length();
    motion.table_ = std::move(table).value();
    // Key times say when, whatever the path's length.
    motion.timing_ = motion.length_ > 0.0 || timing == Timing::KeyTimes ? timing : Timing::Uniform;
    return motion;
}

double KeyframeMotion::parameter_at(double time) const {
    const double x = std::clamp(time / duration_, 0.0, 1.0);  // NaN stays NaN and maps to u = 0 below
    const PathCurve curve{&path_};
    switch (timing_) {
        case Timing::Uniform: return std::isnan(x) ? 0.0 : x * double(segments());
        case Timing::ArcLength: return table_->parameter_at(curve, length_ * x);
        case Timing::Ease: return table_->parameter_at(curve, length_ * ease_in_out(x));
        case Timing::KeyTimes: {
            const std::vector<double>& t = key_times_;
            if (!(time > t.front())) return 0.0;  // NaN too
            const std::size_t i = keyed_segment(time);
            if (i == segments()) return double(segments());
            return double(i) + std::clamp((time - t[i]) / (t[i + 1] - t[i]), 0.0, 1.0);
        }
    }
    return 0.0;
}

std::size_t KeyframeMotion::keyed_segment(double time) const {
    const std::vector<double>& t = key_times_;
    if (!(time >= t.front() && time <= t.back())) return segments();
    const auto after = std::upper_bound(t.begin(), t.end(), time);
    return std::min(std::size_t(after - t.begin()), segments()) - 1;
}

double KeyframeMotion::key_time(std::size_t i) const {
    i = std::min(i, segments());
    if (timing_ == Timing::KeyTimes) return key_times_[i];
    const double fraction = timing_ == Timing::Uniform
                                ? double(i) / double(segments())
                                : table_->cumulative_lengths()[i * std::size_t(subdivisions_)] / length_;
    return duration_ * (timing_ == Timing::Ease ? inverse_ease_in_out(fraction) : fraction);
}

// Timing maps time to distance σ(t) along the path and then u = s⁻¹(σ), so
// s(u(t)) = σ(t) with s' = |p'|. Differentiating twice:
//   |p'| u̇ = σ̇,   (p'·p''/|p'|) u̇² + |p'| ü = σ̈,
// with σ = L t/T (arc length: σ̇ = L/T, σ̈ = 0) or σ = L e(t/T) (ease:
// σ̇ = L e'/T, σ̈ = L e''/T², e' = (π/2) sin πx, e'' = (π²/2) cos πx). Uniform
// timing is u = n t/T: u̇ = n/T, ü = 0; key times give segment i the rate
// u̇ = 1/(tᵢ₊₁ − tᵢ), ü = 0 (and rest outside [t₀, tₙ]). Where p' = 0 (a
// standstill of the path, which arc-length timing passes in no time) u̇ is
// unbounded: the sample reports the particle at rest instead.
MotionSample KeyframeMotion::chain_rule(double time, double u, const JointSide<glm::dvec2>& d,
                                        std::size_t segment) const {
    const double x = std::clamp(time / duration_, 0.0, 1.0), T = duration_;
    double du = double(segments()) / T, ddu = 0.0;
    if (timing_ == Timing::KeyTimes) {
        du = segment < segments() ? 1.0 / (key_times_[segment + 1] - key_times_[segment]) : 0.0;
    } else if (timing_ != Timing::Uniform) {
        const double pi = glm::pi<double>();
        const bool ease = timing_ == Timing::Ease;
        const double ds = ease ? length_ * 0.5 * pi * std::sin(pi * x) / T : length_ / T;
        const double dds = ease ? length_ * 0.5 * pi * pi * std::cos(pi * x) / (T * T) : 0.0;
        const double speed = glm::length(d.first);
        du = speed > 1e-12 ? ds / speed : 0.0;
        ddu = speed > 1e-12 ? (dds - glm::dot(d.first, d.second) / speed * du * du) / speed : 0.0;
    }
    MotionSample s;
    s.time = time;
    s.u = u;
    s.position = d.position;
    s.velocity = d.first * du;
    s.acceleration = d.second * (du * du) + d.first * ddu;
    return s;
}

MotionSample KeyframeMotion::exact_at(double time) const {
    const double u = parameter_at(time);
    const std::size_t segment = timing_ == Timing::KeyTimes ? keyed_segment(time) : 0;
    return chain_rule(time, u, path_.evaluate(u), segment);
}

MotionSample KeyframeMotion::at_key(std::size_t i, bool after) const {
    const std::size_t segment = after ? i : i - 1;
    const CurvePiece<glm::dvec2>& piece = path_.piece(segment);
    const double u = after ? piece.begin : piece.end;
    return chain_rule(key_time(i), u, piece.evaluate(u), segment);
}

MotionSample KeyframeMotion::sample_at(double time, double h) const {
    const double c = std::clamp(time, h, duration_ - h);
    const glm::dvec2 before = position(c - h), here = position(c), after = position(c + h);
    MotionSample s;
    s.time = time;
    s.u = parameter_at(time);
    s.position = path_.position(s.u);
    s.velocity = (after - before) / (2.0 * h);
    s.acceleration = (after - 2.0 * here + before) / (h * h);
    return s;
}

MotionTable tabulate_motion(const KeyframeMotion& motion, int count) {
    MotionTable table;
    count = std::max(count, 2);
    const double T = motion.duration();
    table.step = T / count;
    table.samples.resize(std::size_t(count) + 1);
    double largest_acceleration = 0.0;
    for (std::size_t k = 0; k < table.samples.size(); ++k) {
        MotionSample& s = table.samples[k];
        s = motion.exact_at(T * double(k) / count);
        table.max_speed = std::max(table.max_speed, glm::length(s.velocity));
        largest_acceleration = std::max(largest_acceleration, glm::length(s.acceleration));
    }
    table.acceleration_scale = std::max(largest_acceleration, table.max_speed / T);
    if (!(table.acceleration_scale > 0.0)) table.acceleration_scale = 1.0;
    // A jump far above rounding: Catmull-Rom and natural paths are C1 by
    // construction, a polyline's corner changes v by a sizeable fraction.
    for (std::size_t i = 1; i < motion.segments(); ++i) {
        const glm::dvec2 jump = motion.at_key(i, true).velocity - motion.at_key(i, false).velocity;
        table.velocity_jumps = table.velocity_jumps || glm::length(jump) > 1e-6 * std::max(table.max_speed, 1e-300);
    }
    return table;
}

}  // namespace splinelab::anim
