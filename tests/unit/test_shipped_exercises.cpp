// Every shipped exercise (exercises/*.json): it reads, its solution passes,
// its start fails and each typical mistake fails its goals with that goal's
// feedback, on 100 seeds when it is varied. A checksum over the variants of
// 100 seeds, compared with a constant, makes unit-native and unit-wasm agree
// on every drawn value and every resolved number, bit for bit.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "exercise/grading.hpp"
#include "exercise_fixtures.hpp"

using namespace splinelab;
using namespace splinelab::exercise;

namespace {

std::vector<std::filesystem::path> shipped_files() {
    std::vector<std::filesystem::path> files;
    const std::filesystem::path dir(SPLINELAB_EXERCISES_DIR);
    if (!std::filesystem::is_directory(dir)) return files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.path().extension() == ".json" && entry.path().filename() != "sets.json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// FNV-1a 64 over bytes: the numbers by their IEEE-754 bit patterns, so a
// difference in the last bit between two builds changes the sum.
struct Checksum {
    std::uint64_t h = 0xCBF29CE484222325ull;
    void bytes(const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) {
            h ^= p[i];
            h *= 0x100000001B3ull;
        }
    }
    void number(double v) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &v, sizeof bits);
        bytes(&bits, sizeof bits);
    }
    void text(const std::string& s) { bytes(s.data(), s.size()); }
    void json(const Json& v) {
        if (v.is_number()) return number(v.get<double>());
        if (v.is_string()) return text(v.get<std::string>());
        if (v.is_array())
            for (const auto& item : v) json(item);
        if (v.is_object())
            for (auto it = v.begin(); it != v.end(); ++it) {
                text(it.key());
                json(it.value());
            }
    }
    void variant(const Variant& v) {
        for (const auto& value : v.values) number(value.second);
        json(v.start);
        json(v.solution);
        text(v.exercise.prompt);
        for (const auto& g : v.exercise.goals) json(g.check);
        for (const auto& q : v.exercise.questions) json(q.answer);
        for (const auto& m : v.exercise.mistakes) json(m.state);
    }
};

std::uint64_t checksum_of(const Exercise& ex) {
    Checksum sum;
    for (std::uint64_t seed = 0; seed < 100; ++seed) {
        auto v = make_variant(ex, seed);
        REQUIRE_MESSAGE(v.ok(), v.error());
        sum.variant(v.value());
    }
    return sum.h;
}

// The mistake graded: each goal it names fails, and says the goal's own fail text.
void check_mistakes(const Variant& v) {
    for (const auto& mistake : v.exercise.mistakes) {
        auto report = grade(v, merge_fields(v.start, mistake.state), {});
        REQUIRE_MESSAGE(report.ok(), report.error());
        for (const auto& id : mistake.fails)
            for (std::size_t i = 0; i < report->goals.size(); ++i) {
                if (report->goals[i].id != id) continue;
                CAPTURE(id);
                CHECK(!report->goals[i].pass);
                CHECK(report->goals[i].feedback.find(v.exercise.goals[i].fail_text) != std::string::npos);
            }
    }
}

}  // namespace

TEST_CASE("every shipped exercise reads and validates, on 100 seeds when it is varied") {
    const auto files = shipped_files();
    for (const auto& path : files) {
        const std::string name = path.filename().string();
        CAPTURE(name);
        auto ex = read_exercise(read_text(path));
        REQUIRE_MESSAGE(ex.ok(), ex.error());
        CHECK(ex->id + ".json" == name);  // the file name is the id, as ?exercise= finds it
        const std::uint64_t seeds = ex->vary.empty() ? 1 : 100;
        for (std::uint64_t seed = 0; seed < seeds; ++seed) {
            auto v = make_variant(ex.value(), seed);
            REQUIRE_MESSAGE(v.ok(), v.error());
            auto valid = validate_variant(v.value());
            REQUIRE_MESSAGE(valid.ok(), valid.error());
            check_mistakes(v.value());
        }
    }
    MESSAGE(files.size(), " shipped exercises");
}

TEST_CASE("exercise variants of 100 seeds are the same in every build, bit for bit") {
    // A fixed exercise, so the check holds whatever is shipped.
    CHECK(checksum_of(test::read_ok(test::kTangentExercise)) == 9458244561926447953ull);

    // The shipped ones. When an exercise is added or changed, this constant
    // changes: take the value from the failure message of a native run, and
    // the wasm run (unit-wasm) must then agree with it.
    Checksum all;
    for (const auto& path : shipped_files()) {
        auto ex = read_exercise(read_text(path));
        REQUIRE_MESSAGE(ex.ok(), ex.error());
        all.text(ex->id);
        const std::uint64_t one = checksum_of(ex.value());
        all.bytes(&one, sizeof one);
    }
    CHECK_MESSAGE(all.h == 1327304418148093311ull, "the shipped exercises' checksum is ", all.h, "ull");
}
