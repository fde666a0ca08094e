// A handle's name sits up and to the right of its point, except near the
// canvas's right edge, where it would be cut off: there it goes to the left
// (ui::draw_handle, shared by every demo's handles).
#include <doctest/doctest.h>

#include <regex>
#include <string>

#include "ui_harness.hpp"

using namespace splinelab::test;

namespace {

// The x of the SVG text element that reads `label`, and the figure's width.
double text_x(const std::string& svg, const std::string& label) {
    std::smatch m;
    const std::regex text("<text x=\"([-0-9.]+)\"[^>]*>" + label + "</text>");
    REQUIRE(std::regex_search(svg, m, text));
    return std::stod(m[1]);
}
double svg_width(const std::string& svg) {
    std::smatch m;
    REQUIRE(std::regex_search(svg, m, std::regex("<svg [^>]*width=\"([0-9.]+)\"")));
    return std::stod(m[1]);
}

}  // namespace

TEST_CASE("a handle's label flips to the left of its point at the canvas's right edge") {
    UiHarness ui("bezier", {1280, 800});
    auto h = ui.handles();
    REQUIRE(h.size() == 4);
    std::string svg = ui.export_svg();
    const double origin_x = 1280.0 - svg_width(svg);  // the canvas ends at the window's right edge
    CHECK(text_x(svg, "P3") > h[3].x - origin_x);     // right of its point, away from the edge

    ui.drag(h[3], {1272.0, h[3].y});
    h = ui.handles();
    REQUIRE(h[3].x > 1260.0);
    svg = ui.export_svg();
    const double x = text_x(svg, "P3");
    CHECK(x < h[3].x - origin_x - 8.0);  // left of its point
    CHECK(x > 0.0);
    // The other labels, away from the edge, stay on the right.
    CHECK(text_x(svg, "P0") > h[0].x - origin_x);
}
