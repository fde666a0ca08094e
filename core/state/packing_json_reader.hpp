// The JSON parse of the CLI's large local files: the same tree as
// nlohmann's own parse, except that each array of points in
// kPackedPointFields is one packed buffer (packed_points.hpp) while every
// entry of it is a row of 2 or 3 numbers, all of one length.
#pragma once

#include <iosfwd>
#include <string>

#include "packed_points.hpp"

namespace splinelab::state {

// Parses `text` into `doc` and measures its nesting as parse_scene_document
// does (the most containers around any value). False if the text is not
// valid JSON. Never throws.
bool parse_packing_points(const std::string& text, Json& doc, int& depth);
// The same, reading the text from `in` as it goes (to its end).
bool parse_packing_points(std::istream& in, Json& doc, int& depth);

}  // namespace splinelab::state
