// The parse cost estimate (parse_cost.h): a scanner of XML's lexical structure only as far as
// telling tags, attributes, quoted values, comments, CDATA, processing instructions and the
// DOCTYPE apart. Malformed text is counted as far as it looks like markup: libxml2 reports the
// real error afterwards.

#include "parse_cost.h"

namespace vellum::detail {
namespace {

bool is_name_start(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':' ||
           static_cast<unsigned char>(c) >= 0x80;
}

// Follows quoted values: true when `c` is inside one or opens or closes it (`quote` holds the
// open quote, 0 outside).
bool quoted(char c, char& quote) {
    if (quote != 0) {
        if (c == quote) quote = 0;
        return true;
    }
    if (c == '"' || c == '\'') {
        quote = c;
        return true;
    }
    return false;
}

class Scanner {
  public:
    Scanner(std::string_view text, double limit) : text_(text), limit_(limit) {}

    ParseCost run() {
        cost_.bytes = static_cast<double>(text_.size());
        while (i_ < text_.size() && !over_) {
            if (text_[i_] != '<') {
                advance();
                continue;
            }
            const std::string_view rest = text_.substr(i_);
            if (rest.starts_with("<!--")) {
                skip_past("-->");
            } else if (rest.starts_with("<![CDATA[")) {
                skip_past("]]>");
            } else if (rest.starts_with("<?")) {
                skip_past("?>");
            } else if (rest.starts_with("<!")) {
                skip_doctype();
            } else if (rest.size() > 1 && is_name_start(rest[1])) {
                start_tag();
            } else {
                advance();
            }
        }
        return cost_;
    }

  private:
    void advance() {
        if (text_[i_] == '\n') {
            ++line_;
            line_start_ = i_ + 1;
        }
        ++i_;
    }

    void skip_past(std::string_view end) {
        while (i_ < text_.size() && !text_.substr(i_).starts_with(end)) advance();
        for (std::size_t k = 0; k < end.size() && i_ < text_.size(); ++k) advance();
    }

    // <!DOCTYPE ...>, with an internal subset in brackets (its declarations' quoted strings
    // may hold '>' and ']').
    void skip_doctype() {
        int brackets = 0;
        char quote = 0;
        while (i_ < text_.size()) {
            const char c = text_[i_];
            advance();
            if (quoted(c, quote)) continue;
            if (c == '[') {
                ++brackets;
            } else if (c == ']') {
                --brackets;
            } else if (c == '>' && brackets <= 0) {
                return;
            }
        }
    }

    void start_tag() {
        const SourcePos at{static_cast<int>(line_), static_cast<int>(i_ - line_start_ + 1)};
        ++cost_.elements;
        charge(kBytesPerElement, at);
        advance();  // '<'
        char quote = 0;
        while (i_ < text_.size() && !over_) {
            const char c = text_[i_];
            advance();
            if (quoted(c, quote)) continue;
            if (c == '=') {
                ++cost_.attributes;
                charge(kBytesPerAttribute, at);
            } else if (c == '>' || c == '<') {
                return;
            }
        }
    }

    void charge(double bytes, const SourcePos& at) {
        cost_.bytes += bytes;
        if (limit_ > 0.0 && cost_.bytes > limit_ && !over_) {
            over_ = true;
            cost_.first_over = at;
        }
    }

    std::string_view text_;
    double limit_;
    ParseCost cost_;
    std::size_t i_ = 0;
    std::size_t line_ = 1;
    std::size_t line_start_ = 0;
    bool over_ = false;
};

}  // namespace

ParseCost estimate_parse_cost(std::string_view text, double limit) {
    return Scanner(text, limit).run();
}

}  // namespace vellum::detail
