// The markup pre-scan (markup_scan.h): the XML 1.0 grammar's markup productions (§2.5–2.8,
// §3.1–3.3, §4.2), read once left to right with no backtracking.

#include "markup_scan.h"

#include <algorithm>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "xml.h"

namespace vellum::detail {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool is_name_start(char c) {
    const auto u = static_cast<unsigned char>(c);
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':' || u >= 0x80;
}

bool is_name_char(char c) {
    return is_name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
}

bool starts_with(std::string_view s, std::size_t i, std::string_view prefix) {
    return s.size() - std::min(i, s.size()) >= prefix.size() &&
           s.substr(i, prefix.size()) == prefix;
}

char ascii_upper(char c) { return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c; }

// Encodings in which every byte below 0x80 is the ASCII character (multi-byte sequences use
// bytes from 0x80, or trail bytes from 0x40, never '<', '>', '=', '"', '\'' or '&'), so the
// byte scan reads their markup exactly. UTF-16 is handled by transcoding.
bool ascii_compatible(std::string_view encoding) {
    std::string e;
    for (const char c : encoding) e.push_back(ascii_upper(c));
    static constexpr std::string_view kExact[] = {
        "UTF-8",  "UTF8", "US-ASCII", "ASCII", "SHIFT_JIS", "SHIFT-JIS", "SJIS",
        "GB2312", "GBK",  "GB18030",  "BIG5",  "TIS-620",   "UTF-16",    "UTF16",
    };
    static constexpr std::string_view kPrefixes[] = {
        "ISO-8859-", "ISO8859-", "ISO_8859-", "ISO-LATIN-", "LATIN",
        "WINDOWS-",  "CP125",    "EUC-",      "KOI8-",
    };
    if (std::find(std::begin(kExact), std::end(kExact), e) != std::end(kExact)) return true;
    return std::any_of(std::begin(kPrefixes), std::end(kPrefixes),
                       [&](std::string_view p) { return e.rfind(p, 0) == 0; });
}

// UTF-16 (big- or little-endian) as UTF-8; unpaired surrogates become U+FFFD.
std::string utf16_to_utf8(std::string_view text, bool big_endian) {
    std::string out;
    out.reserve(text.size() / 2);
    const auto unit = [&](std::size_t i) {
        const auto a = static_cast<unsigned char>(text[i]);
        const auto b = static_cast<unsigned char>(text[i + 1]);
        return big_endian ? (unsigned{a} << 8) | b : (unsigned{b} << 8) | a;
    };
    for (std::size_t i = 0; i + 1 < text.size(); i += 2) {
        unsigned long cp = unit(i);
        if (cp >= 0xD800 && cp < 0xDC00 && i + 3 < text.size()) {
            const unsigned low = unit(i + 2);
            if (low >= 0xDC00 && low < 0xE000) {
                cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
                i += 2;
            } else {
                cp = 0xFFFD;
            }
        } else if (cp >= 0xD800 && cp < 0xE000) {
            cp = 0xFFFD;
        }
        xml::append_utf8(out, static_cast<char32_t>(cp));
    }
    return out;
}

// An entity value's replacement text (XML §4.5): character references replaced, once.
std::string replacement_text(std::string_view literal) {
    std::string out;
    out.reserve(literal.size());
    for (std::size_t i = 0; i < literal.size(); ++i) {
        if (literal[i] == '&' && i + 2 < literal.size() && literal[i + 1] == '#') {
            std::size_t j = i + 2;
            const bool hex = literal[j] == 'x';
            if (hex) ++j;
            unsigned long cp = 0;
            const std::size_t digits = j;
            for (; j < literal.size() && cp <= 0x10FFFF; ++j) {
                const char c = literal[j];
                int d = -1;
                if (c >= '0' && c <= '9') d = c - '0';
                if (hex && c >= 'a' && c <= 'f') d = c - 'a' + 10;
                if (hex && c >= 'A' && c <= 'F') d = c - 'A' + 10;
                if (d < 0) break;
                cp = cp * (hex ? 16 : 10) + static_cast<unsigned long>(d);
            }
            if (j > digits && j < literal.size() && literal[j] == ';' && cp <= 0x10FFFF) {
                xml::append_utf8(out, static_cast<char32_t>(cp));
                i = j;
                continue;
            }
        }
        out.push_back(literal[i]);
    }
    return out;
}

class Scanner {
  public:
    Scanner(std::string_view text, const MarkupLimits& limits, bool record_tags)
        : text_(text), limits_(limits), record_tags_(record_tags) {}

