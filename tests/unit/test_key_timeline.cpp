// The keyframe timeline's rules as values (core/state/scenes/key_timeline):
// the range a key's time may take, a step stopped at the neighbours, a new
// key's time, a deleted key's, a rescale, and the fall back to uniform
// timing. Expectations are closed forms: midpoints, fractions, the gap.
#include <doctest/doctest.h>

#include <optional>
#include <vector>

#include "state/limits.hpp"
#include "state/scenes/key_timeline.hpp"

using namespace splinelab;
using namespace splinelab::state;

namespace {
constexpr double gap = limits::kMinKeyTimeGap;
}  // namespace

TEST_CASE("key timeline: a key's range stops kMinKeyTimeGap short of its neighbours, 0 and the duration at the ends") {
    const std::vector<double> t = {0.0, 1.0, 2.0, 3.5};
    const KeyTimeRange inner = key_time_range(t, 1, 4.0);
    CHECK(inner.min == doctest::Approx(0.0 + gap));
    CHECK(inner.max == doctest::Approx(2.0 - gap));
    CHECK(key_time_range(t, 0, 4.0).min == 0.0);
    CHECK(key_time_range(t, 0, 4.0).max == doctest::Approx(1.0 - gap));
    CHECK(key_time_range(t, 3, 4.0).min == doctest::Approx(2.0 + gap));
    CHECK(key_time_range(t, 3, 4.0).max == 4.0);
    // An index past the keys: the whole duration.
    CHECK(key_time_range(t, 9, 4.0).min == 0.0);
    CHECK(key_time_range(t, 9, 4.0).max == 4.0);
}

TEST_CASE("key timeline: a step moves a key's time and stops at its range") {
    const std::vector<double> t = {0.0, 1.0, 2.0};
    CHECK(stepped_key_time(t, 1, 3.0, 0.25) == doctest::Approx(1.25));
    CHECK(stepped_key_time(t, 1, 3.0, -0.25) == doctest::Approx(0.75));
    CHECK(stepped_key_time(t, 1, 3.0, 5.0) == doctest::Approx(2.0 - gap));
    CHECK(stepped_key_time(t, 1, 3.0, -5.0) == doctest::Approx(0.0 + gap));
    CHECK(stepped_key_time(t, 2, 3.0, 5.0) == 3.0);
    CHECK(stepped_key_time(t, 0, 3.0, -1.0) == 0.0);
}

TEST_CASE("key timeline: a new key gets the time halfway between its neighbours") {
    CHECK(with_key_added({0.0, 1.0, 2.0}, 2, 4.0) == std::vector<double>{0.0, 1.0, 1.5, 2.0});
    // After the last key: halfway to the end; before the first: halfway from 0.
    CHECK(with_key_added({0.0, 1.0, 2.0}, 3, 4.0) == std::vector<double>{0.0, 1.0, 2.0, 3.0});
    CHECK(with_key_added({1.0, 2.0}, 0, 4.0) == std::vector<double>{0.5, 1.0, 2.0});
}

TEST_CASE("key timeline: a deleted key's time goes, the others stay") {
    CHECK(with_key_removed({0.0, 1.0, 2.0}, 1) == std::vector<double>{0.0, 2.0});
    CHECK(with_key_removed({0.0, 1.0, 2.0}, 7) == std::vector<double>{0.0, 1.0, 2.0});
}

TEST_CASE("key timeline: a new duration rescales every time by new / old") {
    CHECK(rescaled_key_times({0.0, 1.0, 3.0, 4.0}, 4.0, 2.0) == std::vector<double>{0.0, 0.5, 1.5, 2.0});
    const std::vector<double> longer = rescaled_key_times({0.0, 1.0, 3.0}, 3.0, 6.0);
    CHECK(longer == std::vector<double>{0.0, 2.0, 6.0});
}

TEST_CASE("key timeline: times that keep the gaps are taken, else the keys are timed uniformly again") {
    AnimationScene s;
    s.keys = {{0, 0}, {1, 0}, {2, 0}};
    s.timing = anim::Timing::KeyTimes;
    s.duration = 3.0;
    s.key_times = {0.0, 1.0, 3.0};
    CHECK(time_keys_or_uniform(s, {0.0, 2.0, 3.0}));
    CHECK(s.timing == anim::Timing::KeyTimes);
    CHECK(s.key_times == std::vector<double>{0.0, 2.0, 3.0});
    // Two keys closer in time than kMinKeyTimeGap: uniform timing, no times kept.
    CHECK_FALSE(time_keys_or_uniform(s, {0.0, 2.0, 2.0 + gap / 2}));
    CHECK(s.timing == anim::Timing::Uniform);
    CHECK(s.key_times.empty());
    // One time too few for the keys: refused the same way.
    s.timing = anim::Timing::KeyTimes;
    CHECK_FALSE(time_keys_or_uniform(s, {0.0, 1.0}));
    CHECK(s.timing == anim::Timing::Uniform);
}

