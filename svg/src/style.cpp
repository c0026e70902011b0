// Lengths, transform lists, number lists and CSS declarations.

#include "style.h"

#include <cmath>
#include <numbers>

#include "number_parser.h"

namespace vellum::detail {
namespace {

std::string ascii_lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) {
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    }
    return out;
}

double deg_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }

}  // namespace

std::optional<Length> parse_length(std::string_view text) {
    NumberScanner s(trim(text));
    const std::optional<double> v = s.number();
    if (!v || !std::isfinite(*v)) return std::nullopt;
    const std::string unit = ascii_lower(s.rest());
    struct UnitName {
        std::string_view name;
        LengthUnit unit;
    };
    static constexpr UnitName kUnits[] = {
        {"", LengthUnit::kNone},     {"px", LengthUnit::kPx},     {"pt", LengthUnit::kPt},
        {"pc", LengthUnit::kPc},     {"mm", LengthUnit::kMm},     {"cm", LengthUnit::kCm},
        {"in", LengthUnit::kIn},     {"q", LengthUnit::kQ},       {"em", LengthUnit::kEm},
        {"ex", LengthUnit::kEx},     {"%", LengthUnit::kPercent}, {"vw", LengthUnit::kVw},
        {"vh", LengthUnit::kVh},     {"vi", LengthUnit::kVw},     {"vb", LengthUnit::kVh},
        {"vmin", LengthUnit::kVmin}, {"vmax", LengthUnit::kVmax},
    };
    // vi and vb are the inline and block axes: width and height in horizontal writing modes.
    for (const UnitName& u : kUnits) {
        if (unit == u.name) return Length{*v, u.unit};
    }
    return std::nullopt;
}

double resolve_length(const Length& length, LengthAxis axis, const LengthContext& context) {
    // Absolute units at CSS's 96 px per inch.
    const double v = length.value;
    const double w = context.viewport_width;
    const double h = context.viewport_height;
    switch (length.unit) {
        case LengthUnit::kNone:
        case LengthUnit::kPx:
            return v;
        case LengthUnit::kPt:
            return v * 96.0 / 72.0;
        case LengthUnit::kPc:
            return v * 96.0 / 6.0;
        case LengthUnit::kMm:
            return v * 96.0 / 25.4;
        case LengthUnit::kCm:
            return v * 96.0 / 2.54;
        case LengthUnit::kIn:
            return v * 96.0;
        case LengthUnit::kQ:
            return v * 96.0 / 101.6;
        case LengthUnit::kEm:
            return v * context.font_size;
        case LengthUnit::kEx:
            return v * context.font_size / 2.0;
        case LengthUnit::kVw:
            return v * w / 100.0;
        case LengthUnit::kVh:
            return v * h / 100.0;
        case LengthUnit::kVmin:
            return v * std::min(w, h) / 100.0;
        case LengthUnit::kVmax:
            return v * std::max(w, h) / 100.0;
        case LengthUnit::kPercent:
            switch (axis) {
                case LengthAxis::kX:
                    return v * w / 100.0;
                case LengthAxis::kY:
                    return v * h / 100.0;
                case LengthAxis::kOther:
                    return v * std::sqrt((w * w + h * h) / 2.0) / 100.0;
            }
    }
    return v;
}

std::optional<Transform> parse_transform(std::string_view text) {
    NumberScanner s(text);
    Transform result;
    s.skip_ws();
    while (!s.at_end()) {
        // The function name.
        std::size_t len = 0;
        const std::string_view rest = s.rest();
        while (len < rest.size() &&
               ((rest[len] >= 'a' && rest[len] <= 'z') || (rest[len] >= 'A' && rest[len] <= 'Z'))) {
            ++len;
        }
        const std::string_view name = rest.substr(0, len);
        s.advance(len);
        s.skip_ws();
        if (!s.consume('(')) return std::nullopt;
        double a[6] = {};
        int n = 0;
        s.skip_ws();
        while (!s.at_end() && s.peek() != ')') {
            if (n == 6) return std::nullopt;
            const std::optional<double> v = s.number();
            if (!v || !std::isfinite(*v)) return std::nullopt;
            a[n++] = *v;
            s.skip_comma_ws();
        }
        if (!s.consume(')')) return std::nullopt;
        Transform t;
        if (name == "matrix" && n == 6) {
            t = Transform(a[0], a[1], a[2], a[3], a[4], a[5]);
        } else if (name == "translate" && (n == 1 || n == 2)) {
            t = Transform::translate(a[0], n == 2 ? a[1] : 0.0);
        } else if (name == "scale" && (n == 1 || n == 2)) {
            t = Transform::scale(a[0], n == 2 ? a[1] : a[0]);
        } else if (name == "rotate" && n == 1) {
            t = Transform::rotate(deg_to_rad(a[0]));
        } else if (name == "rotate" && n == 3) {
            t = Transform::rotate(deg_to_rad(a[0]), a[1], a[2]);
        } else if (name == "skewX" && n == 1) {
            t = Transform::skew_x(deg_to_rad(a[0]));
        } else if (name == "skewY" && n == 1) {
            t = Transform::skew_y(deg_to_rad(a[0]));
        } else {
            return std::nullopt;
        }
        result = result * t;
        s.skip_comma_ws();
    }
    return result;
}

std::pair<std::vector<double>, bool> parse_number_list(std::string_view text) {
    NumberScanner s(text);
    std::vector<double> out;
    s.skip_ws();
    while (!s.at_end()) {
        const std::optional<double> v = s.number();
        if (!v || !std::isfinite(*v)) return {std::move(out), false};
        out.push_back(*v);
        s.skip_comma_ws();
    }
    return {std::move(out), true};
}

std::vector<Declaration> parse_declarations(std::string_view text) {
    // Strip comments first: they may sit anywhere, even inside a value ("fill:/**/green").
    std::string clean;
    clean.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '/' && i + 1 < text.size() && text[i + 1] == '*') {
            const std::size_t end = text.find("*/", i + 2);
            if (end == std::string_view::npos) break;
            i = end + 1;
            clean.push_back(' ');
            continue;
        }
        clean.push_back(text[i]);
    }
    std::vector<Declaration> out;
    std::string_view rest(clean);
    while (!rest.empty()) {
        const std::size_t semi = rest.find(';');
        const std::string_view decl = rest.substr(0, semi);
        rest = semi == std::string_view::npos ? std::string_view() : rest.substr(semi + 1);
        const std::size_t colon = decl.find(':');
        if (colon == std::string_view::npos) continue;
        const std::string_view name = trim(decl.substr(0, colon));
        std::string_view value = trim(decl.substr(colon + 1));
        if (name.empty()) continue;
        bool important = false;
        const std::size_t bang = value.rfind('!');
        if (bang != std::string_view::npos &&
            ascii_lower(trim(value.substr(bang + 1))) == "important") {
            important = true;
            value = trim(value.substr(0, bang));
        }
        out.push_back(Declaration{ascii_lower(name), std::string(value), important});
    }
    return out;
}

}  // namespace vellum::detail
