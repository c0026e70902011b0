#include "number_parser.h"

#include <charconv>
#include <cmath>
#include <string>

namespace vellum::detail {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

std::optional<double> NumberScanner::number() {
    std::size_t i = pos_;
    const std::size_t n = s_.size();
    if (i < n && (s_[i] == '+' || s_[i] == '-')) ++i;
    const std::size_t mantissa_start = i;
    while (i < n && is_digit(s_[i])) ++i;
    bool any_digits = i > mantissa_start;
    if (i < n && s_[i] == '.') {
        const std::size_t frac_start = i + 1;
        std::size_t j = frac_start;
        while (j < n && is_digit(s_[j])) ++j;
        // "5." is a number in SVG's grammar; a lone "." is not.
        if (j > frac_start || any_digits) {
            any_digits = any_digits || j > frac_start;
            i = j;
        }
    }
    if (!any_digits) return std::nullopt;
    if (i < n && (s_[i] == 'e' || s_[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < n && (s_[j] == '+' || s_[j] == '-')) ++j;
        if (j < n && is_digit(s_[j])) {
            while (j < n && is_digit(s_[j])) ++j;
            i = j;
        }
    }
    // from_chars rejects a leading '+', so skip it; it also handles huge exponents by
    // returning result_out_of_range, which we map to infinity for the caller to reject.
    std::size_t begin = pos_;
    if (s_[begin] == '+') ++begin;
    double value = 0.0;
    const char* first = s_.data() + begin;
    const char* last = s_.data() + i;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec == std::errc::result_out_of_range) {
        // Overflow or underflow: decide which from the exponent sign.
        const std::string_view text(first, static_cast<std::size_t>(last - first));
        const bool negative_exponent =
            text.find("e-") != std::string_view::npos || text.find("E-") != std::string_view::npos;
        if (negative_exponent) {
            value = 0.0;
        } else {
            value = text.front() == '-' ? -HUGE_VAL : HUGE_VAL;
        }
    } else if (ec != std::errc() || ptr != last) {
        return std::nullopt;
    }
    pos_ = i;
    return value;
}

}  // namespace vellum::detail
