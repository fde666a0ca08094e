// closest_point is a template over the curve type (see closest_point.hpp);
// this file keeps the header compiling on its own in every build.
#include "closest_point.hpp"
