// The scene of each demo as a value type: what a state document holds, read
// and validated field by field (docs/state-format.md). The same structs are
// the demos' editable state, the CLI's input and the URL's payload, so there
// is one format and one validator.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "json_fields.hpp"
#include "math/bezier_spline.hpp"
#include "math/cardinal.hpp"
#include "math/lagrange.hpp"
#include "math/natural_cubic.hpp"
#include "math/piecewise_curve.hpp"
#include "math/subdivision.hpp"
#include "scene_document.hpp"

namespace splinelab::state {

// Fields every document may carry besides its demo's own: the envelope, and
// presentation the demo may use ("overlays": {"name": bool}).
inline const std::vector<std::string> kCommonFields = {"version", "demo", "overlays", "t"};

template <class P>
struct BezierScene {
    std::vector<P> points;       // curve: the control points; spline: a0 h0+ h1- a1 h1+ ... (3k+1 points)
    bool spline = false;         // a piecewise cubic Bezier spline instead of one curve
    std::vector<JointType> joints;  // spline: one per anchor
    bool closed = false;         // spline only: 3k points, the last segment returns to a0
};

template <class P>
struct LagrangeScene {
    std::vector<P> points;
    NodeSpacing nodes = NodeSpacing::Equispaced;
    std::vector<double> params;  // explicit parameters; when set, "nodes" is not used
};

template <class P>
struct HermiteScene {
    std::vector<P> points;
    std::vector<P> tangents;     // one per point, w.r.t. the curve parameter
    std::vector<double> params;  // optional; default 0, 1, ..., n-1
};

template <class P>
struct CardinalScene {
    std::vector<P> points;
    CardinalOptions options;
};

template <class P>
struct NaturalCubicScene {
    std::vector<P> points;
    SplineEnds<P> ends;
    Parameterization parameterization = Parameterization::Uniform;
    std::vector<double> params;  // optional explicit parameters (+1 for the seam when closed)
};

enum class KnotMode { Uniform, OpenUniform, Custom };

template <class P>
struct BSplineScene {
    std::vector<P> points;
    int degree = 3;
    KnotMode knot_mode = KnotMode::OpenUniform;
    std::vector<double> knots;    // Custom only
    bool closed = false;          // periodic; knots are then uniform
    std::vector<double> weights;  // NURBS only (one per point, > 0)
    bool rational = false;        // the "nurbs" demo
};

template <class P>
struct SubdivisionScene {
    std::vector<P> points;
    SubdivisionRule rule;
    int levels = 3;
    bool closed = true;
};

template <class P>
using CurveScene = std::variant<BezierScene<P>, LagrangeScene<P>, HermiteScene<P>, CardinalScene<P>,
                                NaturalCubicScene<P>, BSplineScene<P>, SubdivisionScene<P>>;

// Reads the fields of a curve demo ("bezier", "lagrange", "hermite",
// "catmull-rom", "natural-cubic", "natural-cubic-closed", "bspline", "nurbs",
// "subdivision"). Unknown fields are errors; `extra_fields` lets a demo add
// its own (presentation) fields.
template <class P>
Result<CurveScene<P>> parse_curve_scene(const SceneDocument& doc, const std::vector<std::string>& extra_fields = {});

// The demo id and fields of a scene, without the envelope.
template <class P>
Json curve_scene_fields(const CurveScene<P>& scene);

// Builds the curve the scene describes, as the common piecewise view (not for
// subdivision, which is a polygon: see refine_subdivision_scene).
template <class P>
Result<PiecewiseCurve<P>> build_curve(const CurveScene<P>& scene);

// The Bezier spline of a scene with spline = true (points a0, out0, in1, a1,
// ...; "joints" empty or one per anchor; the ends of an open path are corners).
template <class P>
Result<BezierSpline<P>> make_bezier_spline(const BezierScene<P>& scene);
// The scene of a spline, in the same point layout. `joints` gives the types to
// store (the user's choice, also at open ends); missing entries take the
// spline's own.
template <class P>
BezierScene<P> bezier_scene_from_spline(const BezierSpline<P>& spline, const std::vector<JointType>& joints = {});

template <class P>
Result<std::vector<P>> refine_subdivision_scene(const SubdivisionScene<P>& scene);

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
