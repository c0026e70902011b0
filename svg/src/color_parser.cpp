// CSS colour values as SVG uses them: the 147 SVG 1.1 / CSS Color 3 keywords (plus
// "transparent"), #rgb, #rgba, #rrggbb, #rrggbbaa, rgb()/rgba() with numbers or percentages,
// hsl()/hsla(). Out-of-range components clamp, as CSS Color 3 §4.2.1 says.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <string>

#include "number_parser.h"
#include "style.h"

namespace vellum::detail {
namespace {

struct NamedColor {
    std::string_view name;
    std::uint32_t rgb;
};

// Sorted by name for binary search. Values from the SVG 1.1 colour keyword table (§4.4).
constexpr NamedColor kNamedColors[] = {
    {"aliceblue", 0xf0f8ff},
    {"antiquewhite", 0xfaebd7},
    {"aqua", 0x00ffff},
    {"aquamarine", 0x7fffd4},
    {"azure", 0xf0ffff},
    {"beige", 0xf5f5dc},
    {"bisque", 0xffe4c4},
    {"black", 0x000000},
    {"blanchedalmond", 0xffebcd},
    {"blue", 0x0000ff},
    {"blueviolet", 0x8a2be2},
    {"brown", 0xa52a2a},
    {"burlywood", 0xdeb887},
    {"cadetblue", 0x5f9ea0},
    {"chartreuse", 0x7fff00},
    {"chocolate", 0xd2691e},
    {"coral", 0xff7f50},
    {"cornflowerblue", 0x6495ed},
    {"cornsilk", 0xfff8dc},
    {"crimson", 0xdc143c},
    {"cyan", 0x00ffff},
    {"darkblue", 0x00008b},
    {"darkcyan", 0x008b8b},
    {"darkgoldenrod", 0xb8860b},
    {"darkgray", 0xa9a9a9},
    {"darkgreen", 0x006400},
    {"darkgrey", 0xa9a9a9},
    {"darkkhaki", 0xbdb76b},
    {"darkmagenta", 0x8b008b},
    {"darkolivegreen", 0x556b2f},
    {"darkorange", 0xff8c00},
    {"darkorchid", 0x9932cc},
    {"darkred", 0x8b0000},
    {"darksalmon", 0xe9967a},
    {"darkseagreen", 0x8fbc8f},
    {"darkslateblue", 0x483d8b},
    {"darkslategray", 0x2f4f4f},
    {"darkslategrey", 0x2f4f4f},
    {"darkturquoise", 0x00ced1},
    {"darkviolet", 0x9400d3},
    {"deeppink", 0xff1493},
    {"deepskyblue", 0x00bfff},
    {"dimgray", 0x696969},
    {"dimgrey", 0x696969},
    {"dodgerblue", 0x1e90ff},
    {"firebrick", 0xb22222},
    {"floralwhite", 0xfffaf0},
    {"forestgreen", 0x228b22},
    {"fuchsia", 0xff00ff},
    {"gainsboro", 0xdcdcdc},
    {"ghostwhite", 0xf8f8ff},
    {"gold", 0xffd700},
    {"goldenrod", 0xdaa520},
    {"gray", 0x808080},
    {"green", 0x008000},
    {"greenyellow", 0xadff2f},
    {"grey", 0x808080},
    {"honeydew", 0xf0fff0},
    {"hotpink", 0xff69b4},
    {"indianred", 0xcd5c5c},
    {"indigo", 0x4b0082},
    {"ivory", 0xfffff0},
    {"khaki", 0xf0e68c},
    {"lavender", 0xe6e6fa},
    {"lavenderblush", 0xfff0f5},
    {"lawngreen", 0x7cfc00},
    {"lemonchiffon", 0xfffacd},
    {"lightblue", 0xadd8e6},
    {"lightcoral", 0xf08080},
    {"lightcyan", 0xe0ffff},
    {"lightgoldenrodyellow", 0xfafad2},
    {"lightgray", 0xd3d3d3},
    {"lightgreen", 0x90ee90},
    {"lightgrey", 0xd3d3d3},
    {"lightpink", 0xffb6c1},
    {"lightsalmon", 0xffa07a},
    {"lightseagreen", 0x20b2aa},
    {"lightskyblue", 0x87cefa},
    {"lightslategray", 0x778899},
    {"lightslategrey", 0x778899},
    {"lightsteelblue", 0xb0c4de},
    {"lightyellow", 0xffffe0},
    {"lime", 0x00ff00},
    {"limegreen", 0x32cd32},
    {"linen", 0xfaf0e6},
    {"magenta", 0xff00ff},
    {"maroon", 0x800000},
    {"mediumaquamarine", 0x66cdaa},
    {"mediumblue", 0x0000cd},
    {"mediumorchid", 0xba55d3},
    {"mediumpurple", 0x9370db},
    {"mediumseagreen", 0x3cb371},
    {"mediumslateblue", 0x7b68ee},
    {"mediumspringgreen", 0x00fa9a},
    {"mediumturquoise", 0x48d1cc},
    {"mediumvioletred", 0xc71585},
    {"midnightblue", 0x191970},
    {"mintcream", 0xf5fffa},
    {"mistyrose", 0xffe4e1},
    {"moccasin", 0xffe4b5},
    {"navajowhite", 0xffdead},
    {"navy", 0x000080},
    {"oldlace", 0xfdf5e6},
    {"olive", 0x808000},
    {"olivedrab", 0x6b8e23},
    {"orange", 0xffa500},
    {"orangered", 0xff4500},
    {"orchid", 0xda70d6},
    {"palegoldenrod", 0xeee8aa},
    {"palegreen", 0x98fb98},
    {"paleturquoise", 0xafeeee},
    {"palevioletred", 0xdb7093},
    {"papayawhip", 0xffefd5},
    {"peachpuff", 0xffdab9},
    {"peru", 0xcd853f},
    {"pink", 0xffc0cb},
    {"plum", 0xdda0dd},
    {"powderblue", 0xb0e0e6},
    {"purple", 0x800080},
    {"red", 0xff0000},
    {"rosybrown", 0xbc8f8f},
    {"royalblue", 0x4169e1},
    {"saddlebrown", 0x8b4513},
    {"salmon", 0xfa8072},
    {"sandybrown", 0xf4a460},
    {"seagreen", 0x2e8b57},
    {"seashell", 0xfff5ee},
    {"sienna", 0xa0522d},
    {"silver", 0xc0c0c0},
    {"skyblue", 0x87ceeb},
    {"slateblue", 0x6a5acd},
    {"slategray", 0x708090},
    {"slategrey", 0x708090},
    {"snow", 0xfffafa},
    {"springgreen", 0x00ff7f},
    {"steelblue", 0x4682b4},
    {"tan", 0xd2b48c},
    {"teal", 0x008080},
    {"thistle", 0xd8bfd8},
    {"tomato", 0xff6347},
    {"transparent", 0xffffffff},  // Special-cased below: transparent black.
    {"turquoise", 0x40e0d0},
    {"violet", 0xee82ee},
    {"wheat", 0xf5deb3},
    {"white", 0xffffff},
    {"whitesmoke", 0xf5f5f5},
    {"yellow", 0xffff00},
    {"yellowgreen", 0x9acd32},
};
// 147 SVG keywords plus "transparent".
static_assert(std::size(kNamedColors) == 148);

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) {
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    }
    return out;
}

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

