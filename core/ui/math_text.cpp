#include "math_text.hpp"

#include <cctype>
#include <cstddef>
#include <utility>

namespace splinelab::ui {
namespace {

// The Unicode forms of the characters a prompt writes after _ or ^. The font
// subset holds them because they are written here (core/CMakeLists.txt).
constexpr std::pair<const char*, const char*> kSubscripts[] = {
    {"0", "₀"}, {"1", "₁"}, {"2", "₂"}, {"3", "₃"}, {"4", "₄"}, {"5", "₅"}, {"6", "₆"}, {"7", "₇"},
    {"8", "₈"}, {"9", "₉"}, {"+", "₊"}, {"−", "₋"}, {"=", "₌"}, {"(", "₍"}, {")", "₎"}, {"a", "ₐ"},
    {"e", "ₑ"}, {"o", "ₒ"}, {"x", "ₓ"}, {"h", "ₕ"}, {"k", "ₖ"}, {"l", "ₗ"}, {"m", "ₘ"}, {"n", "ₙ"},
    {"p", "ₚ"}, {"s", "ₛ"}, {"t", "ₜ"}, {"i", "ᵢ"}, {"j", "ⱼ"}, {"r", "ᵣ"}, {"u", "ᵤ"}, {"v", "ᵥ"},
    {" ", ""},
};
constexpr std::pair<const char*, const char*> kSuperscripts[] = {
    {"0", "⁰"}, {"1", "¹"}, {"2", "²"}, {"3", "³"}, {"4", "⁴"}, {"5", "⁵"}, {"6", "⁶"}, {"7", "⁷"},
    {"8", "⁸"}, {"9", "⁹"}, {"+", "⁺"}, {"−", "⁻"}, {"=", "⁼"}, {"(", "⁽"}, {")", "⁾"}, {"n", "ⁿ"},
    {"i", "ⁱ"}, {"k", "ᵏ"}, {"T", "ᵀ"}, {"′", "′"}, {" ", ""},
};
constexpr std::pair<const char*, const char*> kCommands[] = {
    {"alpha", "α"}, {"beta", "β"}, {"gamma", "γ"}, {"delta", "δ"}, {"epsilon", "ε"}, {"varepsilon", "ε"},
    {"zeta", "ζ"}, {"eta", "η"}, {"theta", "θ"}, {"iota", "ι"}, {"kappa", "κ"}, {"lambda", "λ"},
    {"mu", "μ"}, {"nu", "ν"}, {"xi", "ξ"}, {"pi", "π"}, {"rho", "ρ"}, {"sigma", "σ"}, {"tau", "τ"},
    {"phi", "φ"}, {"varphi", "φ"}, {"chi", "χ"}, {"psi", "ψ"}, {"omega", "ω"}, {"Gamma", "Γ"},
    {"Delta", "Δ"}, {"Theta", "Θ"}, {"Lambda", "Λ"}, {"Pi", "Π"}, {"Sigma", "Σ"}, {"Phi", "Φ"},
    {"Psi", "Ψ"}, {"Omega", "Ω"}, {"cdot", "·"}, {"times", "×"}, {"le", "≤"}, {"leq", "≤"},
    {"ge", "≥"}, {"geq", "≥"}, {"ne", "≠"}, {"neq", "≠"}, {"approx", "≈"}, {"pm", "±"},
    {"infty", "∞"}, {"in", "∈"}, {"to", "→"}, {"rightarrow", "→"}, {"prime", "′"}, {"ldots", "…"},
    {"dots", "…"}, {"sum", "∑"}, {"partial", "∂"}, {"nabla", "∇"}, {"circ", "°"}, {"deg", "°"},
    {"lvert", "|"}, {"rvert", "|"}, {"vert", "|"}, {"lVert", "‖"}, {"rVert", "‖"}, {"|", "‖"},
    {"quad", " "}, {",", " "}, {";", " "}, {":", " "}, {" ", " "}, {"!", ""}, {"left", ""}, {"right", ""},
};

// The length of the UTF-8 character that starts with byte `c`.
std::size_t utf8_length(unsigned char c) { return c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4; }

template <std::size_t N>
const char* lookup(const std::pair<const char*, const char*> (&table)[N], const std::string& key) {
    for (const auto& [from, to] : table)
        if (key == from) return to;
    return nullptr;
}

class MathReader {
public:
    explicit MathReader(const std::string& s) : s_(s) {}

