#pragma once

// A scanner over SVG attribute text: the SVG number grammar (SVG 1.1 §4.2 and the path-data
// "number" production: "1e2", ".5.5" = 0.5 0.5, "-.5-.5"), white space and comma-wsp. Shared
// by path data, points lists, transform lists, lengths and colours. Private to svg/.

#include <cstddef>
#include <optional>
#include <string_view>

namespace vellum::detail {

/// True for the XML white-space characters SVG allows between tokens.
constexpr bool is_svg_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

/// A cursor over attribute text. Never reads past the end.
class NumberScanner {
  public:
    explicit NumberScanner(std::string_view s) : s_(s) {}

    bool at_end() const { return pos_ >= s_.size(); }
    /// The current character; only valid when !at_end().
    char peek() const { return s_[pos_]; }
    void advance(std::size_t n = 1) { pos_ = pos_ + n > s_.size() ? s_.size() : pos_ + n; }
    std::size_t pos() const { return pos_; }
    std::string_view rest() const { return s_.substr(pos_); }

    void skip_ws() {
        while (!at_end() && is_svg_space(peek())) ++pos_;
    }
    /// Skips white space, at most one comma, and white space.
    void skip_comma_ws() {
        skip_ws();
        if (!at_end() && peek() == ',') {
            ++pos_;
            skip_ws();
        }
    }
    /// True (and consumed) when the next character is c.
    bool consume(char c) {
        if (!at_end() && peek() == c) {
            ++pos_;
            return true;
        }
        return false;
    }

    /// Reads a number: sign? (digits ('.' digits?)? | '.' digits) (('e'|'E') sign? digits)?.
    /// The exponent is taken only when digits follow, so "1em" reads 1 and leaves "em". On
    /// failure nothing is consumed. The value may be ±inf for huge exponents; callers check.
    std::optional<double> number();

  private:
    std::string_view s_;
    std::size_t pos_ = 0;
};

}  // namespace vellum::detail
