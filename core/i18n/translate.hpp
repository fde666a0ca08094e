// Translation at the point of display. English is the source language: a
// message's English text is its key (gettext's msgid), so code reads as it
// did, the catalogs (po/*.po) are what translators' tools edit, and a message
// no catalog knows is shown in English instead of going missing.
//
// Every user-visible literal goes through one of these, or is marked with N_
// where it is declared (a control's label, a preset's name) and translated
// where it is shown. scripts/i18n/extract.mjs collects them with xgettext
// (keywords tr, trc:1c,2, trn:1,2, trcn:1c,2,3, N_, NC_:1c,2).
//
// A computed sentence is one whole template with named placeholders,
// format(tr("P{index} moved to ({x}, {y})."), {{"index", 2}, {"x", ...}}),
// never English fragments glued together: word order is the translator's.
// Numbers are formatted by the caller in the page's mathematical notation
// (decimal point, U+2212 minus) in every locale.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

// Marks a literal for extraction where it is stored; translate it when shown.
#define N_(text) text
// The same with a context: only the text is stored, so translate it with
// trc(context, text) where it is shown.
#define NC_(context, text) text

namespace splinelab::i18n {

// The active catalog's translation, or `msgid` itself. The pointer stays
// valid for the life of the process (catalogs, once loaded, are kept).
const char* tr(const char* msgid);
std::string tr(const std::string& msgid);
// With msgctxt, for an English word with two meanings ("Points" the overlay,
// "points" the score).
const char* trc(const char* context, const char* msgid);
std::string trc(const char* context, const std::string& msgid);
// Plural forms: the locale's rule picks the form for n (English: n == 1).
const char* trn(const char* singular, const char* plural, unsigned long long n);
const char* trcn(const char* context, const char* singular, const char* plural, unsigned long long n);

// One named value for format(): text as given, integers in decimal.
struct Arg {
    Arg(const char* n, std::string v) : name(n), value(std::move(v)) {}
    Arg(const char* n, const char* v) : name(n), value(v ? v : "") {}
    Arg(const char* n, std::string_view v) : name(n), value(v) {}
    Arg(const char* n, int v) : name(n), value(std::to_string(v)) {}
    Arg(const char* n, long v) : name(n), value(std::to_string(v)) {}
    Arg(const char* n, long long v) : name(n), value(std::to_string(v)) {}
    Arg(const char* n, unsigned v) : name(n), value(std::to_string(v)) {}
    Arg(const char* n, unsigned long v) : name(n), value(std::to_string(v)) {}
    Arg(const char* n, unsigned long long v) : name(n), value(std::to_string(v)) {}
    Arg(const char*, double) = delete;  // format numbers in the page's notation first
    const char* name;
    std::string value;
};

// Replaces each {name} in `text` by its value; {{ and }} are literal braces.
// A placeholder with no value is left as written, so a translation's typo
// shows instead of vanishing.
std::string format(std::string_view text, std::initializer_list<Arg> args);

}  // namespace splinelab::i18n
