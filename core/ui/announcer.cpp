#include "announcer.hpp"

#include <algorithm>
#include <cmath>

#include "description.hpp"
#include "i18n/translate.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::tr;
using i18n::trc;
using i18n::trn;

void Announcer::say(std::string text, double now, const std::string& subject) {
    if (text.empty()) return;
    // A general remark ("P2, control point, at ...") gives way to what
    // follows it; a sentence about a point or a control waits for its poll.
    pending_.erase(std::remove_if(pending_.begin(), pending_.end(),
                                  [&](const Pending& p) { return p.subject == subject || p.subject.empty(); }),
                   pending_.end());
    // A page that stops polling (a hidden tab) keeps the few newest, not a backlog.
    constexpr std::size_t kMaxPending = 3;
    if (pending_.size() >= kMaxPending) pending_.erase(pending_.begin());
    pending_.push_back({subject, std::move(text)});
    held_.clear();
    last_ = now;
}

void Announcer::replace(std::string text, double now) {
    pending_.clear();
    say(std::move(text), now);
}

void Announcer::add(const std::string& text, double now) {
    if (text.empty()) return;
    if (pending_.empty()) pending_.push_back({{}, text});
    else pending_.back().text += " " + text;
    last_ = now;
}

std::string Announcer::take() {
    std::string out;
    for (const Pending& p : pending_) out += (out.empty() ? "" : " ") + p.text;
    pending_.clear();
    return out;
}

std::string joint_change_sentence(const std::vector<std::string>& before, const std::vector<std::string>& after) {
    if (before.size() != after.size()) {
        const std::size_t n = after.size();
        return n == 0 ? std::string(tr("The curve now has no joints."))
                      : format(trn("The curve now has {count} joint.", "The curve now has {count} joints.", n), {{"count", n}});
    }
    std::string out;
    for (std::size_t i = 0; i < after.size(); ++i)
        if (before[i] != after[i]) {
            if (!out.empty()) out += ' ';
            // TRANSLATORS: {index} numbers the joints from 1; {class} is a continuity class (C2, C1, G1, C0, gap).
            out += format(tr("Joint {index} is now {class}."), {{"index", i + 1}, {"class", after[i]}});
        }
    return out;
}

std::string sentence_start(std::string label) {
    const bool word = label.size() > 1 && label[1] != ' ';
    if (word && label[0] >= 'a' && label[0] <= 'z') label[0] = char(label[0] - 'a' + 'A');
    return label;
}

namespace {

// As many decimals as the control's step shows (at least two for a slider).
int decimals_of(const Control& c) {
    if (c.spec.kind == ControlKind::integer) return 0;
    const ControlRange r = c.current_range();
    const double step = c.spec.step > 0 ? c.spec.step : (r.max - r.min) / 100.0;
    if (step >= 1.0) return 0;
    int d = 2;
    while (d < 6 && step > 0 && step < std::pow(10.0, -d) * 0.999) ++d;
    return d;
}

}  // namespace

std::string control_change_sentence(const Control& c, bool is_parameter) {
    const ControlSpec& s = c.spec;
    const std::string label = control_label(s);
    const std::string name = sentence_start(label);
    const double v = c.get ? c.get() : 0.0;
    // TRANSLATORS: {control} is a control's label, said after it was operated.
    switch (s.kind) {
        case ControlKind::button: return format(tr("{control}."), {{"control", name}});
        case ControlKind::checkbox:
            return format(v != 0.0 ? tr("{control} on.") : tr("{control} off."), {{"control", name}});
        case ControlKind::choice:
        case ControlKind::menu: {
            const long i = std::lround(v);
            const bool valid = i >= 0 && static_cast<std::size_t>(i) < s.choices.size();
            // TRANSLATORS: {choice} is the option now chosen in a list of options.
            return format(tr("{control}: {choice}."),
                          {{"control", name},
                           {"choice", valid ? control_choice(s, static_cast<std::size_t>(i)) : std::string(trc("no choice", "none"))}});
        }
        default: break;
    }
    if (s.kind == ControlKind::integer && s.none && std::lround(v) == std::lround(c.current_range().min))
        return format(tr("{control}: {choice}."), {{"control", name}, {"choice", control_none(s)}});
    const std::string value = spoken_number(v, decimals_of(c));
    // The curve parameter is said as the formula "t = 0.49.".
    if (is_parameter) return format("{control} = {value}.", {{"control", label}, {"value", value}});
    return format(tr("{control} set to {value}."), {{"control", name}, {"value", value}});
}

}  // namespace splinelab::ui
