// Where the canvas legend goes (ui::place_card): the first corner, in the
// order lower left, upper right, upper left, lower right, whose card covers
// none of the handles; else the corner that covers fewest.
#include <doctest/doctest.h>

#include <vector>

#include "ui/legend.hpp"

using splinelab::ui::place_card;
using splinelab::ui::ScreenRect;

namespace {

// A 800 x 600 canvas at (100, 50), a 200 x 80 card, 10 px in from the edges.
const ScreenRect kViewport{{100.0, 50.0}, {800.0, 600.0}};
const glm::dvec2 kCard{200.0, 80.0};
const glm::dvec2 kLowerLeft{110.0, 560.0}, kLowerRight{690.0, 560.0}, kUpperLeft{110.0, 60.0}, kUpperRight{690.0, 60.0};

ScreenRect handle_at(glm::dvec2 p) { return {p - glm::dvec2(8.0), glm::dvec2(16.0)}; }

}  // namespace

TEST_CASE("the legend takes the lower left corner when nothing is under it") {
    const ScreenRect card = place_card(kViewport, kCard, 10.0, {handle_at({500, 300}), handle_at({300, 200})});
    CHECK(card.min == kLowerLeft);
    CHECK(card.size == kCard);
    CHECK(place_card(kViewport, kCard, 10.0, {}).min == kLowerLeft);
}

TEST_CASE("the legend moves off a handle, corner by corner") {
    const ScreenRect p0 = handle_at({150, 600});  // under the lower left card
    CHECK(place_card(kViewport, kCard, 10.0, {p0}).min == kUpperRight);
    const ScreenRect p1 = handle_at({800, 90});  // and one under the upper right
    CHECK(place_card(kViewport, kCard, 10.0, {p0, p1}).min == kUpperLeft);
    const ScreenRect p2 = handle_at({200, 100});  // and the upper left
    CHECK(place_card(kViewport, kCard, 10.0, {p0, p1, p2}).min == kLowerRight);
    // A handle's box that only touches the card's edge does not count.
    const ScreenRect edge{{310.0, 600.0}, {16.0, 16.0}};
    CHECK(place_card(kViewport, kCard, 10.0, {edge}).min == kLowerLeft);
}

TEST_CASE("with every corner covered the legend covers the fewest handles") {
    const std::vector<ScreenRect> handles = {
        handle_at({150, 600}), handle_at({180, 610}),  // lower left: 2
        handle_at({850, 620}), handle_at({800, 600}),  // lower right: 2
        handle_at({200, 100}),                         // upper left: 1
        handle_at({800, 90}),  handle_at({750, 100}),  // upper right: 2
    };
    CHECK(place_card(kViewport, kCard, 10.0, handles).min == kUpperLeft);
}
