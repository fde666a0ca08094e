// A locale's messages, read from the JSON catalog that the build makes of
// its PO file (scripts/i18n/po_to_catalog.mjs): the page's script and the
// module read the same file, fetched once and cached.
//
//   {"format": "splinelab-catalog", "version": 1, "locale": "ko",
//    "name": "한국어", "plural": [0, 0, ...],          // form index for n = 0..199
//    "messages": {"msgid": "msgstr", "ctx\u0004msgid": "…",
//                 "singular": ["form 0", "form 1", …]}}
//
// The plural rule comes as a table, worked out at build time from the PO
// header's formula, so no formula is evaluated at run time: n ≥ 200 uses
// the entry for 100 + n mod 100, which holds for every rule in gettext's
// table (they look at n, n mod 10 and n mod 100).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "math/result.hpp"

namespace splinelab::i18n {

class Catalog {
public:
    // English: no messages, English plural rule.
    Catalog();

    const std::string& locale() const { return locale_; }  // BCP 47, "ko"
    const std::string& name() const { return name_; }      // in its own language
    // nullptr when the catalog has no translation.
    const std::string* find(std::string_view key) const;
    const std::string* find_plural(std::string_view key, unsigned long long n) const;
    std::size_t plural_index(unsigned long long n) const;
    std::size_t size() const { return messages_.size(); }
    // Every translated text, for the font's glyph ranges.
    std::string all_text() const;

    static Result<Catalog> parse(std::string_view json);
    // Tells catalogs apart without comparing them: a hash of the text read.
    std::size_t fingerprint() const { return fingerprint_; }

private:
    std::size_t fingerprint_ = 0;
    std::string locale_ = "en", name_ = "English";
    std::vector<unsigned char> plural_table_;
    // The catalog's "messages" object as read: nlohmann's own map, so the
    // page's module carries no second hash table for it.
    nlohmann::json messages_ = nlohmann::json::object();
};

// The catalog tr() reads. Installing one keeps every catalog installed
// before alive, so pointers tr() returned stay valid; installing the same
// catalog again (the same text) reuses the kept one.
void install(Catalog catalog);
const Catalog& active();
inline const std::string& active_locale() { return active().locale(); }

// The key of a message with a context, as gettext writes it: ctx \x04 id.
std::string context_key(std::string_view context, std::string_view msgid);

}  // namespace splinelab::i18n
