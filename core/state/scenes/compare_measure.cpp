#include "compare_measure.hpp"

#include <algorithm>
#include <cmath>

#include "i18n/translate.hpp"
#include "math/bounds.hpp"
#include "math/closest_point.hpp"
#include "state/curve_scene.hpp"

namespace splinelab::state::compare {
namespace {

using P = glm::dvec2;

// The closest_point interface (arc_length.hpp) over the piecewise view.
struct PiecewiseAdapter {
    const PiecewiseCurve<P>* curve;
    double domain_start() const { return curve->begin(); }
    double domain_end() const { return curve->end(); }
    P position(double u) const { return curve->evaluate(u).position; }
    P derivative(double u) const { return curve->evaluate(u).first; }
    P second_derivative(double u) const { return curve->evaluate(u).second; }
};

state::CurveScene<P> scene_for(Family family, const std::vector<P>& points) {
    switch (family) {
        case Family::lagrange: {
            state::LagrangeScene<P> s;
            s.points = points;
            s.nodes = NodeSpacing::Equispaced;
            return s;
        }
        case Family::catmull_rom:
        case Family::centripetal: {
            state::CardinalScene<P> s;
            s.points = points;
            s.options.tension = 0.5;
            s.options.end_mode = EndMode::Reflect;
            if (family == Family::centripetal) {
                s.options.alpha = alpha_centripetal;
                s.options.tangent_rule = TangentRule::BarryGoldman;
            }
            return s;
        }
        case Family::natural: {
            state::NaturalCubicScene<P> s;
            s.points = points;
            return s;
        }
        case Family::bspline: {
            state::BSplineScene<P> s;
            s.points = points;
            s.degree = std::clamp(static_cast<int>(points.size()) - 1, 1, 3);
            s.knot_mode = state::KnotMode::OpenUniform;
            return s;
        }
        case Family::bezier: break;
    }
    state::BezierScene<P> s;
    s.points = points;
    return s;
}

int parametric_level(const ContinuityReport& r) { return r.c2 ? 2 : r.c1 ? 1 : r.c0 ? 0 : -1; }
int geometric_level(const ContinuityReport& r) { return (r.g2 && r.g1) ? 2 : r.g1 ? 1 : r.c0 ? 0 : -1; }

}  // namespace

const std::vector<FamilyInfo>& all_families() {
    static const std::vector<FamilyInfo> list = {
        // Colours: the two Catmull-Rom variants share a hue family; none is
        // the control points' colour. The names are translated where shown.
        {Family::lagrange, "lagrange", N_("Lagrange (equispaced)"), N_("Lagrange"), 3, 6},
        {Family::catmull_rom, "catmull-rom", N_("Catmull-Rom, uniform"), N_("CR uniform"), 1, 1},
        {Family::centripetal, "centripetal", N_("Catmull-Rom, centripetal"), N_("CR centrip."), 5, 4},
        {Family::natural, "natural", N_("Natural cubic"), N_("Natural"), 2, 2},
        {Family::bspline, "bspline", N_("Cubic B-spline (open-uniform)"), N_("B-spline"), 0, 5},
        {Family::bezier, "bezier", N_("Bezier (one curve)"), N_("Bezier"), 6, 7},
    };
    return list;
}

const FamilyInfo& family_info(Family family) {
    for (const auto& f : all_families())
        if (f.family == family) return f;
    return all_families().front();
}

std::optional<Family> family_from_id(const std::string& id) {
    for (const auto& f : all_families())
        if (id == f.id) return f.family;
    return std::nullopt;
}

Result<PiecewiseCurve<P>> build_family(Family family, const std::vector<P>& points) {
    if (points.size() < 2)
        return make_error(ErrorCode::invalid, {}, N_("need at least {count} points, got {got}"),
                          {{"count", "2"}, {"got", std::to_string(points.size())}});
    if (family == Family::lagrange && points.size() > limits::kMaxCompareLagrangePoints)
        return make_error(ErrorCode::invalid, {}, N_("Lagrange is shown up to {count} points (degree {degree})"),
                          {{"count", std::to_string(limits::kMaxCompareLagrangePoints)},
                           {"degree", std::to_string(limits::kMaxCompareLagrangePoints - 1)}});
    if (family == Family::bezier && points.size() > limits::kMaxCompareBezierPoints)
        return make_error(ErrorCode::invalid, {}, N_("one Bezier curve is shown up to {count} points"),
                          {{"count", std::to_string(limits::kMaxCompareBezierPoints)}});
    return state::build_curve<P>(scene_for(family, points));
}

double interpolation_error(const PiecewiseCurve<P>& curve, const std::vector<P>& points) {
    const PiecewiseAdapter adapter{&curve};
    // Enough coarse samples that every piece is bracketed several times.
    const std::size_t samples = std::clamp<std::size_t>(8 * curve.piece_count(), 64, 4096);
    double worst = 0.0;
    for (const P& p : points) worst = std::max(worst, closest_point(adapter, p, samples).distance);
    return worst;
}

ContinuitySummary weakest_continuity(const PiecewiseCurve<P>& curve) {
    ContinuitySummary s;
    const auto joints = curve.joints();
    s.joints = joints.size();
    for (const auto& j : joints) {
        s.parametric = std::min(s.parametric, parametric_level(j.continuity));
        s.geometric = std::min(s.geometric, geometric_level(j.continuity));
    }
    return s;
}

std::string continuity_text(const ContinuitySummary& s) {
    if (s.joints == 0) return "C∞ (1 piece)";
    if (s.parametric < 0) return "gap";
    std::string text = "C" + std::to_string(s.parametric);
    if (s.geometric > s.parametric) text += ", G" + std::to_string(s.geometric);
    return text;
}

PieceChanges changed_pieces(const PiecewiseCurve<P>& before, const PiecewiseCurve<P>& after, double tolerance) {
    PieceChanges out;
    out.total = after.piece_count();
    out.piece_changed.assign(out.total, true);
    if (before.piece_count() != after.piece_count()) {
        out.changed = out.total;
        return out;
    }
    constexpr int fractions = 8;
    for (std::size_t i = 0; i < out.total; ++i) {
        const CurvePiece<P>& a = before.piece(i);
        const CurvePiece<P>& b = after.piece(i);
        bool changed = false;
        for (int k = 0; k <= fractions && !changed; ++k) {
            const double f = double(k) / fractions;
            const P pa = a.evaluate(a.begin + (a.end - a.begin) * f).position;
            const P pb = b.evaluate(b.begin + (b.end - b.begin) * f).position;
            changed = !(glm::length(pa - pb) <= tolerance);
        }
        out.piece_changed[i] = changed;
        if (changed) ++out.changed;
    }
    return out;
}

double picture_scale(const std::vector<P>& points) {
    if (points.empty()) return 1.0;
    const auto b = bounds_of(points);
    const double d = glm::length(b.max - b.min);
    return std::isfinite(d) ? std::max(d, 1e-12) : 1.0;
}

Result<PieceChanges> measure_locality(Family family, const std::vector<P>& points, std::size_t index, P offset) {
    if (index >= points.size())
        return make_error(ErrorCode::invalid, {}, N_("no point {index} to move"), {{"index", std::to_string(index)}});
    auto before = build_family(family, points);
    if (!before) return recoded_error(before.failure(), ErrorCode::invalid);
    std::vector<P> moved = points;
    moved[index] += offset;
    auto after = build_family(family, moved);
    if (!after) return recoded_error(after.failure(), ErrorCode::invalid);
    // Far below the offset, well above rounding: a natural spline's influence
    // decays by about 0.27 per segment, so it still shows 20 segments away.
    const double tolerance = 1e-13 * picture_scale(points);
    return changed_pieces(before.value(), after.value(), tolerance);
}

FamilyMeasure measure_family(Family family, const std::vector<P>& points, std::size_t moved_index) {
    FamilyMeasure m;
    m.family = family;
    auto curve = build_family(family, points);
    if (!curve) {
        m.error = curve.error();
        m.failure = curve.failure();
        return m;
    }
    const double scale = picture_scale(points);
    if (points.size() <= limits::kMaxMeasuredPoints) {
        m.interpolation_measured = true;
        m.interpolation_error = interpolation_error(curve.value(), points);
        m.interpolates = m.interpolation_error <= 1e-9 * scale;
    }
    m.continuity = weakest_continuity(curve.value());
    const double step = 0.05 * scale / std::sqrt(2.0);
    auto local = measure_locality(family, points, std::min(moved_index, points.size() - 1), P(step, step));
    if (local) m.locality = std::move(local).value();
    else {
        m.error = local.error();
        m.failure = local.failure();
    }
    return m;
}

}  // namespace splinelab::state::compare