TEST_CASE("key timeline: the next and previous key are the nearest after and before now") {
    const std::vector<double> t = {0.0, 1.0, 2.0};
    CHECK(next_key(t, 1.0, +1) == std::optional<std::size_t>(2));
    CHECK(next_key(t, 1.0, -1) == std::optional<std::size_t>(0));
    CHECK(next_key(t, 0.5, +1) == std::optional<std::size_t>(1));
    CHECK_FALSE(next_key(t, 2.0, +1).has_value());
    CHECK_FALSE(next_key(t, 0.0, -1).has_value());
}

TEST_CASE("key timeline: switching to key times starts from the times in use, if they fit") {
    AnimationScene s;
    s.keys = {{0, 0}, {1, 0}, {2, 0}};
    s.duration = 4.0;
    switch_timing(s, anim::Timing::KeyTimes, {0.0, 0.0, 4.0});  // two keys at once: refused, nothing changes
    CHECK(s.timing == anim::Timing::Uniform);
    CHECK(s.key_times.empty());
    switch_timing(s, anim::Timing::KeyTimes, {0.0, 2.0, 4.0});
    CHECK(s.timing == anim::Timing::KeyTimes);
    CHECK(s.key_times == std::vector<double>{0.0, 2.0, 4.0});
    // Already keyed: the scene's own times stay.
    switch_timing(s, anim::Timing::KeyTimes, {0.0, 1.0, 4.0});
    CHECK(s.key_times == std::vector<double>{0.0, 2.0, 4.0});
    switch_timing(s, anim::Timing::Ease, {});
    CHECK(s.timing == anim::Timing::Ease);
    CHECK(s.key_times.empty());
}

namespace {
AnimationDoc keyed_doc() {
    AnimationDoc d;
    d.scene.keys = {{0, 0}, {1, 0}, {2, 0}};
    d.scene.timing = anim::Timing::KeyTimes;
    d.scene.duration = 4.0;
    d.scene.key_times = {0.0, 1.0, 4.0};
    d.time = 1.0;
    return d;
}
}  // namespace

TEST_CASE("key timeline: inserting and erasing a key keeps one time per key") {
    AnimationDoc d = keyed_doc();
    d.scene.keys.insert(d.scene.keys.begin() + 1, {0.5, 0});
    CHECK(key_inserted(d.scene, 1));
    CHECK(d.scene.key_times == std::vector<double>{0.0, 0.5, 1.0, 4.0});
    d.scene.keys.erase(d.scene.keys.begin() + 2);
    key_erased(d.scene, 2);
    CHECK(d.scene.key_times == std::vector<double>{0.0, 0.5, 4.0});
    // No room: a key between times 0 and 0.01 would be 0.005 from both.
    d.scene.key_times = {0.0, gap, 4.0};
    d.scene.keys.insert(d.scene.keys.begin() + 1, {0.25, 0});
    CHECK_FALSE(key_inserted(d.scene, 1));
    CHECK(d.scene.timing == anim::Timing::Uniform);
    CHECK(d.scene.key_times.empty());
}

TEST_CASE("key timeline: a new duration keeps the time's and the key times' fractions") {
    AnimationDoc d = keyed_doc();
    CHECK(change_duration(d, 2.0));
    CHECK(d.time == doctest::Approx(0.5));
    CHECK(d.scene.key_times == std::vector<double>{0.0, 0.5, 2.0});
    // Clamped to the format's bounds.
    CHECK(change_duration(d, 1e6));
    CHECK(d.scene.duration == limits::kMaxDuration);
    // Times 0.0 and 0.011 of 60 s squeezed into 0.5 s come closer than the gap: uniform timing.
    d.scene.key_times = {0.0, 0.011, 60.0};
    CHECK_FALSE(change_duration(d, 0.5));
    CHECK(d.scene.timing == anim::Timing::Uniform);
}

TEST_CASE("key timeline: a moved key is checked against its neighbours' times") {
    const AnimationScene s = keyed_doc().scene;
    CHECK(check_moved_key({0.0, 1.0, 4.0}, 1, 2.0, s).ok());
    CHECK_FALSE(check_moved_key({0.0, 1.0, 4.0}, 1, 4.0, s).ok());
    CHECK(check_moved_key({0.0, 1.0, 4.0}, 1, 4.0, s).failure().field == "key_times");
    CHECK_FALSE(check_moved_key({0.0, 1.0, 4.0}, 1, -0.5, s).ok());
}
