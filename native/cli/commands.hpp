// The commands of the splinelab CLI (sample, info, state, svg), on a state
// document already parsed (parse_local_document, curve_document.hpp; its
// failure is reported as the command's). They print to `out` and report a
// bad state or bad option as an Error; main.cpp turns that into one line on
// stderr and exit code 2. Nothing here touches files. Each command takes the
// document by value and gives up its JSON once the scene is read.
#pragma once

#include <cstdio>
#include <string>

#include "math/result.hpp"
#include "state/scene_document.hpp"

namespace splinelab::cli {

inline constexpr long long kDefaultSamples = 101;
inline constexpr long long kMinSamples = 2;
inline constexpr long long kMaxSamples = 10'000'000;

struct SvgOptions {
    double width = 800;
    double height = 600;
    bool polygon = false;  // also draw the control polygon and its points
};

// CSV "u,x,y[,z]": n parameters spread uniformly over the whole domain,
// endpoints included. Subdivision: the refined polygon as "i,x,y[,z]".
Result<bool> run_sample(Result<state::SceneDocument> doc, long long samples, std::FILE* out);
// A JSON summary: domain, parameters, segments, joints with their continuity.
Result<bool> run_info(Result<state::SceneDocument> doc, std::FILE* out);
// The document as the CLI reads it: the envelope and the curve's fields with
// every default written out (presentation fields, overlays and "t" dropped).
// Reading it again gives the same scene.
Result<bool> run_state(Result<state::SceneDocument> doc, std::FILE* out);
// A standalone SVG figure of the curve (3D scenes: projected onto x-y).
Result<bool> run_svg(Result<state::SceneDocument> doc, const SvgOptions& options, std::FILE* out);

}  // namespace splinelab::cli
