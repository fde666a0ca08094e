#include "key_timeline.hpp"

#include <algorithm>
#include <iterator>
#include <utility>

#include "state/limits.hpp"

namespace splinelab::state {

KeyTimeRange key_time_range(const std::vector<double>& times, std::size_t k, double duration) {
    if (k >= times.size()) return {0.0, duration};
    const double gap = limits::kMinKeyTimeGap;
    return {k > 0 ? times[k - 1] + gap : 0.0, k + 1 < times.size() ? times[k + 1] - gap : duration};
}

double stepped_key_time(const std::vector<double>& times, std::size_t k, double duration, double step) {
    const KeyTimeRange r = key_time_range(times, k, duration);
    return std::clamp(times.at(k) + step, r.min, r.max);
}

std::vector<double> with_key_added(std::vector<double> times, std::size_t k, double duration) {
    k = std::min(k, times.size());
    const double before = k > 0 ? times[k - 1] : 0.0;
    const double after = k < times.size() ? times[k] : duration;
    times.insert(std::next(times.begin(), static_cast<std::ptrdiff_t>(k)), 0.5 * (before + after));
    return times;
}

std::vector<double> with_key_removed(std::vector<double> times, std::size_t k) {
    if (k < times.size()) times.erase(std::next(times.begin(), static_cast<std::ptrdiff_t>(k)));
    return times;
}

std::vector<double> rescaled_key_times(std::vector<double> times, double old_duration, double new_duration) {
    for (double& t : times) t = std::min(t / old_duration * new_duration, new_duration);
    return times;
}

std::optional<std::size_t> next_key(const std::vector<double>& times, double now, int direction) {
    const auto n = static_cast<std::ptrdiff_t>(times.size());
    for (std::ptrdiff_t k = direction > 0 ? 0 : n - 1; k >= 0 && k < n; k += direction)
        if (direction * (times[std::size_t(k)] - now) > 1e-9) return std::size_t(k);
    return std::nullopt;
}

void switch_timing(AnimationScene& scene, anim::Timing timing, std::vector<double> times_in_use) {
    using anim::Timing;
    if (timing != Timing::KeyTimes) {
        scene.key_times.clear();
    } else if (scene.timing != Timing::KeyTimes) {
        if (!check_key_times(times_in_use, scene.keys.size(), scene.duration)) return;
        scene.key_times = std::move(times_in_use);
    }
    scene.timing = timing;
}

bool time_keys_or_uniform(AnimationScene& scene, std::vector<double> times) {
    if (check_key_times(times, scene.keys.size(), scene.duration)) {
        scene.key_times = std::move(times);
        return true;
    }
    switch_timing(scene, anim::Timing::Uniform, {});
    return false;
}

bool key_inserted(AnimationScene& scene, std::size_t k) {
    if (scene.timing != anim::Timing::KeyTimes) return true;
    return time_keys_or_uniform(scene, with_key_added(scene.key_times, k, scene.duration));
}

void key_erased(AnimationScene& scene, std::size_t k) {
    if (scene.timing == anim::Timing::KeyTimes) scene.key_times = with_key_removed(std::move(scene.key_times), k);
}

bool change_duration(AnimationDoc& doc, double duration) {
    AnimationScene& s = doc.scene;
    const double old = s.duration, fraction = doc.time / old;
    s.duration = std::clamp(duration, limits::kMinDuration, limits::kMaxDuration);
    doc.time = fraction * s.duration;
    if (s.timing != anim::Timing::KeyTimes) return true;
    return time_keys_or_uniform(s, rescaled_key_times(s.key_times, old, s.duration));
}

Result<void> check_moved_key(std::vector<double> times_in_use, std::size_t k, double time, const AnimationScene& scene) {
    if (k < times_in_use.size()) times_in_use[k] = time;
    return check_key_times(times_in_use, scene.keys.size(), scene.duration);
}

}  // namespace splinelab::state
