#include "csv_reader.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

namespace splinelab::cli {
namespace {

constexpr std::size_t kChunkBytes = 64 * 1024;

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

}  // namespace

// Room for a whole line of the longest kind plus a chunk, so that a line
// that began in the previous chunk always fits after compaction.
CsvReader::CsvReader(std::FILE* file, std::size_t max_line_bytes)
    : file_(file), max_line_(max_line_bytes), buffer_(max_line_bytes + 2 + kChunkBytes) {}

Result<bool> CsvReader::next_line(std::string_view& line) {
    for (;;) {
        const char* start = buffer_.data() + begin_;
        const void* nl = std::memchr(start, '\n', end_ - begin_);
        if (nl || (at_eof_ && begin_ < end_)) {
            const std::size_t length = nl ? std::size_t(static_cast<const char*>(nl) - start) : end_ - begin_;
            begin_ += nl ? length + 1 : length;
            ++line_;
            line = std::string_view(start, length);
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            if (line.size() > max_line_)
                return make_error("line " + std::to_string(line_) + " is longer than " + std::to_string(max_line_) +
                                  " bytes");
            return true;
        }
        if (at_eof_) return false;
        if (end_ - begin_ > max_line_ + 1)
            return make_error("line " + std::to_string(line_ + 1) + " is longer than " + std::to_string(max_line_) +
                              " bytes");
        std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
        end_ -= begin_;
        begin_ = 0;
        const std::size_t n = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_);
        if (n == 0) {
            if (std::ferror(file_)) return make_error("cannot read the file");
            at_eof_ = true;
        }
        end_ += n;
    }
}

Result<bool> CsvReader::next(std::vector<std::string_view>& fields) {
    std::string_view line;
    for (;;) {
        auto more = next_line(line);
        if (!more) return more.failure();
        if (!more.value()) return false;
        if (line_ == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
        if (!trim(line).empty()) break;
    }
    fields.clear();
    for (;;) {
        const std::size_t comma = line.find(',');
        fields.push_back(trim(line.substr(0, comma)));
        if (comma == std::string_view::npos) break;
        line.remove_prefix(comma + 1);
    }
    return true;
}

bool parse_finite(std::string_view field, double& value) {
    // from_chars takes no '+'; a sign after it ("+-1") stays an error.
    if (!field.empty() && field.front() == '+') {
        field.remove_prefix(1);
        if (!field.empty() && field.front() == '-') return false;
    }
#if defined(__EMSCRIPTEN__)
    // Emscripten 3.1's libc++ has no floating-point from_chars. strtod reads
    // the same decimal numbers once hexadecimal, "inf" and "nan" are kept out
    // (only digits, '.', 'e', 'E' and signs), and reports overflow and
    // underflow as ERANGE, as from_chars reports result_out_of_range.
    if (field.empty() || field.find_first_not_of("0123456789.eE+-") != std::string_view::npos || field.front() == '+')
        return false;
    const std::string text(field);
    char* end = nullptr;
    errno = 0;
    value = std::strtod(text.c_str(), &end);
    return errno == 0 && end == text.c_str() + text.size() && std::isfinite(value);
#else
    const char* last = field.data() + field.size();
    const auto [end, error] = std::from_chars(field.data(), last, value);
    return error == std::errc() && end == last && std::isfinite(value);
#endif
}

}  // namespace splinelab::cli
