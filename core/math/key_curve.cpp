#include "key_curve.hpp"

#include <algorithm>
#include <cmath>

namespace splinelab {
namespace {

// Catmull-Rom tangent at key i for uneven key times.
double key_tangent(const std::vector<CurveKey>& keys, std::size_t i) {
    const std::size_t last = keys.size() - 1;
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i == last ? last : i + 1;
    return (keys[b].value - keys[a].value) / (keys[b].time - keys[a].time);
}

}  // namespace

double evaluate_key_curve(const std::vector<CurveKey>& keys, double time) {
    if (keys.empty()) return 0.0;
    if (keys.size() == 1 || !(time > keys.front().time)) return keys.front().value;
    if (time >= keys.back().time) return keys.back().value;
    const auto after = std::upper_bound(keys.begin(), keys.end(), time,
                                        [](double t, const CurveKey& k) { return t < k.time; });
    const std::size_t i = static_cast<std::size_t>(after - keys.begin()) - 1;
    const CurveKey& k0 = keys[i];
    const CurveKey& k1 = keys[i + 1];
    const double h = k1.time - k0.time;
    const double s = (time - k0.time) / h;
    // Cubic Hermite basis on [0, 1].
    const double s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
    const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    return h00 * k0.value + h10 * h * key_tangent(keys, i) + h01 * k1.value + h11 * h * key_tangent(keys, i + 1);
}

std::vector<KeyedPose> with_pose_key(std::vector<KeyedPose> poses, KeyedPose key, std::size_t max_keys) {
    constexpr double kSameTime = 1e-6;
    const auto at = std::find_if(poses.begin(), poses.end(),
                                 [&](const KeyedPose& p) { return p.time >= key.time - kSameTime; });
    if (at != poses.end() && std::abs(at->time - key.time) <= kSameTime) at->values = std::move(key.values);
    else if (poses.size() < max_keys) poses.insert(at, std::move(key));
    return poses;
}

std::vector<CurveKey> pose_component(const std::vector<KeyedPose>& poses, std::size_t component) {
    std::vector<CurveKey> keys;
    keys.reserve(poses.size());
    for (const auto& p : poses) keys.push_back({p.time, component < p.values.size() ? p.values[component] : 0.0});
    return keys;
}

std::vector<double> evaluate_keyed_poses(const std::vector<KeyedPose>& poses, double time) {
    if (poses.empty()) return {};
    std::vector<double> out(poses.front().values.size());
    for (std::size_t c = 0; c < out.size(); ++c) out[c] = evaluate_key_curve(pose_component(poses, c), time);
    return out;
}

}  // namespace splinelab
