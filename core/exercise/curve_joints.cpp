#include "curve_joints.hpp"

#include "curve_access.hpp"

namespace splinelab::exercise::checks {

template <class P>
Result<int> read_joint(const Json& check, const PiecewiseCurve<P>& curve) {
    const std::size_t count = curve.piece_count() - 1 + (curve.closed() ? 1 : 0);
    if (count == 0 && check.contains("joint"))
        return make_error(ErrorCode::out_of_range, N_("\"joint\": the curve is one piece and has no joints"), "joint");
    auto joint = required_index(check, "joint", 1, int(std::min<std::size_t>(count, 1u << 30)));
    if (!joint && check.contains("joint") && check["joint"].is_number_integer()) {
        MessageArgs args;
        args.push_back({"joint", state::describe(check["joint"])});
        args.push_back({"count", std::to_string(count)});
        const char* text = count == 1 ? N_("\"joint\" is {joint}, but the curve has 1 joint")
                                      : N_("\"joint\" is {joint}, but the curve has {count} joints (1 to {count})");
        return make_error(ErrorCode::out_of_range, "joint", text, std::move(args));
    }
    return joint;
}

template <class P>
JointSides<P> joint_sides(const PiecewiseCurve<P>& curve, int joint) {
    const std::size_t i = std::size_t(joint - 1);
    if (i + 1 < curve.piece_count()) {
        const double u = curve.piece_end(i);
        return {u, curve.evaluate_piece(i, u), curve.evaluate_piece(i + 1, u)};
    }
    // The seam of a closed curve: its last piece's end meets its first's start.
    return {curve.end(), curve.evaluate_piece(curve.piece_count() - 1, curve.end()),
            curve.evaluate_piece(0, curve.begin())};
}

template <class P>
JointSide<P> side_at(const PiecewiseCurve<P>& curve, double u, bool left) {
    const std::size_t n = curve.piece_count();
    for (std::size_t i = 0; i < n; ++i) {
        const double begin = curve.piece_begin(i), end = curve.piece_end(i);
        const bool inside = left ? (u > begin && u <= end) : (u >= begin && u < end);
        if (inside) return curve.evaluate_piece(i, u);
    }
    // A closed curve goes on past its seam: its first piece follows its last.
    if (curve.closed() && u >= curve.end() && !left) return curve.evaluate_piece(0, curve.begin());
    if (curve.closed() && u <= curve.begin() && left) return curve.evaluate_piece(n - 1, curve.end());
    return u <= curve.begin() ? curve.evaluate_piece(0, curve.begin()) : curve.evaluate_piece(n - 1, curve.end());
}

template <class P>
Result<TangentPlace> read_tangent(const Json& check, const PiecewiseCurve<P>& curve) {
    auto side = optional_string(check, "side", "right", {"left", "right"});
    if (!side) return side.failure();
    const bool left = side.value() == "left";
    if (check.contains("joint") == check.contains("u"))
        return make_error(ErrorCode::invalid, N_("the tangent is at a \"u\" or at a \"joint\": give one of them"), "u");
    TangentPlace place;
    if (check.contains("joint")) {
        auto joint = read_joint(check, curve);
        if (!joint) return joint.failure();
        const JointSides<P> sides = joint_sides(curve, joint.value());
        place.vector = as_3d(left ? sides.left.first : sides.right.first);
        // TRANSLATORS: where a tangent is taken, put in "The tangent {where} is (1, 2)."; {joint} is its number.
        place.where = left ? say(N_("at joint {joint} (left side)"), {{"joint", joint.value()}})
                           : say(N_("at joint {joint} (right side)"), {{"joint", joint.value()}});
        return place;
    }
    auto u = curve_parameter(check, curve.begin(), curve.end());
    if (!u) return u.failure();
    place.vector = as_3d(side_at(curve, u.value(), left).first);
    // TRANSLATORS: where a tangent is taken, put in "The tangent {where} is (1, 2)."; {u} is the curve parameter.
    place.where = say(N_("at u = {u}"), {{"u", short_number(u.value(), 4)}});
    return place;
}

#define SPLINELAB_INSTANTIATE(P)                                                       \
    template Result<int> read_joint(const Json&, const PiecewiseCurve<P>&);             \
    template JointSides<P> joint_sides(const PiecewiseCurve<P>&, int);                   \
    template JointSide<P> side_at(const PiecewiseCurve<P>&, double, bool);               \
    template Result<TangentPlace> read_tangent(const Json&, const PiecewiseCurve<P>&);
SPLINELAB_INSTANTIATE(glm::dvec2)
SPLINELAB_INSTANTIATE(glm::dvec3)

}  // namespace splinelab::exercise::checks
