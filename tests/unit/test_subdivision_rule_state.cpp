// The subdivision format's rule normalisation (core/state/scenes/subdivision):
// a degree or tension that means nothing for the scheme goes back to its
// default, so a saved scene reads back the same whatever was set before.
#include <doctest/doctest.h>

#include "state/scenes/subdivision.hpp"

using namespace splinelab;

TEST_CASE("subdivision rule: only the scheme's own degree and tension survive") {
    SubdivisionRule chaikin{SubdivisionScheme::chaikin, 5, 0.1};
    state::normalize_rule(chaikin);
    CHECK(chaikin.degree == 2);
    CHECK(chaikin.tension == 1.0 / 16.0);
    SubdivisionRule four{SubdivisionScheme::four_point, 5, 0.1};
    state::normalize_rule(four);
    CHECK(four.degree == 3);
    CHECK(four.tension == 0.1);
    SubdivisionRule lane{SubdivisionScheme::lane_riesenfeld, 5, 0.1};
    state::normalize_rule(lane);
    CHECK(lane.degree == 5);
    CHECK(lane.tension == 1.0 / 16.0);
}
