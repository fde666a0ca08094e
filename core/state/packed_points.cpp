#include "packed_points.hpp"

#include <cstring>

namespace splinelab::state {
namespace {

// The binary's bytes: the doubles, then the PackedNumber of each.
const Json::binary_t* packed_bytes(const Json& v) {
    if (!v.is_binary()) return nullptr;
    const Json::binary_t& b = v.get_binary();
    if (!b.has_subtype() || (b.subtype() != 2 && b.subtype() != 3)) return nullptr;
    return &b;
}

Json number_as_written(double v, PackedNumber how) {
    switch (how) {
        case PackedNumber::integer: return Json(static_cast<Json::number_integer_t>(v));
        case PackedNumber::unsigned_integer: return Json(static_cast<Json::number_unsigned_t>(v));
        case PackedNumber::floating: break;
    }
    return Json(v);
}

template <class Value, class Written>
Json rows_of(std::size_t begin, std::size_t end, int row_length, const Value& value, const Written& written) {
    Json rows = Json::array();
    for (std::size_t i = begin; i < end; i += std::size_t(row_length)) {
        Json row = Json::array();
        for (std::size_t k = i; k < end && k < i + std::size_t(row_length); ++k) row.push_back(number_as_written(value(k), written(k)));
        rows.push_back(std::move(row));
    }
    return rows;
}

}  // namespace

int packed_row_length(const Json& v) {
    const auto* b = packed_bytes(v);
    return b ? int(b->subtype()) : 0;
}

std::size_t packed_row_count(const Json& v) {
    const auto* b = packed_bytes(v);
    return b ? b->size() / (sizeof(double) + 1) / std::size_t(b->subtype()) : 0;
}

double packed_value(const Json& v, std::size_t i) {
    double d = 0.0;
    std::memcpy(&d, v.get_binary().data() + i * sizeof(double), sizeof(double));
    return d;
}

Json pack_rows(const PackedRows& numbers, int row_length) {
    const std::size_t n = numbers.values.size();
    Json::binary_t::container_type bytes(n * (sizeof(double) + 1));
    if (n != 0) {
        std::memcpy(bytes.data(), numbers.values.data(), n * sizeof(double));
        std::memcpy(bytes.data() + n * sizeof(double), numbers.written.data(), n);
    }
    return Json::binary(std::move(bytes), static_cast<std::uint8_t>(row_length));
}

Json unpack_rows(const Json& packed) {
    const int row = packed_row_length(packed);
    if (row == 0) return packed;
    const std::size_t n = packed_row_count(packed) * std::size_t(row);
    const auto* written = packed.get_binary().data() + n * sizeof(double);
    return rows_of(0, n, row, [&](std::size_t i) { return packed_value(packed, i); },
                   [&](std::size_t i) { return static_cast<PackedNumber>(written[i]); });
}

Json rows_as_written(const PackedRows& numbers, std::size_t begin, std::size_t end, int row_length) {
    return rows_of(begin, end, row_length, [&](std::size_t i) { return numbers.values[i]; },
                   [&](std::size_t i) { return numbers.written[i]; });
}

}  // namespace splinelab::state
