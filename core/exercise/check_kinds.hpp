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

// The curve kinds, on the point type: the plane's curve support lists the
// glm::dvec2 ones and space's the glm::dvec3 ones, so a curve page, which
// grades plane curves only, links none of the curves' 3D math. The compare
// support's family curves are plane curves.

// [SECTION] curve_point_checks.cpp
template <class P>
Result<CheckResult> point_at(const Json& c, const SceneParts& parts);
template <class P>
Result<CheckResult> passes_through(const Json& c, const SceneParts& parts);
template <class P>
Result<CheckResult> tangent(const Json& c, const SceneParts& parts);
template <class P>
Result<CheckResult> inside(const Json& c, const SceneParts& parts);
template <class P>
Result<CheckResult> on_circle(const Json& c, const SceneParts& parts);
template <class P>
Result<double> arc_length_of(const Json& c, const SceneParts& parts);
template <class P>
Result<Json> measure_point(const Json& c, const SceneParts& parts);
template <class P>
Result<Json> measure_tangent(const Json& c, const SceneParts& parts);

// [SECTION] continuity_checks.cpp
template <class P>
Result<CheckResult> continuity(const Json& c, const SceneParts& parts);
template <class P>
Result<Json> measure_joint_class(const Json& c, const SceneParts& parts);

// [SECTION] curve_shape_checks.cpp
template <class P>
Result<CheckResult> no_self_loop(const Json& c, const SceneParts& parts);
template <class P>
Result<double> segment_count_of(const Json& c, const SceneParts& parts);

// [SECTION] scene_counts.cpp: a curve demo's scene
template <class P>
Result<double> curve_degree_of(const Json& c, const SceneParts& parts);
template <class P>
Result<double> curve_point_count_of(const Json& c, const SceneParts& parts);
template <class P>
Result<double> knot_multiplicity_of(const Json& c, const SceneParts& parts);
template <class P>
Result<CheckResult> knots(const Json& c, const SceneParts& parts);
template <class P>
Result<Json> measure_active_points(const Json& c, const SceneParts& parts);

// Each curve kind's file instantiates it in the plane and in space.
#define SPLINELAB_CURVE_KIND(result, name)                                 \
    template result name<glm::dvec2>(const Json&, const SceneParts&); \
    template result name<glm::dvec3>(const Json&, const SceneParts&)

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
