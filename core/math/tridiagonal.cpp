#include "tridiagonal.hpp"

#include <utility>

#include "i18n/translate.hpp"

namespace splinelab {

namespace {

std::optional<Error> check_sizes(std::size_t sub, std::size_t diag, std::size_t super, std::size_t rhs,
                                 std::size_t at_least, bool cyclic) {
    if (sub != diag || super != diag || rhs != diag) {
        return make_error(ErrorCode::invalid, {},
                          cyclic ? N_("cyclic tridiagonal system has mismatched sizes (sub {sub}, diag {diag}, super {super}, rhs {rhs})")
                                 : N_("tridiagonal system has mismatched sizes (sub {sub}, diag {diag}, super {super}, rhs {rhs})"),
                          {{"sub", std::to_string(sub)}, {"diag", std::to_string(diag)}, {"super", std::to_string(super)},
                           {"rhs", std::to_string(rhs)}});
    }
    if (diag < at_least) {
        return make_error(ErrorCode::invalid, {},
                          cyclic ? N_("need at least {count} unknowns in a cyclic tridiagonal system, got {got}")
                                 : N_("need at least {count} unknowns in a tridiagonal system, got {got}"),
                          {{"count", std::to_string(at_least)}, {"got", std::to_string(diag)}});
    }
    return std::nullopt;
}

// The stored bands as a row generator that reads the right-hand side from the
// vector being solved in place.
template <class P>
auto band_rows(const std::vector<double>& sub, const std::vector<double>& diag, const std::vector<double>& super,
               const std::vector<P>& rhs) {
    return [&](std::size_t i) { return TridiagonalRow<P>{sub[i], diag[i], super[i], rhs[i]}; };
}

}  // namespace

template <class P>
std::optional<Error> solve_tridiagonal_in_place(const std::vector<double>& sub, const std::vector<double>& diag,
                                                const std::vector<double>& super, std::vector<P>& rhs,
                                                TridiagonalScratch& scratch) {
    if (auto e = check_sizes(sub.size(), diag.size(), super.size(), rhs.size(), 1, false)) return e;
    return solve_tridiagonal_generated(rhs.size(), band_rows(sub, diag, super, rhs), rhs, scratch);
}

template <class P>
std::optional<Error> solve_tridiagonal_cyclic_in_place(const std::vector<double>& sub,
                                                       const std::vector<double>& diag,
                                                       const std::vector<double>& super, std::vector<P>& rhs,
                                                       TridiagonalScratch& scratch) {
    if (auto e = check_sizes(sub.size(), diag.size(), super.size(), rhs.size(), 3, true)) {
        return e;
    }
    return solve_tridiagonal_cyclic_generated(rhs.size(), band_rows(sub, diag, super, rhs), rhs, scratch);
}

template <class P>
Result<std::vector<P>> solve_tridiagonal(const std::vector<double>& sub, const std::vector<double>& diag,
                                         const std::vector<double>& super, std::vector<P> rhs) {
    TridiagonalScratch scratch;
    if (auto e = solve_tridiagonal_in_place(sub, diag, super, rhs, scratch)) return *e;
    return rhs;
}

template <class P>
Result<std::vector<P>> solve_tridiagonal_cyclic(const std::vector<double>& sub, const std::vector<double>& diag,
                                                const std::vector<double>& super, std::vector<P> rhs) {
    TridiagonalScratch scratch;
    if (auto e = solve_tridiagonal_cyclic_in_place(sub, diag, super, rhs, scratch)) return *e;
    return rhs;
}

#define SPLINELAB_INSTANTIATE_TRIDIAGONAL(P)                                                                  \
    template Result<std::vector<P>> solve_tridiagonal(const std::vector<double>&, const std::vector<double>&, \
                                                      const std::vector<double>&, std::vector<P>);            \
    template Result<std::vector<P>> solve_tridiagonal_cyclic(                                                 \
        const std::vector<double>&, const std::vector<double>&, const std::vector<double>&, std::vector<P>);  \
    template std::optional<Error> solve_tridiagonal_in_place(const std::vector<double>&,                      \
                                                             const std::vector<double>&,                      \
                                                             const std::vector<double>&, std::vector<P>&,     \
                                                             TridiagonalScratch&);                            \
    template std::optional<Error> solve_tridiagonal_cyclic_in_place(                                          \
        const std::vector<double>&, const std::vector<double>&, const std::vector<double>&, std::vector<P>&,  \
        TridiagonalScratch&);

SPLINELAB_INSTANTIATE_TRIDIAGONAL(double)
SPLINELAB_INSTANTIATE_TRIDIAGONAL(glm::dvec2)
SPLINELAB_INSTANTIATE_TRIDIAGONAL(glm::dvec3)
SPLINELAB_INSTANTIATE_TRIDIAGONAL(glm::dvec4)

#undef SPLINELAB_INSTANTIATE_TRIDIAGONAL

}  // namespace splinelab
