// sin, cos, tan and atan2 from IEEE-754's exactly rounded operations alone
// (+, −, ×, ÷, √), so that an expression gives the same bits natively and in
// WebAssembly: the C libraries of the two builds (glibc, emscripten's musl)
// implement the trigonometric functions differently and may differ in the
// last bit. Accurate to a few units in the last place for |x| < 10^5.
#pragma once

namespace splinelab::exercise::portable {

double sin(double x);
double cos(double x);
double tan(double x);
double atan2(double y, double x);

}  // namespace splinelab::exercise::portable