std::optional<Color> parse_hex(std::string_view h) {
    for (char c : h) {
        if (hex_value(c) < 0) return std::nullopt;
    }
    auto nibble = [&](std::size_t i) { return static_cast<float>(hex_value(h[i]) * 17) / 255.0f; };
    auto byte = [&](std::size_t i) {
        return static_cast<float>(hex_value(h[i]) * 16 + hex_value(h[i + 1])) / 255.0f;
    };
    switch (h.size()) {
        case 3:
            return Color{nibble(0), nibble(1), nibble(2), 1.0f};
        case 4:
            return Color{nibble(0), nibble(1), nibble(2), nibble(3)};
        case 6:
            return Color{byte(0), byte(2), byte(4), 1.0f};
        case 8:
            return Color{byte(0), byte(2), byte(4), byte(6)};
        default:
            return std::nullopt;
    }
}

float clamp01(double v) { return static_cast<float>(std::clamp(v, 0.0, 1.0)); }

// One functional-notation component: a number (scaled by 1/number_scale) or a percentage.
std::optional<double> component(NumberScanner& s, double number_scale, bool* was_percent) {
    s.skip_ws();
    const std::optional<double> v = s.number();
    if (!v || !std::isfinite(*v)) return std::nullopt;
    if (s.consume('%')) {
        if (was_percent) *was_percent = true;
        return *v / 100.0;
    }
    if (was_percent) *was_percent = false;
    return *v / number_scale;
}

