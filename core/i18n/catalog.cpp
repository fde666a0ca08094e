#include "catalog.hpp"

#include <functional>

#include <nlohmann/json.hpp>

#include "translate.hpp"

namespace splinelab::i18n {
namespace {

using Json = nlohmann::json;

// A catalog comes from our own site, but it is still read as input: a bad
// file leaves the page in English with a message, never aborts it.
constexpr std::size_t kMaxCatalogBytes = 4u << 20;
constexpr std::size_t kPluralTableSize = 200;
constexpr std::size_t kMaxPluralForms = 6;  // gettext's largest rule (Arabic)

Error catalog_error(const std::string& field, const char* text) {
    return make_error(ErrorCode::parse, field, text, {{"field", field}});
}

struct Registry {
    std::vector<std::unique_ptr<Catalog>> kept;
    const Catalog* current = nullptr;
};

Registry& registry() {
    static Registry r;
    return r;
}

}  // namespace

Catalog::Catalog() : plural_table_(kPluralTableSize) {
    for (std::size_t n = 0; n < kPluralTableSize; ++n) plural_table_[n] = n == 1 ? 0 : 1;
}

const std::string* Catalog::find(std::string_view key) const {
    if (messages_.empty()) return nullptr;
    const auto it = messages_.find(std::string(key));
    return it == messages_.end() || !it->is_string() ? nullptr : it->get_ptr<const std::string*>();
}

std::size_t Catalog::plural_index(unsigned long long n) const {
    const unsigned long long at = n < kPluralTableSize ? n : 100 + n % 100;
    return plural_table_[static_cast<std::size_t>(at)];
}

const std::string* Catalog::find_plural(std::string_view key, unsigned long long n) const {
    if (messages_.empty()) return nullptr;
    const auto it = messages_.find(std::string(key));
    const std::size_t form = plural_index(n);
    if (it == messages_.end() || !it->is_array() || form >= it->size()) return nullptr;
    return (*it)[form].get_ptr<const std::string*>();
}

std::string Catalog::all_text() const {
    std::string text;
    for (const Json& value : messages_) {
        if (value.is_string()) text += value.get_ref<const std::string&>();
        for (const Json& form : value.is_array() ? value : Json::array()) text += form.get_ref<const std::string&>();
    }
    return text;
}

Result<Catalog> Catalog::parse(std::string_view text) {
    if (text.size() > kMaxCatalogBytes) return catalog_error("", N_("The language catalog is larger than 4 MiB."));
    const Json doc = Json::parse(std::string(text), nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) return catalog_error("", N_("The language catalog is not a JSON object."));
    if (doc.value("format", "") != "splinelab-catalog" || !doc.contains("version") || doc["version"] != 1)
        return catalog_error("format", N_("The language catalog is not a version 1 Spline Lab catalog."));
    Catalog c;
    c.fingerprint_ = std::hash<std::string_view>()(text);
    for (const char* key : {"locale", "name"})
        if (!doc.contains(key) || !doc[key].is_string() || doc[key].get<std::string>().empty())
            return catalog_error(key, N_("The language catalog's \"{field}\" must be a non-empty text."));
    c.locale_ = doc["locale"].get<std::string>();
    c.name_ = doc["name"].get<std::string>();
    const Json& plural = doc.contains("plural") ? doc["plural"] : Json();
    if (!plural.is_array() || plural.size() != kPluralTableSize)
        return catalog_error("plural", N_("The language catalog's \"{field}\" must list the form for n = 0 to 199."));
    for (std::size_t n = 0; n < kPluralTableSize; ++n) {
        if (!plural[n].is_number_unsigned() || plural[n].get<unsigned>() >= kMaxPluralForms)
            return catalog_error("plural", N_("The language catalog's \"{field}\" has a form index out of range."));
        c.plural_table_[n] = static_cast<unsigned char>(plural[n].get<unsigned>());
    }
    const Json& messages = doc.contains("messages") ? doc["messages"] : Json();
    if (!messages.is_object()) return catalog_error("messages", N_("The language catalog's \"{field}\" must be an object."));
    for (const Json& value : messages) {
        if (value.is_string()) continue;
        if (!value.is_array() || value.empty() || value.size() > kMaxPluralForms)
            return catalog_error("messages", N_("Each message of the language catalog must be a text or a list of plural forms."));
        for (const Json& f : value)
            if (!f.is_string()) return catalog_error("messages", N_("A plural form in the language catalog is not a text."));
    }
    c.messages_ = messages;
    return c;
}

void install(Catalog catalog) {
    Registry& r = registry();
    for (const auto& kept : r.kept)
        if (kept->fingerprint() == catalog.fingerprint() && kept->locale() == catalog.locale()) {
            r.current = kept.get();
            return;
        }
    r.kept.push_back(std::make_unique<Catalog>(std::move(catalog)));
    r.current = r.kept.back().get();
}

const Catalog& active() {
    static const Catalog english;
    const Catalog* c = registry().current;
    return c ? *c : english;
}

std::string context_key(std::string_view context, std::string_view msgid) {
    std::string key(context);
    key += '\x04';
    key += msgid;
    return key;
}

}  // namespace splinelab::i18n
