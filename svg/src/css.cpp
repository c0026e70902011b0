// Style sheets: rules, selectors and attribute tests (CSS Syntax 3 §5 in spirit, simplified:
// no escapes, strings only inside attribute selectors).

#include "css.h"

namespace vellum::detail {
namespace {

// Selectors longer than this are dropped: matching is linear in their length and the depth.
constexpr std::size_t kMaxCompounds = 32;

bool is_name_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_' || static_cast<unsigned char>(c) >= 0x80;
}

bool is_css_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

std::string strip_comments(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '/' && i + 1 < text.size() && text[i + 1] == '*') {
            const std::size_t end = text.find("*/", i + 2);
            if (end == std::string_view::npos) break;  // An unclosed comment runs to the end.
            i = end + 1;
            out.push_back(' ');
            continue;
        }
        out.push_back(text[i]);
    }
    return out;
}

// The index just past the block that opens at text[open] == '{', or npos when unclosed.
std::size_t skip_block(std::string_view text, std::size_t open) {
    int depth = 0;
    for (std::size_t i = open; i < text.size(); ++i) {
        if (text[i] == '{') ++depth;
        if (text[i] == '}' && --depth == 0) return i + 1;
    }
    return std::string_view::npos;
}

class SelectorParser {
  public:
    explicit SelectorParser(std::string_view s) : s_(s) {}

    std::optional<Selector> parse() {
        Selector sel;
        std::uint32_t ids = 0;
        std::uint32_t classes = 0;
        std::uint32_t types = 0;
        skip_space();
        auto combinator = CompoundSelector::Combinator::kDescendant;
        while (i_ < s_.size()) {
            CompoundSelector c;
            c.combinator = combinator;
            bool any = false;
            if (peek() == '*') {
                ++i_;
                any = true;
            } else if (is_name_char(peek())) {
                c.type = name();
                ++types;
                any = true;
            }
            while (i_ < s_.size() && !is_css_space(peek()) && peek() != '>') {
                const char ch = s_[i_++];
                if (ch == '#' || ch == '.') {
                    const std::string v = name();
                    if (v.empty()) return std::nullopt;
                    if (ch == '#') {
                        c.tests.push_back({"id", AttributeMatch::kEquals, v});
                        ++ids;
                    } else {
                        c.tests.push_back({"class", AttributeMatch::kIncludes, v});
                        ++classes;
                    }
                } else if (ch == '[') {
                    std::optional<AttributeTest> t = attribute_test();
                    if (!t) return std::nullopt;
                    c.tests.push_back(std::move(*t));
                    ++classes;
                } else if (ch == ':') {
                    if (name() != "first-child") return std::nullopt;  // Unsupported.
                    c.first_child = true;
                    ++classes;
                } else {
                    return std::nullopt;  // "+", "~", "::" and anything else.
                }
                any = true;
            }
            if (!any) return std::nullopt;
            sel.compounds.push_back(std::move(c));
            if (sel.compounds.size() > kMaxCompounds) return std::nullopt;
            const bool had_space = skip_space();
            combinator = CompoundSelector::Combinator::kDescendant;
            if (i_ < s_.size() && peek() == '>') {
                ++i_;
                skip_space();
                combinator = CompoundSelector::Combinator::kChild;
                if (i_ >= s_.size()) return std::nullopt;
            } else if (!had_space && i_ < s_.size()) {
                return std::nullopt;
            }
        }
        if (sel.compounds.empty()) return std::nullopt;
        auto cap = [](std::uint32_t v) { return v > 1023 ? 1023u : v; };
        sel.specificity = (cap(ids) << 20) | (cap(classes) << 10) | cap(types);
        return sel;
    }

  private:
    char peek() const { return s_[i_]; }

    bool skip_space() {
        const std::size_t start = i_;
        while (i_ < s_.size() && is_css_space(s_[i_])) ++i_;
        return i_ != start;
    }

    std::string name() {
        const std::size_t start = i_;
        while (i_ < s_.size() && is_name_char(s_[i_])) ++i_;
        return std::string(s_.substr(start, i_ - start));
    }

