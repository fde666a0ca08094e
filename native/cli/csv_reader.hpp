// A CSV file of numbers read one line at a time through a fixed buffer, so
// that `splinelab compare` grades a file of millions of rows in constant
// memory. No quoting: the rows are numbers only.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string_view>
#include <vector>

#include "math/result.hpp"

namespace splinelab::cli {

class CsvReader {
public:
    // Lines longer than max_line_bytes are refused (a row of numbers is short).
    CsvReader(std::FILE* file, std::size_t max_line_bytes);

    // The next line that is not blank, split at commas, each field without
    // surrounding spaces; a UTF-8 byte order mark before the first line and
    // a "\r" before the line break are dropped. false at the end of the
    // file. The views stay valid until the next call.
    Result<bool> next(std::vector<std::string_view>& fields);
    // The number of the line last returned, from 1 (blank lines counted).
    std::size_t line() const { return line_; }

private:
    Result<bool> next_line(std::string_view& line);

    std::FILE* file_;
    std::size_t max_line_;
    std::vector<char> buffer_;
    std::size_t begin_ = 0, end_ = 0;  // the unread bytes in buffer_
    bool at_eof_ = false;
    std::size_t line_ = 0;
};

// A field as a finite number ("1.5", "-2e-3", "+4"); false for anything else
// (an empty field, "nan", "inf", trailing characters).
bool parse_finite(std::string_view field, double& value);

}  // namespace splinelab::cli
