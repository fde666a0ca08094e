#include "packing_json_reader.hpp"

#include <algorithm>
#include <istream>
#include <utility>
#include <vector>

namespace splinelab::state {
namespace {

// A SAX handler (nlohmann::json::sax_parse) that builds the document tree,
// collecting the rows of a point field into PackedRows instead of nodes.
// On the first event that does not fit (a row of another length, an empty
// row, anything but a number in a row, an integer past 2^53, an empty
// array) what was collected becomes ordinary nodes again and the tree goes
// on as written.
class PackingTreeBuilder {
public:
    explicit PackingTreeBuilder(Json& root) : root_(root) {}
    int depth() const { return depth_; }

    bool null() { return scalar(nullptr); }
    bool boolean(bool v) { return scalar(v); }
    // The doubles are those of get<double>() on the tree's integers.
    bool number_integer(Json::number_integer_t v) {
        return number(static_cast<double>(v), PackedNumber::integer, v >= -kMaxPackedInteger, Json(v));
    }
    bool number_unsigned(Json::number_unsigned_t v) {
        return number(static_cast<double>(v), PackedNumber::unsigned_integer, v <= std::uint64_t(kMaxPackedInteger), Json(v));
    }
    bool number_float(Json::number_float_t v, const Json::string_t&) { return number(v, PackedNumber::floating, true, Json(v)); }
    bool string(Json::string_t& v) { return scalar(std::move(v)); }
    bool binary(Json::binary_t& v) { return scalar(Json::binary(std::move(v))); }
    bool start_object(std::size_t) {
        note_value();
        spill();
        open_.push_back(place(Json::object()));
        ++open_count_;
        return true;
    }
    bool key(Json::string_t& k) {
        member_ = &(*open_.back())[k];
        member_is_point_field_ = open_.size() == 1 &&
                                 std::any_of(std::begin(kPackedPointFields), std::end(kPackedPointFields),
                                             [&](const char* f) { return k == f; });
        return true;
    }
    bool end_object() {
        open_.pop_back();
        --open_count_;
        return true;
    }
    bool start_array(std::size_t) {
        note_value();
        if (mode_ == Mode::tree && member_is_point_field_ && open_.size() == 1) {
            member_is_point_field_ = false;
            mode_ = Mode::rows;
            ++open_count_;
            return true;
        }
        if (mode_ == Mode::rows) {
            mode_ = Mode::row;
            in_row_ = 0;
            ++open_count_;
            return true;
        }
        spill();
        open_.push_back(place(Json::array()));
        ++open_count_;
        return true;
    }
    bool end_array() {
        if (mode_ == Mode::row && in_row_ >= 2 && (row_length_ == 0 || in_row_ == row_length_)) {
            row_length_ = in_row_;
            ++rows_;
            mode_ = Mode::rows;
            --open_count_;
            return true;
        }
        if (mode_ == Mode::rows && rows_ != 0) {
            *member_ = pack_rows(numbers_, int(row_length_));
            reset();
            --open_count_;
            return true;
        }
        spill();
        open_.pop_back();
        --open_count_;
        return true;
    }
    bool parse_error(std::size_t, const std::string&, const Json::exception&) { return false; }

private:
    enum class Mode { tree, rows, row };

    // The nesting measure: the containers around each value.
    void note_value() { depth_ = std::max(depth_, open_count_); }

    template <class V>
    bool scalar(V&& v) {
        note_value();
        spill();
        place(Json(std::forward<V>(v)));
        return true;
    }

    bool number(double v, PackedNumber how, bool exact, Json as_written) {
        note_value();
        if (mode_ == Mode::row && exact && in_row_ < (row_length_ == 0 ? 3 : row_length_)) {
            numbers_.values.push_back(v);
            numbers_.written.push_back(how);
            ++in_row_;
            return true;
        }
        spill();
        place(std::move(as_written));
        return true;
    }

    // Puts a new value where the document has it: the root, the next entry
    // of the open array, or the member of the last key.
    Json* place(Json v) {
        if (open_.empty()) {
            root_ = std::move(v);
            return &root_;
        }
        Json& top = *open_.back();
        if (top.is_array()) {
            top.push_back(std::move(v));
            return &top.back();
        }
        *member_ = std::move(v);
        return member_;
    }

    // The collected rows (and the open one) become ordinary arrays, open
    // where the document is.
    void spill() {
        if (mode_ == Mode::tree) return;
        const std::size_t complete = rows_ * row_length_;
        *member_ = rows_as_written(numbers_, 0, complete, int(row_length_));
        open_.push_back(member_);
        if (mode_ == Mode::row) {
            Json open_row = rows_as_written(numbers_, complete, numbers_.values.size(), int(in_row_));
            member_->push_back(open_row.empty() ? Json::array() : std::move(open_row[0]));
            open_.push_back(&member_->back());
        }
        reset();
    }

    void reset() {
        mode_ = Mode::tree;
        numbers_ = PackedRows{};
        rows_ = row_length_ = in_row_ = 0;
    }

    Json& root_;
    std::vector<Json*> open_;  // the containers being filled, outermost first
    Json* member_ = nullptr;   // where the value of the last key goes
    bool member_is_point_field_ = false;
    int open_count_ = 0;  // containers open, packed ones included
    int depth_ = 0;
    Mode mode_ = Mode::tree;
    PackedRows numbers_;
    std::size_t rows_ = 0, row_length_ = 0, in_row_ = 0;
};

}  // namespace

namespace {

// One lexer for both inputs: a text in memory, or a stream read as it goes.
template <class Input>
bool parse_packing(Input&& input, Json& doc, int& depth) {
    PackingTreeBuilder builder(doc);
    const bool ok = Json::sax_parse(std::forward<Input>(input), &builder, Json::input_format_t::json, true, false);
    depth = builder.depth();
    return ok;
}

}  // namespace

bool parse_packing_points(const std::string& text, Json& doc, int& depth) { return parse_packing(text, doc, depth); }
bool parse_packing_points(std::istream& in, Json& doc, int& depth) { return parse_packing(in, doc, depth); }

}  // namespace splinelab::state