    // The whole span; a '}' without its '{' is kept as written.
    std::string all() {
        std::string out;
        while (at_ < s_.size()) {
            out += sequence();
            if (at_ < s_.size()) out += s_[at_++];
        }
        return out;
    }

private:
    // Converts from the current position to the end or the '}' that ends a group.
    std::string sequence() {
        std::string out;
        while (at_ < s_.size() && s_[at_] != '}') out += item();
        return out;
    }

    // One unit: a command, a group, a script, or one character.
    std::string item() {
        const char c = s_[at_];
        if (c == '\\') return command();
        if (c == '{') return group();
        if (c == '_' || c == '^') {
            ++at_;
            const std::string arg = argument();
            return c == '_' ? script(arg, kSubscripts, c) : script(arg, kSuperscripts, c);
        }
        ++at_;
        if (c == '-') return "−";
        if (c == '\'') return "′";
        const std::size_t n = utf8_length(static_cast<unsigned char>(c));
        std::string out(1, c);
        for (std::size_t k = 1; k < n && at_ < s_.size(); ++k) out += s_[at_++];
        return out;
    }

    std::string group() {
        ++at_;  // '{'
        std::string inside = sequence();
        if (at_ < s_.size()) ++at_;  // '}'
        return inside;
    }

    // What follows _ or ^: a group, a command or one character.
    std::string argument() {
        if (at_ >= s_.size()) return {};
        while (at_ < s_.size() && s_[at_] == ' ') ++at_;
        return at_ < s_.size() && s_[at_] != '}' ? item() : std::string();
    }

    std::string command() {
        ++at_;  // '\'
        if (at_ >= s_.size()) return {};
        std::string name;
        if (std::isalpha(static_cast<unsigned char>(s_[at_])))
            while (at_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[at_]))) name += s_[at_++];
        else name = s_[at_++];
        if (name == "frac") {
            const std::string a = argument(), b = argument();
            return compound(a) + "/" + compound(b);
        }
        if (name == "sqrt") return "√" + compound(argument());
        if (name == "text" || name == "mathrm" || name == "mathbf" || name == "mathit" || name == "operatorname")
            return argument();
        if (const char* symbol = lookup(kCommands, name)) return symbol;
        return name;  // \{ \} \$ \% and unknown commands: their text
    }

    // `text` (already converted) in the script's characters, all or none.
    template <std::size_t N>
    static std::string script(const std::string& text, const std::pair<const char*, const char*> (&table)[N], char mark) {
        if (text.empty()) return std::string(1, mark);
        std::string out;
        for (std::size_t i = 0; i < text.size();) {
            const std::size_t n = utf8_length(static_cast<unsigned char>(text[i]));
            const char* mapped = lookup(table, text.substr(i, n));
            if (!mapped) return text.size() == n ? std::string(1, mark) + text : std::string(1, mark) + "(" + text + ")";
            out += mapped;
            i += n;
        }
        return out;
    }

    // A fraction's part in parentheses when it is more than one symbol.
    static std::string compound(const std::string& part) {
        const bool single = !part.empty() && part.size() == utf8_length(static_cast<unsigned char>(part[0]));
        bool word = !part.empty();
        for (char ch : part) word = word && std::isalnum(static_cast<unsigned char>(ch));
        return single || word ? part : "(" + part + ")";
    }

    const std::string& s_;
    std::size_t at_ = 0;
};

std::string convert_math(const std::string& span) { return MathReader(span).all(); }

}  // namespace

std::string math_text(const std::string& text) {
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        if (text[i] == '\\' && i + 1 < text.size() && text[i + 1] == '$') {
            out += '$';
            i += 2;
            continue;
        }
        if (text[i] != '$') {
            out += text[i++];
            continue;
        }
        // The span's end: the next '$' not escaped; none: the text's end.
        std::size_t end = i + 1;
        while (end < text.size() && !(text[end] == '$' && text[end - 1] != '\\')) ++end;
        out += convert_math(text.substr(i + 1, end - i - 1));
        i = end < text.size() ? end + 1 : end;
    }
    return out;
}

}  // namespace splinelab::ui
