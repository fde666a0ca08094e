#include "exercise_demos.hpp"

#include <algorithm>
#include <array>

namespace splinelab::exercise {

bool is_known_demo(const std::string& demo) {
    static constexpr std::array<const char*, 17> kDemos = {
        "lagrange",    "hermite",  "bezier",      "catmull-rom", "natural-cubic",       "natural-cubic-closed",
        "bspline",     "nurbs",    "subdivision", "compare",     "animation",           "forward-differencing",
        "surface",     "camera-path", "inverse-kinematics",      "blend-shapes",        "skinning"};
    return std::any_of(kDemos.begin(), kDemos.end(), [&](const char* d) { return demo == d; });
}

}  // namespace splinelab::exercise
