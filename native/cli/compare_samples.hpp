// `splinelab compare SCENE SAMPLES.csv`: the autograder for a student's own
// implementation of a curve family (the programming assignments of the
// lectures). The student's program writes one row per sample, u,x,y[,z];
// each row is compared with the exact curve of the scene at the same u, and
// the worst distance decides. A subdivision scene has no parameter: its rows
// are i,x,y[,z], point i of the refined polygon, and every point must be
// given. The format is the output of `splinelab sample`.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

#include "math/result.hpp"

namespace splinelab::cli {

// Absolute, in the scene's units. A double-precision implementation of the
// same formula lands within about 1e-12 of the exact curve on a lecture-size
// scene (coordinates up to 10), and a wrong formula misses by far more than
// 1e-6; an absolute bound also means the same to every student of a scene.
inline constexpr double kDefaultCompareTolerance = 1e-6;
// A longer line is not a sample row (four numbers of 17 digits take ~100).
inline constexpr std::size_t kMaxSampleLineBytes = 4096;

// Reads SAMPLES one line at a time (a file of 10^6 rows is never held
// whole), prints the JSON report to `out` and gives 0 when every row is
// within `tolerance`, 1 when one is not (or, for subdivision, a point has no
// row). An Error is a bad scene or a bad file; its message starts with the
// file's name and, for a malformed row, names the line.
Result<int> run_compare(const std::string& scene_text, const std::string& scene_name, std::FILE* samples,
                        const std::string& samples_name, double tolerance, std::FILE* out);

}  // namespace splinelab::cli