    MarkupScan run() {
        out_.parse_bytes = text_.size();
        scan_content(text_, Origin{true, 0});
        if (!record_tags_) out_.tags.clear();
        return std::move(out_);
    }

  private:
    // Where a fragment comes from: the document text (offsets are the document's), or an
    // entity's replacement text (problems are reported at `offset`, its declaration or
    // reference in the document).
    struct Origin {
        bool document = true;
        std::size_t offset = 0;
    };

    // Not well-formed at `at` (an offset in the fragment): libxml2 may parse up to just past
    // it (the document's own text), or up to the entity's declaration or reference.
    bool bad(const Origin& origin, std::size_t at) {
        const std::size_t where = origin.document ? at : origin.offset;
        if (!stopped()) out_.parse_bytes = std::min(text_.size(), where + 1);
        return false;
    }
    bool refuse(const Origin& origin, std::size_t at, std::string message) {
        if (!stopped())
            out_.refusal =
                MarkupScan::Refusal{origin.document ? at : origin.offset, std::move(message)};
        return false;
    }
    bool stopped() const { return out_.refusal || out_.parse_bytes != text_.size(); }

    static std::size_t skip_space(std::string_view s, std::size_t i) {
        while (i < s.size() && is_space(s[i])) ++i;
        return i;
    }
    static std::size_t skip_name(std::string_view s, std::size_t i) {
        if (i >= s.size() || !is_name_start(s[i])) return i;
        while (i < s.size() && is_name_char(s[i])) ++i;
        return i;
    }

    // The length of the comment, processing instruction or (where `cdata`) CDATA section
    // opening at s[i], whose text is not markup: 0 when none opens there, npos when unclosed.
    static std::size_t opaque_length(std::string_view s, std::size_t i, bool cdata) {
        struct Delimiters {
            std::string_view open;
            std::string_view close;
        };
        static constexpr Delimiters kKinds[] = {
            {"<!--", "-->"}, {"<?", "?>"}, {"<![CDATA[", "]]>"}};
        for (const Delimiters& k : kKinds) {
            if (!starts_with(s, i, k.open) || (!cdata && k.open == "<![CDATA[")) continue;
            const std::size_t e = s.find(k.close, i + k.open.size());
            return e == std::string_view::npos ? e : e + k.close.size() - i;
        }
        return 0;
    }

    // Content (XML §3.1): text, references, and markup. True when the fragment ended cleanly.
    bool scan_content(std::string_view s, const Origin& origin) {
        std::size_t i = 0;
        while (true) {
            i = s.find_first_of(origin.document ? "<&" : "<", i);
            if (i == std::string_view::npos) return true;
            if (s[i] == '&') {
                if (!text_reference(s, i, origin)) return false;
                continue;
            }
            if (const std::size_t n = opaque_length(s, i, true); n != 0) {
                if (n == std::string_view::npos) return bad(origin, s.size());
                i += n;
            } else if (starts_with(s, i, "<!DOCTYPE")) {
                // Only the document's prolog may hold one.
                if (!origin.document || seen_element_ || seen_doctype_) return bad(origin, i);
                seen_doctype_ = true;
                if (!doctype(s, i)) return false;
            } else if (starts_with(s, i, "</")) {
                std::size_t j = skip_name(s, i + 2);
                if (j == i + 2) return bad(origin, j);
                j = skip_space(s, j);
                if (j >= s.size() || s[j] != '>') return bad(origin, j);
                if (origin.document && !open_namespaces_.empty()) {
                    in_scope_namespaces_ -= open_namespaces_.back();
                    open_namespaces_.pop_back();
                }
                i = j + 1;
            } else if (!start_tag(s, i, origin)) {
                return false;
            }
        }
    }

