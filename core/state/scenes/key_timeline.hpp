// The keyframe timeline as values: what an edit does to the keys' own times
// ("timing": "key-times"), kept apart from the UI so each rule reads alone
// and is tested alone. The times stay as check_key_times wants them:
// increasing within [0, duration], kMinKeyTimeGap apart.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "state/scenes/animation.hpp"

namespace splinelab::state {

struct KeyTimeRange {
    double min = 0.0;
    double max = 0.0;
};

// The times key k may take without passing a neighbour: kMinKeyTimeGap after
// the previous key's time and before the next one's, 0 and `duration` at the
// ends (the whole duration for a k that names no key).
KeyTimeRange key_time_range(const std::vector<double>& times, std::size_t k, double duration);
// Key k's time moved by `step`, stopped at the ends of its range.
double stepped_key_time(const std::vector<double>& times, std::size_t k, double duration, double step);
// The times with a key inserted at index k: halfway between its neighbours'
// times (before the first: from 0; after the last: to the end).
std::vector<double> with_key_added(std::vector<double> times, std::size_t k, double duration);
// The times without key k's.
std::vector<double> with_key_removed(std::vector<double> times, std::size_t k);
// Every time keeps its fraction of the duration, none past the new end.
std::vector<double> rescaled_key_times(std::vector<double> times, double old_duration, double new_duration);

// The key passed first after `now` (direction +1) or last before it (-1),
// if any: the timeline's next and previous key.
std::optional<std::size_t> next_key(const std::vector<double>& times, double now, int direction);

// A new timing for the scene. Switching to key times starts from
// `times_in_use` (when the particle passes each key now), and does nothing
// when those break check_key_times; any other timing drops the key times.
void switch_timing(AnimationScene& scene, anim::Timing timing, std::vector<double> times_in_use);
// Gives the scene's keys `times` as their own and returns true; when those
// times break check_key_times (no room left between two keys), the scene is
// timed uniformly again instead and the result is false, for the UI to say so.
bool time_keys_or_uniform(AnimationScene& scene, std::vector<double> times);

// [SECTION] scene edits that keep the key times in step (other timings
// are left alone). A false result means the times no longer fit: the scene
// fell back to uniform timing, and the UI says so.

// Key k was inserted into scene.keys: its time is halfway between its neighbours'.
bool key_inserted(AnimationScene& scene, std::size_t k);
// Key k was erased from scene.keys.
void key_erased(AnimationScene& scene, std::size_t k);
// A new duration within the format's bounds; the time keeps its fraction of
// it, and so do the key times.
bool change_duration(AnimationDoc& doc, double duration);
// Whether key k may pass at `time`, the other keys keeping `times_in_use`.
Result<void> check_moved_key(std::vector<double> times_in_use, std::size_t k, double time, const AnimationScene& scene);

}  // namespace splinelab::state
