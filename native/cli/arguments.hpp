// The command line of splinelab: a command, its files, and its options.
// Options may come before or after the files; "--name value" and
// "--name=value" both work; each command takes only its own options.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "compare_samples.hpp"
#include "math/result.hpp"

namespace splinelab::cli {

struct Arguments {
    std::string command;              // sample, info, state, svg, check, exercise, compare
    std::vector<std::string> files;   // in the order given; "-" is stdin (at most one)
    bool help = false;
    long long samples = kDefaultSamples;           // sample
    SvgOptions svg;                                // svg
    bool validate = false;                         // check --validate
    std::optional<std::uint64_t> seed;             // check, exercise
    double tolerance = kDefaultCompareTolerance;   // compare
};

// `args` without the program name. The error is one line for stderr.
Result<Arguments> parse_arguments(const std::vector<std::string>& args);

}  // namespace splinelab::cli