    // A reference in the document's character data at s[i] == '&'; `i` moves past it.
    bool text_reference(std::string_view s, std::size_t& i, const Origin& origin) {
        const std::size_t name_end = skip_name(s, i + 1);
        const std::string_view name = s.substr(i + 1, name_end - i - 1);
        const std::size_t at = i;
        i = name_end > i + 1 ? name_end : i + 1;  // character references: '#' is no name
        if (name.empty() || name_end >= s.size() || s[name_end] != ';') return true;
        text_references_ += weight(name, 0);
        if (text_references_ > limits_.max_text_references) {
            return refuse(origin, at,
                          "more than " + std::to_string(limits_.max_text_references) +
                              " entity references in text (limit)");
        }
        return true;
    }

    // The references one reference to entity `name` makes: itself, and those of its
    // replacement text, recursively (libxml2 refuses nesting past 40); saturating past the
    // limit. The five predefined entities are character references.
    std::size_t weight(std::string_view name, int depth) {
        static constexpr std::string_view kPredefined[] = {"lt", "gt", "amp", "apos", "quot"};
        if (std::find(std::begin(kPredefined), std::end(kPredefined), name) !=
            std::end(kPredefined)) {
            return 0;
        }
        const std::size_t past = limits_.max_text_references + 1;
        const auto text = general_texts_.find(name);
        if (text == general_texts_.end()) return 1;
        if (const auto known = weights_.find(name); known != weights_.end()) return known->second;
        if (depth > 40) return past;
        std::size_t w = 1;
        const std::string_view t = text->second;
        for (std::size_t i = t.find('&'); i != std::string_view::npos && w < past;
             i = t.find('&', i + 1)) {
            const std::size_t end = skip_name(t, i + 1);
            if (end > i + 1 && end < t.size() && t[end] == ';') {
                w = std::min(past, w + weight(t.substr(i + 1, end - i - 1), depth + 1));
            }
        }
        weights_.emplace(std::string(name), w);
        return w;
    }

    // A start or empty-element tag at s[i] == '<' (XML §3.1); `i` moves past it.
    bool start_tag(std::string_view s, std::size_t& i, const Origin& origin) {
        std::size_t j = skip_name(s, i + 1);
        if (j == i + 1) return bad(origin, j);
        const std::string_view name = s.substr(i + 1, j - i - 1);
        std::size_t attributes = 0;
        std::size_t namespaces = 0;
        bool open = true;
        while (true) {
            const std::size_t before = j;
            j = skip_space(s, j);
            if (j >= s.size()) return bad(origin, s.size());
            if (s[j] == '>') {
                ++j;
                break;
            }
            if (s[j] == '/') {
                if (j + 1 >= s.size() || s[j + 1] != '>') return bad(origin, j + 1);
                j += 2;
                open = false;
                break;
            }
            // Attribute: S Name S? '=' S? AttValue, the value holding no '<' (§3.1, §2.3).
            if (j == before) return bad(origin, j);
            const std::size_t name_end = skip_name(s, j);
            if (name_end == j) return bad(origin, j);
            const std::string_view attribute = s.substr(j, name_end - j);
            j = skip_space(s, name_end);
            if (j >= s.size() || s[j] != '=') return bad(origin, j);
            j = skip_space(s, j + 1);
            if (j >= s.size() || (s[j] != '"' && s[j] != '\'')) return bad(origin, j);
            const char quote[] = {s[j], '<', '\0'};
            const std::size_t close = s.find_first_of(quote, j + 1);
            if (close == std::string_view::npos) return bad(origin, s.size());
            if (s[close] == '<') return bad(origin, close);
            j = close + 1;
            ++attributes;
            if (attribute == "xmlns" || attribute.substr(0, 6) == "xmlns:") ++namespaces;
        }
        const std::size_t begin = i;
        i = j;
        if (!defaults_.empty()) {
            const auto it = defaults_.find(name);
            if (it != defaults_.end()) attributes += it->second;
        }
        if (attributes > limits_.max_attributes_per_element) {
            return refuse(origin, begin,
                          "an element with more than " +
                              std::to_string(limits_.max_attributes_per_element) +
                              " attributes (limit)");
        }
        if (!origin.document) return true;
        seen_element_ = true;
        total_attributes_ += attributes;
        if (total_attributes_ > limits_.max_attributes) {
            return refuse(origin, begin,
                          "the document has more than " + std::to_string(limits_.max_attributes) +
                              " attributes (limit)");
        }
        if (++elements_ > limits_.max_elements) {
            return refuse(origin, begin,
                          "the document has more than " + std::to_string(limits_.max_elements) +
                              " elements (limit)");
        }
        if (in_scope_namespaces_ + namespaces > limits_.max_namespaces_in_scope) {
            return refuse(origin, begin,
                          "more than " + std::to_string(limits_.max_namespaces_in_scope) +
                              " namespace declarations in scope (limit)");
        }
        if (open) {
            in_scope_namespaces_ += namespaces;
            open_namespaces_.push_back(namespaces);
        }
        out_.tags.push_back(StartTag{begin, j, name});
        return true;
    }

