#include "bezier.hpp"

#include "i18n/translate.hpp"
#include "math/bezier.hpp"

namespace splinelab::state {
namespace {

const std::vector<std::pair<const char*, JointType>> kJoints = {
    {"corner", JointType::Corner}, {"aligned", JointType::Aligned}, {"smooth", JointType::Smooth}};

// Points run a0, out0, in1, a1, out1, ..., so anchor k sits at 3k.
template <class P>
Result<std::size_t> spline_anchor_count(const BezierScene<P>& s) {
    const std::size_t n = s.points.size();
    if (s.closed ? (n < 6 || n % 3 != 0) : (n < 4 || n % 3 != 1))
        return make_error(ErrorCode::invalid, {},
                          s.closed ? N_("a closed Bezier spline needs 3k points (k >= 2): anchors with two handles between them; got {got}")
                                   : N_("a open Bezier spline needs 3k+1 points (k >= 1): anchors with two handles between them; got {got}"),
                          {{"got", std::to_string(n)}});
    const std::size_t anchors = s.closed ? n / 3 : n / 3 + 1;
    if (!s.joints.empty() && s.joints.size() != anchors)
        return make_error(ErrorCode::invalid, {}, N_("\"joints\" must have one entry per anchor ({anchors}), got {got}"),
                          {{"anchors", std::to_string(anchors)}, {"got", std::to_string(s.joints.size())}});
    return anchors;
}

}  // namespace

template <class P>
Result<BezierScene<P>> parse_bezier(const Json& d, std::size_t max_points) {
    BezierScene<P> s;
    SPLINELAB_TRY(spline, read_bool(d, "spline", false));
    SPLINELAB_TRY(points, read_points<P>(d, "points", limits::kMaxCoordinate,
                                         spline ? max_points : limits::kMaxPolynomialPoints));
    SPLINELAB_TRY(closed, read_bool(d, "closed", false));
    s.points = std::move(points);
    s.spline = spline;
    s.closed = closed;
    if (d.contains("joints")) {
        const Json& j = d["joints"];
        if (!j.is_array()) return make_error(ErrorCode::invalid, N_("\"joints\" must be an array of \"corner\", \"aligned\" or \"smooth\""));
        for (std::size_t i = 0; i < j.size(); ++i) {
            const Json wrapped = {{"joints[" + std::to_string(i) + "]", j[i]}};
            SPLINELAB_TRY(joint, read_choice(wrapped, ("joints[" + std::to_string(i) + "]").c_str(),
                                             JointType::Smooth, kJoints));
            s.joints.push_back(joint);
        }
    }
    if (s.spline)
        if (auto anchors = spline_anchor_count(s); !anchors) return anchors.failure();
    return s;
}

template <class P>
Json write_fields(const BezierScene<P>& s) {
    Json j = {{"points", write_points(s.points)}};
    if (s.spline) {
        j["spline"] = true;
        j["closed"] = s.closed;
        Json joints = Json::array();
        for (JointType t : s.joints) joints.push_back(choice_name(t, kJoints));
        j["joints"] = joints;
    }
    return j;
}

template <class P>
Result<BezierSpline<P>> make_bezier_spline(const BezierScene<P>& s) {
    SPLINELAB_TRY(anchors, spline_anchor_count(s));
    const std::size_t n = s.points.size();
    std::vector<Anchor<P>> list;
    for (std::size_t k = 0; k < anchors; ++k) {
        const P a = s.points[3 * k];
        const P in = k > 0 ? s.points[3 * k - 1] : (s.closed ? s.points[n - 1] : a);
        const P out = (3 * k + 1 < n) ? s.points[3 * k + 1] : a;
        // The ends of an open path are not joints: their outer handle does not
        // exist, so no constraint may move the inner one.
        const bool open_end = !s.closed && (k == 0 || k + 1 == anchors);
        const JointType joint = open_end || k >= s.joints.size() ? JointType::Corner : s.joints[k];
        list.push_back(Anchor<P>{a, in, out, joint});
    }
    return BezierSpline<P>::from_anchors(std::move(list), s.closed);
}

template <class P>
BezierScene<P> bezier_scene_from_spline(const BezierSpline<P>& spline, const std::vector<JointType>& joints) {
    BezierScene<P> s;
    s.spline = true;
    s.closed = spline.closed();
    const auto& anchors = spline.anchors();
    for (std::size_t k = 0; k < anchors.size(); ++k) {
        if (k > 0) s.points.push_back(anchors[k].handle_in);
        s.points.push_back(anchors[k].position);
        if (spline.closed() || k + 1 < anchors.size()) s.points.push_back(anchors[k].handle_out);
    }
    if (spline.closed()) s.points.push_back(anchors.front().handle_in);
    for (std::size_t k = 0; k < anchors.size(); ++k)
        s.joints.push_back(k < joints.size() ? joints[k] : anchors[k].joint);
    return s;
}

template <class P>
Result<PiecewiseCurve<P>> build_piecewise(const BezierScene<P>& s) {
    if (s.spline) {
        SPLINELAB_TRY(spline, make_bezier_spline(s));
        return piecewise_from(spline);
    }
    SPLINELAB_TRY(curve, BezierCurve<P>::from_points(s.points));
    return piecewise_from(curve);
}

template <class P>
Result<std::vector<double>> parameters_of(const BezierScene<P>& s) {
    if (!s.spline) return std::vector<double>{0.0, 1.0};
    SPLINELAB_TRY(spline, make_bezier_spline(s));
    std::vector<double> u;
    for (std::size_t i = 0; i <= spline.segment_count(); ++i) u.push_back(double(i));
    return u;
}

#define SPLINELAB_INSTANTIATE(P)                                                                             \
    template Result<BezierScene<P>> parse_bezier(const Json&, std::size_t);                                               \
    template Json write_fields(const BezierScene<P>&);                                                       \
    template Result<BezierSpline<P>> make_bezier_spline(const BezierScene<P>&);                              \
    template BezierScene<P> bezier_scene_from_spline(const BezierSpline<P>&, const std::vector<JointType>&); \
    template Result<PiecewiseCurve<P>> build_piecewise(const BezierScene<P>&);                               \
    template Result<std::vector<double>> parameters_of(const BezierScene<P>&);
SPLINELAB_INSTANTIATE(glm::dvec2)
SPLINELAB_INSTANTIATE(glm::dvec3)

}  // namespace splinelab::state
