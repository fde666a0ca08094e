// JSON written to a FILE as it is computed, in exactly the layout of
// nlohmann's dump(2) (two spaces a level, "key": value, "[]" and "{}" when
// empty), so a summary of 10^6 joints never exists whole in memory. Scalars
// go through nlohmann's own serializer: the same shortest round-trip
// numbers, "null" for a non-finite one, and the same string escapes.
#pragma once

#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace splinelab::cli {

class JsonStream {
public:
    explicit JsonStream(std::FILE* out)
        : file_(std::make_shared<FileOutput>(out)),
          scalars_(file_, ' ', nlohmann::json::error_handler_t::replace) {}

    void begin_object() { open('{'); }
    void end_object() { close('}'); }
    void begin_array() { open('['); }
    void end_array() { close(']'); }

    // Inside an object, before each member's value. Names are the CLI's own
    // ASCII field names, so they need no escapes.
    void key(const char* name) {
        next_item();
        write("\"");
        write(name);
        write("\": ");
        after_key_ = true;
    }

    // A number, bool or string.
    template <class T>
    void value(const T& v) {
        next_item();
        scalars_.dump(nlohmann::ordered_json(v), false, false, 0);
    }

    template <class T>
    void member(const char* name, const T& v) {
        key(name);
        value(v);
    }

    void write(const char* text) { file_->write_characters(text, std::char_traits<char>::length(text)); }

private:
    struct FileOutput final : nlohmann::detail::output_adapter_protocol<char> {
        explicit FileOutput(std::FILE* f) : file(f) {}
        void write_character(char c) override { std::fputc(c, file); }
        void write_characters(const char* s, std::size_t n) override { std::fwrite(s, 1, n, file); }
        std::FILE* file;
    };

    // Before a value or a key: the separator from the previous item and the
    // item's own line, unless the value follows its key.
    void next_item() {
        if (after_key_) {
            after_key_ = false;
            return;
        }
        if (open_.empty()) return;
        write(open_.back() ? ",\n" : "\n");
        open_.back() = true;
        indent(open_.size());
    }
    void open(char bracket) {
        next_item();
        file_->write_character(bracket);
        open_.push_back(false);
    }
    void close(char bracket) {
        const bool had_items = open_.back();
        open_.pop_back();
        if (had_items) {
            file_->write_character('\n');
            indent(open_.size());
        }
        file_->write_character(bracket);
    }
    void indent(std::size_t depth) {
        for (std::size_t i = 0; i < depth; ++i) write("  ");
    }

    std::shared_ptr<FileOutput> file_;
    nlohmann::detail::serializer<nlohmann::ordered_json> scalars_;
    std::vector<bool> open_;  // per open container: has it an item yet
    bool after_key_ = false;
};

}  // namespace splinelab::cli
