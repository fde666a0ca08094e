// The demos an exercise may be written for (private to core/exercise): all
// of Spline Lab's, whether or not this build carries their scene support,
// so an exercise reads the same everywhere and a page can say that another
// page grades it.
#pragma once

#include <string>

namespace splinelab::exercise {

bool is_known_demo(const std::string& demo);

}  // namespace splinelab::exercise