// Hue → RGB for hsl(), CSS Color 3 §4.2.4.
double hue_to_rgb(double m1, double m2, double h) {
    if (h < 0) h += 1;
    if (h > 1) h -= 1;
    if (h * 6 < 1) return m1 + (m2 - m1) * h * 6;
    if (h * 2 < 1) return m2;
    if (h * 3 < 2) return m1 + (m2 - m1) * (2.0 / 3.0 - h) * 6;
    return m1;
}

std::optional<Color> parse_functional(std::string_view name, std::string_view args) {
    NumberScanner s(args);
    double c[4] = {0, 0, 0, 1};
    const bool is_hsl = name == "hsl" || name == "hsla";
    int count = 0;
    bool rgb_percent = false;
    for (; count < 4; ++count) {
        if (count > 0) {
            s.skip_ws();
            // CSS Color 4 allows "/" before alpha; commas elsewhere.
            if (!s.consume(',') && !(count == 3 && s.consume('/'))) {
                if (count == 3) break;
                // Space-separated syntax (CSS Color 4).
            }
        }
        std::optional<double> v;
        if (is_hsl && count == 0) {
            s.skip_ws();
            v = s.number();
            if (v && !std::isfinite(*v)) v.reset();
            if (v) {
                // An optional "deg" unit.
                const std::string_view r = s.rest();
                if (r.substr(0, 3) == "deg") s.advance(3);
            }
        } else if (count == 3) {
            v = component(s, 1.0, nullptr);
        } else if (is_hsl) {
            bool pct = false;
            v = component(s, 100.0, &pct);
        } else {
            bool pct = false;
            v = component(s, 255.0, &pct);
            // CSS Color 3 §4.2.1: the three channels are all numbers or all percentages.
            if (v && count > 0 && pct != rgb_percent) return std::nullopt;
            rgb_percent = pct;
        }
        if (!v) {
            if (count == 3) break;
            return std::nullopt;
        }
        c[count] = *v;
    }
    s.skip_ws();
    if (!s.at_end() || count < 3) return std::nullopt;
    // 8-bit channels: round as browsers and resvg do, so rgb(10.6, ...) is 11 and
    // hsl(120, 100%, 25%) is rgb(0, 128, 0).
    auto channel = [](double v) {
        return static_cast<float>(std::round(std::clamp(v, 0.0, 1.0) * 255.0) / 255.0);
    };
    if (is_hsl) {
        double h = std::fmod(c[0], 360.0);
        if (h < 0) h += 360.0;
        h /= 360.0;
        const double sat = std::clamp(c[1], 0.0, 1.0);
        const double light = std::clamp(c[2], 0.0, 1.0);
        const double m2 = light <= 0.5 ? light * (sat + 1) : light + sat - light * sat;
        const double m1 = light * 2 - m2;
        return Color{channel(hue_to_rgb(m1, m2, h + 1.0 / 3.0)), channel(hue_to_rgb(m1, m2, h)),
                     channel(hue_to_rgb(m1, m2, h - 1.0 / 3.0)), clamp01(c[3])};
    }
    return Color{channel(c[0]), channel(c[1]), channel(c[2]), clamp01(c[3])};
}

}  // namespace

std::optional<Color> parse_color(std::string_view text) {
    const std::string_view t = trim(text);
    if (t.empty()) return std::nullopt;
    if (t.front() == '#') return parse_hex(t.substr(1));
    const std::string name = lower(t);
    const std::size_t paren = name.find('(');
    if (paren != std::string::npos) {
        if (name.back() != ')') return std::nullopt;
        const std::string_view fname = trim(std::string_view(name).substr(0, paren));
        if (fname != "rgb" && fname != "rgba" && fname != "hsl" && fname != "hsla") {
            return std::nullopt;
        }
        return parse_functional(fname,
                                std::string_view(name).substr(paren + 1, name.size() - paren - 2));
    }
    const auto it = std::lower_bound(
        std::begin(kNamedColors), std::end(kNamedColors), name,
        [](const NamedColor& a, const std::string& b) { return a.name < std::string_view(b); });
    if (it == std::end(kNamedColors) || it->name != name) return std::nullopt;
    if (it->name == "transparent") return Color::transparent();
    return Color::from_rgba8(static_cast<std::uint8_t>(it->rgb >> 16),
                             static_cast<std::uint8_t>(it->rgb >> 8),
                             static_cast<std::uint8_t>(it->rgb), 255);
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && is_svg_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_svg_space(s.back())) s.remove_suffix(1);
    return s;
}

}  // namespace vellum::detail
