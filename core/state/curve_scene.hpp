// The curve families as one value type: what a curve demo's state document
// holds, read and validated field by field (docs/state-format.md). The same
// structs are the demos' editable state, the CLI's input and the URL's
// payload, so there is one format and one validator.
//
// Each family lives in scenes/<family>.{hpp,cpp}: its scene struct, its
// field list, parse_<family>, and the overloads write_fields, build_piecewise,
// closed_of and parameters_of. One table in curve_scene.cpp (kCurveFamilies)
// names the demo ids and drives parsing; the visitors below call the
// overloads, so a new family is one scene file, one table row and one
// variant alternative.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "json_fields.hpp"
#include "math/piecewise_curve.hpp"
#include "scene_document.hpp"
#include "scenes/bezier.hpp"
#include "scenes/bspline.hpp"
#include "scenes/cardinal.hpp"
#include "scenes/hermite.hpp"
#include "scenes/lagrange.hpp"
#include "scenes/natural_cubic.hpp"
#include "scenes/subdivision.hpp"

namespace splinelab::state {

// Fields every document may carry besides its demo's own: the envelope, and
// presentation the demo may use ("overlays": {"name": bool}).
inline const std::vector<std::string> kCommonFields = {"version", "demo", "overlays", "t"};

template <class P>
using CurveScene = std::variant<BezierScene<P>, LagrangeScene<P>, HermiteScene<P>, CardinalScene<P>,
                                NaturalCubicScene<P>, BSplineScene<P>, SubdivisionScene<P>>;

// Reads the fields of a curve demo (the ids of kCurveFamilies: "bezier",
// "lagrange", "hermite", "catmull-rom", "natural-cubic",
// "natural-cubic-closed", "bspline", "nurbs", "subdivision"). Unknown fields
// are errors; `extra_fields` lets a demo add its own (presentation) fields.
template <class P>
Result<CurveScene<P>> parse_curve_scene(const SceneDocument& doc, const std::vector<std::string>& extra_fields = {});

// The demo id and fields of a scene, without the envelope.
template <class P>
Json curve_scene_fields(const CurveScene<P>& scene);

// Builds the curve the scene describes, as the common piecewise view (a
// subdivision scene gives its refined polygon as a polyline).
template <class P>
Result<PiecewiseCurve<P>> build_curve(const CurveScene<P>& scene);

// The points a figure shows as the control polygon.
template <class P>
const std::vector<P>& scene_points(const CurveScene<P>& scene);
template <class P>
bool scene_closed(const CurveScene<P>& scene);

// The parameters the scene resolves to (knots, node parameters, spline
// parameters), for "splinelab info".
template <class P>
Result<std::vector<double>> scene_parameters(const CurveScene<P>& scene);

bool is_curve_demo(const std::string& demo);

// The fields a demo's UI adds to its curve scene besides the geometry (the
// lagrange demo's "runge" switch), for parse_curve_scene's extra_fields.
// Readers that want only the curve (the CLI) accept and ignore them.
const std::vector<std::string>& presentation_fields(const std::string& demo);

}  // namespace splinelab::state