    // doctypedecl (XML §2.8) at s[i]; `i` moves past its '>'.
    bool doctype(std::string_view s, std::size_t& i) {
        const Origin origin{true, 0};
        std::size_t j = i + 9;
        if (j >= s.size() || !is_space(s[j])) return bad(origin, j);
        j = skip_space(s, j);
        const std::size_t name_end = skip_name(s, j);
        if (name_end == j) return bad(origin, j);
        j = name_end;
        while (true) {
            j = skip_space(s, j);
            if (j >= s.size()) return bad(origin, s.size());
            const char c = s[j];
            if (c == '>') {
                i = j + 1;
                for (const auto& [value, at] : pending_entities_) {
                    if (!scan_content(value, Origin{false, at})) return false;
                }
                pending_entities_.clear();
                return true;
            }
            if (c == '"' || c == '\'') {
                const std::size_t e = s.find(c, j + 1);
                if (e == std::string_view::npos) return bad(origin, s.size());
                j = e + 1;
            } else if (c == '[') {
                if (!internal_subset(s, j, origin)) return false;
                if (j >= s.size() || s[j] != ']') return bad(origin, j);
                ++j;
            } else if (is_name_start(c)) {
                j = skip_name(s, j);  // SYSTEM, PUBLIC
            } else {
                return bad(origin, j);
            }
        }
    }

    // intSubset (XML §2.8) from s[j] == '[' (or the start of a parameter entity's text,
    // j == npos meaning 0); `j` stops at the closing ']' (or the fragment's end).
    bool internal_subset(std::string_view s, std::size_t& j, const Origin& origin) {
        j = origin.document ? j + 1 : 0;
        while (true) {
            j = skip_space(s, j);
            if (j >= s.size()) return origin.document ? bad(origin, s.size()) : true;
            if (s[j] == ']' && origin.document) return true;
            if (s[j] == '%') {
                const std::size_t name_end = skip_name(s, j + 1);
                if (name_end == j + 1 || name_end >= s.size() || s[name_end] != ';') {
                    return bad(origin, name_end);
                }
                // A reference inside a parameter entity's text would be one inside a
                // declaration (the entity value it came from), which libxml2 refuses.
                if (!origin.document) return bad(origin, j);
                if (!parameter_reference(s.substr(j + 1, name_end - j - 1), j)) return false;
                j = name_end + 1;
            } else if (const std::size_t n = opaque_length(s, j, false); n != 0) {
                if (n == std::string_view::npos) return bad(origin, s.size());
                j += n;
            } else if (starts_with(s, j, "<!ENTITY") || starts_with(s, j, "<!ATTLIST") ||
                       starts_with(s, j, "<!ELEMENT") || starts_with(s, j, "<!NOTATION")) {
                if (!declaration(s, j, origin)) return false;
            } else {
                return bad(origin, j);
            }
        }
    }

