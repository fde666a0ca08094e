// The "skinning" scene (docs/state-format.md): an arm of 2 or 3 bones lying
// along +x at rest, a strip mesh over it, the weight falloff at the joints,
// the blending method, and the bone angles keyed over time.
#pragma once

#include <vector>

#include "animation_fields.hpp"
#include "math/skinning.hpp"

namespace splinelab::state {

struct SkinningScene {
    std::vector<double> lengths{3.0, 3.0};
    double width = 0.5;    // half-width of the strip
    int rows = 41;         // vertex rows along the strip
    double falloff = 0.3;  // blend half-width at a joint, as a fraction of the shorter bone
    SkinningMethod method = SkinningMethod::LinearBlend;
    std::vector<KeyedPose> keys;  // bone angles in degrees, relative to the previous bone
};

using SkinningDoc = AnimatedDoc<SkinningScene>;

// The strip the scene skins: its rest mesh over the whole arm, each vertex's
// bone weights (the falloff is a fraction of the shorter bone) and the rest
// area, which linear blending loses at a bent joint.
struct SkinnedStrip {
    StripMesh strip;
    std::vector<std::vector<double>> weights;
    double rest_area = 0.0;
};
SkinnedStrip skinned_strip(const SkinningScene& scene);
// The skinned strip's area over its rest area, in the pose keyed at `time`.
double area_share_at(const SkinningScene& scene, const SkinnedStrip& strip, double time);

Result<SkinningDoc> read_skinning(const Json& fields);
Json write_skinning(const SkinningDoc& doc);

}  // namespace splinelab::state
