#include "animation_timing.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

#include "math/cardinal.hpp"
#include "math/natural_cubic.hpp"

namespace splinelab::ui::anim {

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
    if (keys.size() < 2) return make_error("need at least 2 keys, got " + std::to_string(keys.size()));
    switch (interpolation) {
        case Interpolation::Linear: return piecewise_polyline(keys, false);
        case Interpolation::CatmullRom: {
            auto s = catmull_rom_spline(keys, alpha_uniform, EndMode::Reflect);
            if (!s) return make_error(s.error());
            return piecewise_from(s.value());
        }
        case Interpolation::Natural: {
            auto s = natural_cubic_spline(keys, Parameterization::Uniform);
            if (!s) return make_error(s.error());
            return piecewise_from(s.value());
        }
    }
    return make_error("unknown interpolation");
}

Result<KeyframeMotion> KeyframeMotion::build(const std::vector<glm::dvec2>& keys, Interpolation interpolation,
                                             Timing timing, double duration) {
    if (!(duration > 0.0) || !std::isfinite(duration)) return make_error("the duration must be positive");
    auto path = keyframe_path(keys, interpolation);
    if (!path) return make_error(path.error());
    KeyframeMotion motion(std::move(path).value(), duration);
    std::vector<double> knots(motion.segments() + 1);
    for (std::size_t i = 0; i < knots.size(); ++i) knots[i] = double(i);
    auto table = ArcLengthTable::build(PathCurve{&motion.path_}, knots, motion.subdivisions_, 1e-10);
    if (!table) return make_error(table.error());
    motion.length_ = table->total_length();
    motion.table_ = std::move(table).value();
    motion.timing_ = motion.length_ > 0.0 ? timing : Timing::Uniform;
    return motion;
}

double KeyframeMotion::parameter_at(double time) const {
    const double x = std::clamp(time / duration_, 0.0, 1.0);  // NaN stays NaN and maps to u = 0 below
    const PathCurve curve{&path_};
    switch (timing_) {
        case Timing::Uniform: return std::isnan(x) ? 0.0 : x * double(segments());
        case Timing::ArcLength: return table_->parameter_at(curve, length_ * x);
        case Timing::Ease: return table_->parameter_at(curve, length_ * ease_in_out(x));
    }
    return 0.0;
}

double KeyframeMotion::key_time(std::size_t i) const {
    i = std::min(i, segments());
    const double fraction = timing_ == Timing::Uniform
                                ? double(i) / double(segments())
                                : table_->cumulative_lengths()[i * std::size_t(subdivisions_)] / length_;
    return duration_ * (timing_ == Timing::Ease ? inverse_ease_in_out(fraction) : fraction);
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
    const double h = table.step;
    std::vector<glm::dvec2> positions(std::size_t(count) + 1);
    std::vector<double> us(positions.size());
    for (std::size_t k = 0; k < positions.size(); ++k) {
        us[k] = motion.parameter_at(T * double(k) / count);
        positions[k] = motion.path().position(us[k]);
    }
    // The same stencils as sample_at: centred, moved inside at the ends.
    table.samples.resize(positions.size());
    double smooth_max = 0.0;
    const double last_key = double(motion.segments());
    for (std::size_t k = 0; k < positions.size(); ++k) {
        const std::size_t c = std::clamp<std::size_t>(k, 1, positions.size() - 2);
        MotionSample& s = table.samples[k];
        s.time = T * double(k) / count;
        s.u = us[k];
        s.position = positions[k];
        s.velocity = (positions[c + 1] - positions[c - 1]) / (2.0 * h);
        s.acceleration = (positions[c + 1] - 2.0 * positions[c] + positions[c - 1]) / (h * h);
        table.max_speed = std::max(table.max_speed, glm::length(s.velocity));
        // Does an interior key lie inside this stencil?
        const double lo = std::ceil(us[c - 1]), hi = std::floor(us[c + 1]);
        const bool straddles_key = std::max(lo, 1.0) <= std::min(hi, last_key - 1.0);
        if (!straddles_key) smooth_max = std::max(smooth_max, glm::length(s.acceleration));
    }
    table.acceleration_scale = std::max(smooth_max, table.max_speed / T);
    if (!(table.acceleration_scale > 0.0)) table.acceleration_scale = 1.0;
    for (const auto& s : table.samples)
        table.acceleration_spikes =
            table.acceleration_spikes || glm::length(s.acceleration) > 1.5 * table.acceleration_scale;
    return table;
}

}  // namespace splinelab::ui::anim