    // After "[": name, optional operator and value, "]".
    std::optional<AttributeTest> attribute_test() {
        AttributeTest t;
        skip_space();
        t.name = name();
        if (t.name.empty()) return std::nullopt;
        skip_space();
        if (i_ < s_.size() && peek() == ']') {
            ++i_;
            return t;
        }
        if (i_ >= s_.size()) return std::nullopt;
        const char op = s_[i_];
        if (op == '=') {
            t.match = AttributeMatch::kEquals;
            ++i_;
        } else if (i_ + 1 < s_.size() && s_[i_ + 1] == '=') {
            switch (op) {
                case '~':
                    t.match = AttributeMatch::kIncludes;
                    break;
                case '|':
                    t.match = AttributeMatch::kDashMatch;
                    break;
                case '^':
                    t.match = AttributeMatch::kPrefix;
                    break;
                case '$':
                    t.match = AttributeMatch::kSuffix;
                    break;
                case '*':
                    t.match = AttributeMatch::kSubstring;
                    break;
                default:
                    return std::nullopt;
            }
            i_ += 2;
        } else {
            return std::nullopt;
        }
        skip_space();
        if (i_ < s_.size() && (peek() == '"' || peek() == '\'')) {
            const char quote = s_[i_++];
            const std::size_t end = s_.find(quote, i_);
            if (end == std::string_view::npos) return std::nullopt;
            t.value = std::string(s_.substr(i_, end - i_));
            i_ = end + 1;
        } else {
            t.value = name();
            if (t.value.empty()) return std::nullopt;
        }
        skip_space();
        if (i_ < s_.size() && (peek() == 'i' || peek() == 's')) return std::nullopt;  // Flags.
        if (i_ >= s_.size() || peek() != ']') return std::nullopt;
        ++i_;
        return t;
    }

    std::string_view s_;
    std::size_t i_ = 0;
};

}  // namespace

std::optional<Selector> parse_selector(std::string_view text) {
    // Attribute values may hold spaces and '>' only inside quotes; the parser handles them.
    return SelectorParser(trim(text)).parse();
}

std::vector<CssRule> parse_style_sheet(std::string_view text, std::size_t first_order,
                                       const StyleSheetLimits& limits, bool* truncated) {
    const std::string clean = strip_comments(text);
    const std::string_view s(clean);
    std::vector<CssRule> out;
    std::size_t declarations = 0;
    if (truncated != nullptr) *truncated = false;
    std::size_t order = first_order;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && is_css_space(s[i])) ++i;
        if (i >= s.size()) break;
        // HTML comment tokens are allowed (and ignored) at the top level of a sheet.
        if (s.substr(i, 4) == "<!--") {
            i += 4;
            continue;
        }
        if (s.substr(i, 3) == "-->") {
            i += 3;
            continue;
        }
        if (s[i] == '@') {
            // An at-rule ends at the first ';' or at the end of its block, whichever first.
            std::size_t j = i;
            while (j < s.size() && s[j] != ';' && s[j] != '{') ++j;
            if (j >= s.size()) break;
            i = s[j] == ';' ? j + 1 : skip_block(s, j);
            if (i == std::string_view::npos) break;
            continue;
        }
        const std::size_t open = s.find('{', i);
        if (open == std::string_view::npos) break;
        const std::size_t close = skip_block(s, open);
        const std::string_view prelude = s.substr(i, open - i);
        const std::string_view body =
            s.substr(open + 1, (close == std::string_view::npos ? s.size() : close - 1) - open - 1);
        const std::vector<Declaration> decls = parse_declarations(body);
        // A selector list: one rule per selector, but an invalid one drops the whole list
        // (Selectors 3 §5).
        std::vector<Selector> selectors;
        bool valid = true;
        std::size_t start = 0;
        while (valid && start <= prelude.size()) {
            std::size_t comma = prelude.find(',', start);
            if (comma == std::string_view::npos) comma = prelude.size();
            std::optional<Selector> sel = parse_selector(prelude.substr(start, comma - start));
            if (!sel) {
                valid = false;
            } else {
                selectors.push_back(std::move(*sel));
            }
            start = comma + 1;
        }
        if (valid) {
            for (Selector& sel : selectors) {
                if (out.size() == limits.max_rules ||
                    decls.size() > limits.max_declarations - declarations) {
                    if (truncated != nullptr) *truncated = true;
                    return out;
                }
                declarations += decls.size();
                out.push_back(CssRule{std::move(sel), decls, order++});
            }
        }
        if (close == std::string_view::npos) break;
        i = close;
    }
    return out;
}

bool attribute_test_passes(const AttributeTest& test, std::string_view value) {
    const std::string_view v = test.value;
    switch (test.match) {
        case AttributeMatch::kExists:
            return true;
        case AttributeMatch::kEquals:
            return value == v;
        case AttributeMatch::kIncludes: {
            if (v.empty()) return false;
            std::size_t i = 0;
            while (i < value.size()) {
                while (i < value.size() && is_css_space(value[i])) ++i;
                std::size_t j = i;
                while (j < value.size() && !is_css_space(value[j])) ++j;
                if (j > i && value.substr(i, j - i) == v) return true;
                i = j;
            }
            return false;
        }
        case AttributeMatch::kDashMatch:
            return value == v || (value.size() > v.size() && value.substr(0, v.size()) == v &&
                                  value[v.size()] == '-');
        case AttributeMatch::kPrefix:
            return !v.empty() && value.substr(0, v.size()) == v;
        case AttributeMatch::kSuffix:
            return !v.empty() && value.size() >= v.size() &&
                   value.substr(value.size() - v.size()) == v;
        case AttributeMatch::kSubstring:
            return !v.empty() && value.find(v) != std::string_view::npos;
    }
    return false;
}

}  // namespace vellum::detail
