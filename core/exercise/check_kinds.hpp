// Every check and measure of the vocabulary (private to core/exercise):
// the scene supports list these by kind (scene_support_table.hpp) and
// checks.cpp dispatches to them. Each reads its own fields from `c` (errors
// name them) and measures the scene in `parts`.
#pragma once

#include "check_fields.hpp"
#include "scene_parts.hpp"

namespace splinelab::exercise::checks {

using Check = Result<CheckResult> (*)(const Json& c, const SceneParts& parts);
using Quantity = Result<double> (*)(const Json& c, const SceneParts& parts);
using Measure = Result<Json> (*)(const Json& c, const SceneParts& parts);

// [SECTION] curve_point_checks.cpp
Result<CheckResult> point_at(const Json& c, const SceneParts& parts);
Result<CheckResult> passes_through(const Json& c, const SceneParts& parts);
Result<CheckResult> tangent(const Json& c, const SceneParts& parts);
Result<CheckResult> inside(const Json& c, const SceneParts& parts);
Result<CheckResult> on_circle(const Json& c, const SceneParts& parts);
Result<double> arc_length_of(const Json& c, const SceneParts& parts);
Result<Json> measure_point(const Json& c, const SceneParts& parts);
Result<Json> measure_tangent(const Json& c, const SceneParts& parts);

// [SECTION] continuity_checks.cpp
Result<CheckResult> continuity(const Json& c, const SceneParts& parts);
Result<Json> measure_joint_class(const Json& c, const SceneParts& parts);

// [SECTION] curve_shape_checks.cpp
Result<CheckResult> no_self_loop(const Json& c, const SceneParts& parts);
Result<double> segment_count_of(const Json& c, const SceneParts& parts);

// [SECTION] scene_counts.cpp: a curve demo's scene
Result<double> curve_degree_of(const Json& c, const SceneParts& parts);
Result<double> curve_point_count_of(const Json& c, const SceneParts& parts);
Result<double> knot_multiplicity_of(const Json& c, const SceneParts& parts);
Result<CheckResult> knots(const Json& c, const SceneParts& parts);
Result<Json> measure_active_points(const Json& c, const SceneParts& parts);

// [SECTION] field_value.cpp: any scene
Result<double> field_value_of(const Json& c, const SceneParts& parts);

// [SECTION] animation_checks.cpp
Result<CheckResult> speed_variation(const Json& c, const SceneParts& parts);
Result<CheckResult> camera_up(const Json& c, const SceneParts& parts);
Result<CheckResult> ik_reached(const Json& c, const SceneParts& parts);
Result<CheckResult> area_kept(const Json& c, const SceneParts& parts);
Result<double> blend_weight_of(const Json& c, const SceneParts& parts);

// [SECTION] surface_checks.cpp
Result<CheckResult> surface_point(const Json& c, const SceneParts& parts);
Result<CheckResult> surface_normal(const Json& c, const SceneParts& parts);
Result<double> walk_error_of(const Json& c, const SceneParts& parts);

}  // namespace splinelab::exercise::checks
