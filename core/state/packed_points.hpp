// An array of points held as one buffer of doubles instead of a JSON node per
// number: the CLI reads local files of 10^6 points, whose JSON tree would take
// about 86 bytes a point (parse_scene_document_packed, packing_json_reader.hpp).
//
// The packed form is a Json binary value, which JSON text can never contain,
// so only that parse makes one. Its subtype is the row length (2 or 3); its
// bytes are the rows' numbers as doubles (native byte order), row after row,
// then one byte per number saying how it was written (PackedNumber), so that
// unpacking gives back exactly the array of the document.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

namespace splinelab::state {

using Json = nlohmann::json;

// The top-level fields that are arrays of points and that every reader takes
// through read_points or point_dimension: only these are packed.
inline constexpr const char* kPackedPointFields[] = {"points", "tangents", "end_tangents", "orientations", "path", "neutral"};

// How a number was written: nlohmann keeps a negative integer, a
// non-negative one and a number with a fraction or exponent apart.
enum class PackedNumber : std::uint8_t { floating = 0, integer = 1, unsigned_integer = 2 };

// Integers up to 2^53 in absolute value convert to double and back exactly;
// a larger one is not packed, so that unpacking can restore it.
inline constexpr std::int64_t kMaxPackedInteger = std::int64_t(1) << 53;

// The numbers of a packed array as they are collected: values, and how each was written.
struct PackedRows {
    std::vector<double> values;
    std::vector<PackedNumber> written;
};

// Row length of a packed array (2 or 3), or 0 if `v` is not one.
int packed_row_length(const Json& v);
// Rows, and number i (row after row), of a packed array.
std::size_t packed_row_count(const Json& v);
double packed_value(const Json& v, std::size_t i);

// The packed value of `numbers`, rows of `row_length`.
Json pack_rows(const PackedRows& numbers, int row_length);
// The ordinary array of rows of a packed value, as the document wrote it.
Json unpack_rows(const Json& packed);
// Numbers begin..end of `numbers` as the document wrote them, in rows of
// `row_length` (the last one shorter if they do not fill it).
Json rows_as_written(const PackedRows& numbers, std::size_t begin, std::size_t end, int row_length);

}  // namespace splinelab::state
