#include "piecewise_curve.hpp"

#include <algorithm>
#include <string>

#include "i18n/translate.hpp"

namespace splinelab {
namespace {

// Pieces given one by one (tests, custom pieces): their own closures.
template <class P>
class ListedPieces final : public PieceSource<P> {
public:
    explicit ListedPieces(std::vector<CurvePiece<P>> pieces) : pieces_(std::move(pieces)) {}
    JointSide<P> evaluate(std::size_t piece, double u) const override { return pieces_[piece].evaluate(u); }

private:
    std::vector<CurvePiece<P>> pieces_;
};

}  // namespace

template <class P>
Result<PiecewiseCurve<P>> PiecewiseCurve<P>::from_pieces(std::vector<CurvePiece<P>> pieces, bool closed) {
    if (pieces.empty()) return make_error(ErrorCode::invalid, N_("a curve needs at least one piece"));
    std::vector<double> breaks;
    breaks.reserve(pieces.size() + 1);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        if (!(pieces[i].begin < pieces[i].end) || !pieces[i].evaluate)
            return make_error(ErrorCode::invalid, {}, N_("piece {index} has an empty parameter interval"),
                              {{"index", std::to_string(i)}});
        if (i > 0 && pieces[i].begin != pieces[i - 1].end)
            return make_error(ErrorCode::invalid, {}, N_("piece {index} does not start where the previous one ends"),
                              {{"index", std::to_string(i)}});
        breaks.push_back(pieces[i].begin);
    }
    breaks.push_back(pieces.back().end);
    return PiecewiseCurve(std::move(breaks), std::make_shared<const ListedPieces<P>>(std::move(pieces)), closed);
}

template <class P>
Result<PiecewiseCurve<P>> PiecewiseCurve<P>::from_source(std::vector<double> breakpoints,
                                                         std::shared_ptr<const PieceSource<P>> source, bool closed) {
    if (breakpoints.size() < 2 || !source) return make_error(ErrorCode::invalid, N_("a curve needs at least one piece"));
    for (std::size_t i = 0; i + 1 < breakpoints.size(); ++i) {
        if (!(breakpoints[i] < breakpoints[i + 1]))
            return make_error(ErrorCode::invalid, {}, N_("piece {index} has an empty parameter interval"),
                              {{"index", std::to_string(i)}});
    }
    return PiecewiseCurve(std::move(breakpoints), std::move(source), closed);
}

template <class P>
CurvePiece<P> PiecewiseCurve<P>::piece(std::size_t i) const {
    return {breaks_[i], breaks_[i + 1], [source = source_, i](double u) { return source->evaluate(i, u); }};
}

template <class P>
JointSide<P> PiecewiseCurve<P>::evaluate(double u) const {
    if (!(u >= begin())) u = begin();  // also catches NaN
    if (u > end()) u = end();
    // First piece whose end is beyond u; the last piece owns u == end().
    const auto ends = breaks_.begin() + 1;
    const auto i = static_cast<std::size_t>(std::upper_bound(ends, breaks_.end(), u) - ends);
    return evaluate_piece(std::min(i, piece_count() - 1), u);
}

template <class P>
std::vector<typename PiecewiseCurve<P>::Joint> PiecewiseCurve<P>::joints(const ContinuityTolerance& tolerance) const {
    std::vector<Joint> out;
    out.reserve(closed_ ? piece_count() : piece_count() - 1);
    for_each_joint([&out](const Joint& j) { out.push_back(j); }, tolerance);
    return out;
}

template class PiecewiseCurve<glm::dvec2>;
template class PiecewiseCurve<glm::dvec3>;

}  // namespace splinelab