    // A markup declaration at s[j] == '<' up to its '>', quoted literals skipped; `j` moves
    // past it. ENTITY declarations record their value, ATTLIST ones count their defaults.
    bool declaration(std::string_view s, std::size_t& j, const Origin& origin) {
        const bool entity = starts_with(s, j, "<!ENTITY");
        const bool attlist = starts_with(s, j, "<!ATTLIST");
        const std::size_t decl = j;
        j += 2;
        j = skip_name(s, j);  // the keyword
        if (j >= s.size() || !is_space(s[j])) return bad(origin, j);
        j = skip_space(s, j);
        bool parameter = false;
        if (entity && j < s.size() && s[j] == '%') {
            parameter = true;
            if (j + 1 >= s.size() || !is_space(s[j + 1])) return bad(origin, j + 1);
            j = skip_space(s, j + 1);
        }
        const std::size_t name_end = skip_name(s, j);
        if (name_end == j) return bad(origin, j);
        const std::string_view name = s.substr(j, name_end - j);
        j = name_end;
        bool external = false;
        bool has_value = false;
        while (true) {
            if (j >= s.size()) return bad(origin, s.size());
            const char c = s[j];
            if (c == '>') {
                ++j;
                return true;
            }
            if (c == '%' || c == '<') return bad(origin, j);
            if (c == '"' || c == '\'') {
                const std::size_t e = s.find(c, j + 1);
                if (e == std::string_view::npos) return bad(origin, s.size());
                const std::string_view literal = s.substr(j + 1, e - j - 1);
                if (attlist) {
                    // Each quoted string of an ATTLIST is a default value, which libxml2
                    // adds to every start tag of the element that lacks the attribute.
                    ++defaults_[std::string(name)];
                } else if (entity && !external && !has_value) {
                    has_value = true;
                    // A parameter reference inside an entity value (§4.4.5's "PEs in
                    // Internal Subset") is refused by libxml2: stop there too.
                    const std::size_t percent = literal.find('%');
                    if (percent != std::string_view::npos) {
                        return bad(origin, j + 1 + percent);
                    }
                    const std::size_t at = origin.document ? decl : origin.offset;
                    if (!entity_value(name, literal, parameter, at)) return false;
                }
                j = e + 1;
                continue;
            }
            if (entity && is_name_start(c)) {
                const std::size_t e = skip_name(s, j);
                const std::string_view keyword = s.substr(j, e - j);
                if (keyword == "SYSTEM" || keyword == "PUBLIC") external = true;
                j = e;
                continue;
            }
            ++j;
        }
    }

    // An entity's value: a general entity's replacement text is scanned as content now (its
    // start tags are bounded like the document's); a parameter entity's is kept for its
    // references. The first declaration of a name wins (XML §4.2).
    bool entity_value(std::string_view name, std::string_view literal, bool parameter,
                      std::size_t at) {
        if (parameter) {
            parameters_.try_emplace(std::string(name),
                                    Parameter{replacement_text(literal), false, {}});
            return true;
        }
        const auto [it, added] = general_texts_.try_emplace(std::string(name));
        if (added) {
            it->second = replacement_text(literal);
            pending_entities_.emplace_back(it->second, at);
        }
        return true;
    }

    // A parameter-entity reference between declarations: its text is read as declarations
    // once, and what it declares counted at each reference.
    bool parameter_reference(std::string_view name, std::size_t at) {
        const auto it = parameters_.find(std::string(name));
        if (it == parameters_.end()) return true;
        Parameter& p = it->second;
        if (!p.scanned) {
            p.scanned = true;
            std::map<std::string, std::size_t, std::less<>> saved;
            saved.swap(defaults_);
            std::size_t j = 0;
            const bool ok = internal_subset(p.text, j, Origin{false, at});
            p.defaults.swap(defaults_);
            defaults_.swap(saved);
            if (!ok) return false;
        }
        for (const auto& [element, count] : p.defaults) defaults_[element] += count;
        return true;
    }

    struct Parameter {
        std::string text;
        bool scanned = false;
        std::map<std::string, std::size_t, std::less<>> defaults;
    };

