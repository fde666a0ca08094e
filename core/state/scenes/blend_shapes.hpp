// The "blend-shapes" scene (docs/state-format.md): a neutral shape as a
// point list drawn as strokes, and 1 to 4 targets with the same number of
// points, each with its weight keyed over time.
#pragma once

#include <string>
#include <tuple>
#include <vector>

#include <glm/glm.hpp>

#include "animation_fields.hpp"

namespace splinelab::state {

// Points start .. start + count - 1 drawn as one polyline (closed: a loop).
struct ShapeStroke {
    std::size_t start = 0, count = 0;
    bool closed = false;
};

struct BlendTarget {
    std::string name;
    std::vector<glm::dvec2> points;
    std::vector<CurveKey> keys;  // the weight over time
};

struct BlendShapesScene {
    std::vector<glm::dvec2> neutral;
    std::vector<ShapeStroke> strokes;
    std::vector<BlendTarget> targets;
};

using BlendShapesDoc = AnimatedDoc<BlendShapesScene>;

Result<BlendShapesDoc> read_blend_shapes(const Json& fields);
Json write_blend_shapes(const BlendShapesDoc& doc);

}  // namespace splinelab::state
