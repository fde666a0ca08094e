#include "translate.hpp"

#include <vector>

#include "catalog.hpp"
#include "math/message.hpp"

namespace splinelab::i18n {

const char* tr(const char* msgid) {
    const std::string* found = active().find(msgid);
    return found ? found->c_str() : msgid;
}

std::string tr(const std::string& msgid) {
    const std::string* found = active().find(msgid);
    return found ? *found : msgid;
}

const char* trc(const char* context, const char* msgid) {
    const std::string* found = active().find(context_key(context, msgid));
    return found ? found->c_str() : msgid;
}

std::string trc(const char* context, const std::string& msgid) {
    const std::string* found = active().find(context_key(context, msgid));
    return found ? *found : msgid;
}

const char* trn(const char* singular, const char* plural, unsigned long long n) {
    const std::string* found = active().find_plural(singular, n);
    return found ? found->c_str() : (n == 1 ? singular : plural);
}

const char* trcn(const char* context, const char* singular, const char* plural, unsigned long long n) {
    const std::string* found = active().find_plural(context_key(context, singular), n);
    return found ? found->c_str() : (n == 1 ? singular : plural);
}

std::string format(std::string_view text, std::initializer_list<Arg> args) {
    MessageArgs values;
    values.reserve(args.size());
    for (const Arg& a : args) values.push_back({a.name, a.value});
    return fill_template(text, values);
}

}  // namespace splinelab::i18n