    std::string_view text_;
    const MarkupLimits& limits_;
    bool record_tags_;
    MarkupScan out_;
    bool seen_element_ = false;
    bool seen_doctype_ = false;
    std::size_t elements_ = 0;
    std::size_t total_attributes_ = 0;
    std::size_t in_scope_namespaces_ = 0;
    std::vector<std::size_t> open_namespaces_;
    // DTD default attributes by element name (as written, prefix included).
    std::map<std::string, std::size_t, std::less<>> defaults_;
    std::map<std::string, Parameter, std::less<>> parameters_;
    // General entities' replacement texts by name (the first declaration wins), the same
    // texts with the offset of their declaration, scanned once the whole DTD is known (its
    // defaults apply to their tags), each entity's weight and the references counted so far.
    std::map<std::string, std::string, std::less<>> general_texts_;
    std::map<std::string, std::size_t, std::less<>> weights_;
    std::size_t text_references_ = 0;
    std::vector<std::pair<std::string, std::size_t>> pending_entities_;
};

// The encoding the XML declaration names, or empty.
std::string_view declared_encoding(std::string_view text) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    if (text.substr(0, 5) != "<?xml") return {};
    const std::size_t end = text.find("?>");
    const std::string_view decl = text.substr(0, end);
    const std::size_t key = decl.find("encoding");
    if (key == std::string_view::npos) return {};
    std::size_t i = decl.find_first_of("\"'", key);
    if (i == std::string_view::npos) return {};
    const std::size_t close = decl.find(decl[i], i + 1);
    if (close == std::string_view::npos) return {};
    return decl.substr(i + 1, close - i - 1);
}

}  // namespace

std::optional<std::size_t> attribute_offset(std::string_view tag, std::string_view name) {
    std::optional<std::size_t> local;
    std::size_t j = tag.find_first_not_of("<");
    while (j < tag.size() && is_name_char(tag[j])) ++j;
    while (true) {
        while (j < tag.size() && is_space(tag[j])) ++j;
        if (j >= tag.size() || !is_name_start(tag[j])) return local;
        const std::size_t begin = j;
        while (j < tag.size() && is_name_char(tag[j])) ++j;
        const std::string_view attribute = tag.substr(begin, j - begin);
        if (attribute == name) return begin;
        const std::size_t colon = attribute.find(':');
        if (!local && colon != std::string_view::npos && attribute.substr(colon + 1) == name) {
            local = begin;
        }
        const std::size_t quote = tag.find_first_of("\"'", j);
        if (quote == std::string_view::npos) return local;
        const std::size_t close = tag.find(tag[quote], quote + 1);
        if (close == std::string_view::npos) return local;
        j = close + 1;
    }
}

MarkupScan scan_markup(std::string_view text, const MarkupLimits& limits) {
    const auto byte = [&](std::size_t i) {
        return i < text.size() ? static_cast<unsigned char>(text[i]) : 0x100u;
    };
    // XML 1.0 Appendix F's autodetection: 00 00 xx xx and xx xx 00 00 open UTF-32 (UCS-4).
    const bool utf32 = (byte(0) == 0 && byte(1) == 0) || (byte(2) == 0 && byte(3) == 0);
    const bool ebcdic = byte(0) == 0x4C && byte(1) == 0x6F && byte(2) == 0xA7 && byte(3) == 0x94;
    if (utf32 || ebcdic) {
        MarkupScan out;
        out.parse_bytes = text.size();
        out.refusal = MarkupScan::Refusal{0, "documents in UTF-32 or EBCDIC are not read"};
        return out;
    }
    const bool le = (byte(0) == 0xFF && byte(1) == 0xFE) || (byte(0) == 0x3C && byte(1) == 0);
    const bool be = (byte(0) == 0xFE && byte(1) == 0xFF) || (byte(0) == 0 && byte(1) == 0x3C);
    if (le || be) {
        // Offsets into the UTF-8 copy mean nothing in the original: no tags, and a refusal
        // or a markup error is reported at the start (libxml2 parses all or nothing).
        const std::string utf8 = utf16_to_utf8(text, be);
        MarkupScan out = Scanner(utf8, limits, false).run();
        if (out.refusal) out.refusal->offset = 0;
        out.parse_bytes =
            out.parse_bytes == utf8.size() ? text.size() : std::min<std::size_t>(text.size(), 2);
        return out;
    }
    const std::string_view encoding = declared_encoding(text);
    if (!encoding.empty() && !ascii_compatible(encoding)) {
        MarkupScan out;
        out.parse_bytes = text.size();
        out.refusal = MarkupScan::Refusal{
            0, "the encoding '" + std::string(encoding) + "' is not read (not ASCII-compatible)"};
        return out;
    }
    return Scanner(text, limits, true).run();
}

}  // namespace vellum::detail
