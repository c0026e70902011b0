// SVG text → glyph outline paths (issue #5). The layout follows SVG 2 §11 in the subset resvg's
// text tests exercise: character data with xml:space (§11.3 of SVG 1.1), per-character x/y/
// dx/dy/rotate (SVG 2 §11.5.1), text chunks started by absolute positions with text-anchor
// (§11.10.1), and shaping with kerning and spacing through vellum::text.

#include "text.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "number_parser.h"
#include "vellum/text/outline.h"
#include "vellum/text/shape.h"
#include "vellum/vector/path_builder.h"
#include "xml.h"

namespace vellum::detail {
namespace {

// font-family (CSS Fonts 4 §2.1): comma-separated names, quoted or as identifier sequences.
std::optional<std::vector<std::string>> parse_families(std::string_view value) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= value.size()) {
        std::size_t end = value.find(',', start);
        if (end == std::string_view::npos) end = value.size();
        std::string_view name = trim(value.substr(start, end - start));
        if (name.size() >= 2 && (name.front() == '"' || name.front() == '\'') &&
            name.back() == name.front()) {
            name = name.substr(1, name.size() - 2);
        }
        if (!name.empty()) out.emplace_back(name);
        start = end + 1;
    }
    if (out.empty()) return std::nullopt;
    return out;
}

// font-weight (CSS Fonts 4 §2.2), bolder/lighter from the table in §2.2.1.
std::optional<int> parse_weight(std::string_view value, int parent) {
    if (value == "normal") return text::kNormalWeight;
    if (value == "bold") return text::kBoldWeight;
    if (value == "bolder") {
        if (parent < 350) return 400;
        if (parent < 550) return 700;
        return 900;
    }
    if (value == "lighter") {
        if (parent < 100) return parent;
        if (parent < 550) return 100;
        if (parent < 750) return 400;
        return 700;
    }
    NumberScanner s(value);
    const std::optional<double> v = s.number();
    if (!v || !s.at_end() || !(*v >= 1.0 && *v <= 1000.0)) return std::nullopt;
    return static_cast<int>(std::lround(*v));
}

// letter-spacing / word-spacing: `normal` or a length.
std::optional<Length> parse_spacing(std::string_view value) {
    if (value == "normal") return Length{};
    return parse_length(value);
}

double resolve_spacing(const Length& l, double font_size, const LengthContext& context) {
    // A percentage resolves like any other length, against the viewport (resvg's
    // text/letter-spacing/5percent: 5 % of a 200-wide viewBox is 10, not 5 % of the em).
    LengthContext c = context;
    c.font_size = font_size;
    return resolve_length(l, LengthAxis::kOther, c);
}

// UTF-8 → code points; ill-formed bytes become U+FFFD.
std::u32string decode_utf8(std::string_view s) {
    std::u32string out;
    for (std::size_t i = 0; i < s.size();) {
        const auto b = static_cast<unsigned char>(s[i]);
        int len = 1;
        char32_t c = 0xFFFD;
        if (b < 0x80) {
            c = b;
        } else if ((b >> 5) == 0x6) {
            len = 2;
            c = b & 0x1Fu;
        } else if ((b >> 4) == 0xE) {
            len = 3;
            c = b & 0x0Fu;
        } else if ((b >> 3) == 0x1E) {
            len = 4;
            c = b & 0x07u;
        } else {
            out.push_back(0xFFFD);
            ++i;
            continue;
        }
        if (i + static_cast<std::size_t>(len) > s.size()) {
            out.push_back(0xFFFD);
            break;
        }
        bool ok = true;
        for (int k = 1; k < len; ++k) {
            const auto cb = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
            if ((cb >> 6) != 0x2) ok = false;
            c = (c << 6) | (cb & 0x3Fu);
        }
        if (!ok) {
            out.push_back(0xFFFD);
            ++i;
            continue;
        }
        out.push_back(c);
        i += static_cast<std::size_t>(len);
    }
    return out;
}

// One addressable character (SVG 2 §11.5.1) with the positioning given to it.
struct CharInfo {
    char32_t c = 0;
    std::size_t style = 0;
    std::optional<double> x, y, dx, dy, rotate;
};

std::optional<std::string> attr(const xmlNode* n, const char* name) {
    return xml::attribute(n, name);
}

bool is_svg_text_child(const xmlNode* n, std::string_view name) {
    return n->type == XML_ELEMENT_NODE &&
           std::string_view(reinterpret_cast<const char*>(n->name)) == name;
}

class Collector {
  public:
    explicit Collector(TextHost& host) : host_(host) {}

    void collect(const xmlNode* element, std::size_t style) {
        const std::size_t first = chars_.size();
        for (const xmlNode* c = element->children; c != nullptr; c = c->next) {
            if (c->type == XML_TEXT_NODE || c->type == XML_CDATA_SECTION_NODE) {
                add_text(c, style);
            } else if (is_svg_text_child(c, "tspan") || is_svg_text_child(c, "a")) {
                // SVG 2 §11.2: an `a` inside text behaves as a tspan.
                if (const std::optional<std::size_t> s = host_.child_style(c, style)) {
                    collect(c, *s);
                }
            } else if (c->type == XML_ELEMENT_NODE) {
                // std::string first: GCC 12 warns falsely on "<" + string (-Wrestrict).
                host_.warn(c, "",
                           std::string("<") + reinterpret_cast<const char*>(c->name) +
                               "> inside text is not supported; skipped");
            }
        }
        // Post-order: descendants already set their characters' values, which win over this
        // element's (SVG 2 §11.5.1: the nearest ancestor with a value supplies it).
        const LengthContext context = host_.length_context(style);
        assign(element, "x", LengthAxis::kX, context, first, &CharInfo::x);
        assign(element, "y", LengthAxis::kY, context, first, &CharInfo::y);
        assign(element, "dx", LengthAxis::kX, context, first, &CharInfo::dx);
        assign(element, "dy", LengthAxis::kY, context, first, &CharInfo::dy);
        if (const std::optional<std::string> r = attr(element, "rotate")) {
            const auto [nums, complete] = parse_number_list(*r);
            if (!complete) host_.warn(element, "rotate", "invalid rotate list; using its start");
            // The last angle applies to the rest of the element's characters (SVG 2 §11.5.1).
            for (std::size_t i = first; i < chars_.size() && !nums.empty(); ++i) {
                const std::size_t k = std::min(i - first, nums.size() - 1);
                if (!chars_[i].rotate) chars_[i].rotate = nums[k];
            }
        }
    }

    // Drops the trailing space that default xml:space trims at the end of the text.
    std::vector<CharInfo> finish() {
        if (!chars_.empty() && chars_.back().c == U' ' && last_collapsible_) chars_.pop_back();
        return std::move(chars_);
    }

  private:
    void add_text(const xmlNode* node, std::size_t style) {
        xmlChar* raw = xmlNodeGetContent(node);
        if (raw == nullptr) return;
        const std::u32string text = decode_utf8(reinterpret_cast<const char*>(raw));
        xmlFree(raw);
        // xmlNodeGetSpacePreserve walks the ancestors for xml:space; 1 is "preserve".
        const bool preserve = node->parent != nullptr && xmlNodeGetSpacePreserve(node->parent) == 1;
        for (char32_t c : text) {
            if (preserve) {
                // SVG 1.1 §10.15: newlines and tabs become spaces; nothing is collapsed.
                if (c == U'\n' || c == U'\t' || c == U'\r') c = U' ';
                chars_.push_back(CharInfo{c, style, {}, {}, {}, {}, {}});
                last_collapsible_ = false;
                continue;
            }
            // Default: newlines removed, tabs to spaces, spaces collapsed and trimmed.
            if (c == U'\n' || c == U'\r') continue;
            if (c == U'\t') c = U' ';
            if (c == U' ' && (chars_.empty() || chars_.back().c == U' ')) continue;
            chars_.push_back(CharInfo{c, style, {}, {}, {}, {}, {}});
            last_collapsible_ = c == U' ';
        }
    }

    void assign(const xmlNode* element, const char* name, LengthAxis axis,
                const LengthContext& context, std::size_t first,
                std::optional<double> CharInfo::*field) {
        const std::optional<std::string> v = attr(element, name);
        if (!v) return;
        std::vector<double> values;
        std::string_view rest = trim(*v);
        while (!rest.empty()) {
            std::size_t end = 0;
            while (end < rest.size() && rest[end] != ',' && !is_svg_space(rest[end])) ++end;
            const std::optional<Length> len = parse_length(rest.substr(0, end));
            if (!len) {
                host_.warn(element, name,
                           "invalid " + std::string(name) + " list '" + *v + "'; using its start");
                break;
            }
            const double px = resolve_length(*len, axis, context);
            // Beyond 1e30 (svg.cpp's coordinate limit) the float scene would overflow.
            if (!std::isfinite(px) || std::abs(px) > 1e30) break;
            values.push_back(px);
            NumberScanner s(rest.substr(end));
            s.skip_comma_ws();
            rest = s.rest();
        }
        for (std::size_t k = 0; k < values.size() && first + k < chars_.size(); ++k) {
            std::optional<double>& slot = chars_[first + k].*field;
            if (!slot) slot = values[k];
        }
    }

    TextHost& host_;
    std::vector<CharInfo> chars_;
    bool last_collapsible_ = false;
};

// A glyph placed in the text element's user space.
struct PlacedGlyph {
    text::FontPtr font;
    std::uint32_t glyph_id = 0;
    float size_px = 0.0f;
    double x = 0.0;
    double y = 0.0;
    double rotate_deg = 0.0;
    std::size_t run = 0;    // Index into the output runs.
    std::size_t chunk = 0;  // Index into the chunk shifts.
    double advance = 0.0;   // Horizontal pen advance, for the line box.
};

// True when two styles shape alike (fill, stroke and visibility may differ).
bool same_shaping(const ResolvedTextStyle& a, const ResolvedTextStyle& b) {
    return a.query.families == b.query.families && a.query.weight == b.query.weight &&
           a.query.style == b.query.style && a.size_px == b.size_px &&
           a.letter_spacing_px == b.letter_spacing_px && a.word_spacing_px == b.word_spacing_px &&
           a.kerning == b.kerning;
}

}  // namespace

bool is_text_property(std::string_view name) {
    static constexpr std::string_view kNames[] = {
        "font-family",  "font-weight", "font-style",   "letter-spacing",
        "word-spacing", "kerning",     "font-kerning", "text-anchor",
    };
    return std::find(std::begin(kNames), std::end(kNames), name) != std::end(kNames);
}

bool apply_text_property(std::string_view name, std::string_view raw, const TextStyle& parent,
                         TextStyle& style) {
    const std::string_view value = trim(raw);
    const bool inherit = value == "inherit";
    if (name == "font-family") {
        if (inherit) {
            style.families = parent.families;
        } else if (auto f = parse_families(value)) {
            style.families = std::move(*f);
        } else {
            return false;
        }
    } else if (name == "font-weight") {
        if (inherit) {
            style.weight = parent.weight;
        } else if (auto w = parse_weight(value, parent.weight)) {
            style.weight = *w;
        } else {
            return false;
        }
    } else if (name == "font-style") {
        if (inherit) {
            style.style = parent.style;
        } else if (value == "normal") {
            style.style = text::FontStyle::kNormal;
        } else if (value == "italic") {
            style.style = text::FontStyle::kItalic;
        } else if (value.substr(0, 7) == "oblique") {
            style.style = text::FontStyle::kOblique;
        } else {
            return false;
        }
    } else if (name == "letter-spacing" || name == "word-spacing") {
        Length& target = name == "letter-spacing" ? style.letter_spacing : style.word_spacing;
        const Length& from = name == "letter-spacing" ? parent.letter_spacing : parent.word_spacing;
        if (inherit) {
            target = from;
        } else if (auto l = parse_spacing(value)) {
            target = *l;
        } else {
            return false;
        }
    } else if (name == "kerning") {
        // SVG 1.1 §10.11: auto | <length>; a length of 0 turns kerning off.
        const std::optional<Length> l = parse_length(value);
        if (inherit) {
            style.kerning = parent.kerning;
        } else if (value == "auto") {
            style.kerning = true;
        } else if (l) {
            style.kerning = l->value != 0.0;
        } else {
            return false;
        }
    } else if (name == "font-kerning") {
        if (inherit) {
            style.kerning = parent.kerning;
        } else if (value == "auto" || value == "normal") {
            style.kerning = true;
        } else if (value == "none") {
            style.kerning = false;
        } else {
            return false;
        }
    } else if (name == "text-anchor") {
        if (inherit) {
            style.anchor = parent.anchor;
        } else if (value == "start") {
            style.anchor = TextAnchor::kStart;
        } else if (value == "middle") {
            style.anchor = TextAnchor::kMiddle;
        } else if (value == "end") {
            style.anchor = TextAnchor::kEnd;
        } else {
            return false;
        }
    }
    return true;
}

ResolvedTextStyle resolve_text_style(const TextStyle& style, double font_size,
                                     const LengthContext& context) {
    ResolvedTextStyle r;
    r.query.families = style.families;
    r.query.weight = style.weight;
    r.query.style = style.style;
    r.size_px = static_cast<float>(font_size);
    r.letter_spacing_px =
        static_cast<float>(resolve_spacing(style.letter_spacing, font_size, context));
    r.word_spacing_px = static_cast<float>(resolve_spacing(style.word_spacing, font_size, context));
    r.kerning = style.kerning;
    r.anchor = style.anchor;
    return r;
}

std::vector<LaidOutText> layout_text_element(const xmlNode* n, std::size_t style, TextHost& host,
                                             text::FontDatabase& fonts) {
    Collector collector(host);
    collector.collect(n, style);
    const std::vector<CharInfo> chars = collector.finish();
    std::vector<LaidOutText> out;
    if (chars.empty()) return out;

    std::vector<PlacedGlyph> glyphs;
    std::vector<std::size_t> run_styles;
    std::vector<double> chunk_shift;
    // The pen starts at (0, 0) when the first character has no x/y (SVG 2 §11.5.1).
    double pen_x = 0.0;
    double pen_y = 0.0;
    double chunk_start_x = 0.0;
    TextAnchor chunk_anchor = TextAnchor::kStart;
    bool warned_missing = false;
    auto end_chunk = [&] {
        const double width = pen_x - chunk_start_x;
        double shift = 0.0;
        if (chunk_anchor == TextAnchor::kMiddle) shift = -width / 2.0;
        if (chunk_anchor == TextAnchor::kEnd) shift = -width;
        chunk_shift.push_back(shift);
    };

    std::size_t i = 0;
    while (i < chars.size()) {
        // A run: same style, and no absolute position after its first character (an absolute
        // x or y starts a new text chunk, SVG 2 §11.10.1).
        // Characters of different tspans are shaped together while their font settings
        // agree, so kerning and ligatures cross tspan boundaries as in resvg
        // (text-shaping-across-multiple-tspan); each glyph keeps its own character's style.
        const ResolvedTextStyle rs = host.resolved(chars[i].style);
        std::size_t end = i + 1;
        while (end < chars.size() && !chars[end].x && !chars[end].y &&
               (chars[end].style == chars[i].style ||
                same_shaping(rs, host.resolved(chars[end].style)))) {
            ++end;
        }
        const bool new_chunk = i == 0 || chars[i].x || chars[i].y;
        if (new_chunk) {
            if (i != 0) end_chunk();
            if (chars[i].x) pen_x = *chars[i].x;
            if (chars[i].y) pen_y = *chars[i].y;
            chunk_start_x = pen_x;
            chunk_anchor = host.resolved(chars[i].style).anchor;
        }
        std::string utf8;
        std::vector<std::size_t> byte_to_char;  // For each byte of utf8: its character index.
        for (std::size_t k = i; k < end; ++k) {
            const std::size_t before = utf8.size();
            xml::append_utf8(utf8, chars[k].c);
            byte_to_char.insert(byte_to_char.end(), utf8.size() - before, k);
        }
        text::ShapeOptions options;
        options.size_px = rs.size_px;
        options.kerning = rs.kerning;
        options.letter_spacing_px = rs.letter_spacing_px;
        options.word_spacing_px = rs.word_spacing_px;
        options.direction = text::TextDirection::kLeftToRight;
        const text::GlyphRun run =
            rs.size_px > 0.0f ? text::shape(fonts, rs.query, utf8, options) : text::GlyphRun{};
        if (run.fonts.empty() && !warned_missing && rs.size_px > 0.0f) {
            host.warn(n, "", "no font for text; not rendered");
            warned_missing = true;
        }
        // Output runs: one per stretch of one style (a Shape each).
        std::optional<std::size_t> run_style;
        std::size_t run_index = 0;
        auto run_for = [&](std::size_t style_index) {
            if (run_style != style_index) {
                run_style = style_index;
                run_index = run_styles.size();
                run_styles.push_back(style_index);
            }
            return run_index;
        };
        std::size_t next_char = i;  // The first character whose dx/dy is not applied yet.
        auto advance_to = [&](std::size_t k) {
            for (; next_char <= k && next_char < end; ++next_char) {
                if (next_char != i || !new_chunk) {
                    if (chars[next_char].x) pen_x = *chars[next_char].x;
                    if (chars[next_char].y) pen_y = *chars[next_char].y;
                }
                if (chars[next_char].dx) pen_x += *chars[next_char].dx;
                if (chars[next_char].dy) pen_y += *chars[next_char].dy;
            }
        };
        for (const text::ShapedGlyph& g : run.glyphs) {
            const std::size_t k =
                g.cluster < byte_to_char.size() ? byte_to_char[g.cluster] : end - 1;
            advance_to(k);
            if (g.font < run.fonts.size() && g.glyph_id != 0 &&
                host.resolved(chars[k].style).visible) {
                glyphs.push_back(PlacedGlyph{run.fonts[g.font], g.glyph_id, run.size_px,
                                             pen_x + double{g.offset.x}, pen_y + double{g.offset.y},
                                             chars[k].rotate.value_or(0.0), run_for(chars[k].style),
                                             chunk_shift.size(), double{g.advance.x}});
            } else if (g.glyph_id == 0 && !warned_missing) {
                host.warn(n, "", "a character of the text has no glyph in any font");
                warned_missing = true;
            }
            pen_x += double{g.advance.x};
            pen_y += double{g.advance.y};
        }
        advance_to(end - 1);
        i = end;
    }
    end_chunk();

    std::vector<PathBuilder> builders(run_styles.size());
    std::vector<bool> used(run_styles.size(), false);
    std::vector<vellum::TextRun> runs(run_styles.size());
    std::vector<Rect> boxes(run_styles.size(), Rect::empty());
    for (const PlacedGlyph& g : glyphs) {
        const double x = g.x + chunk_shift[g.chunk];
        // The glyph's cell of the line box: its advance wide, ascent to descent tall (spaces
        // included), as resvg's text bounding box (text/text/real-text-height).
        const text::FontMetrics m = g.font->metrics(g.size_px);
        const double x1 = x + std::max(g.advance, 0.0);
        boxes[g.run] = boxes[g.run].joined(Rect::from_ltrb(
            static_cast<float>(x), static_cast<float>(g.y - double{m.ascent_px}),
            static_cast<float>(x1), static_cast<float>(g.y + double{m.descent_px})));
        const std::optional<Path> outline = text::glyph_outline(*g.font, g.glyph_id, g.size_px);
        if (!outline) continue;
        Transform t = Transform::translate(x, g.y);
        if (g.rotate_deg != 0.0) {
            // rotate turns the glyph about its origin (SVG 2 §11.5.1), clockwise with y down.
            t = t * Transform::rotate(g.rotate_deg * std::numbers::pi / 180.0);
        }
        builders[g.run].append(*outline, t);
        used[g.run] = true;
        // The same glyph for renderers that draw glyphs rather than outlines (atlas text,
        // cairo_show_glyphs); the outline above stays the outline mode's path, as before.
        vellum::TextRun& r = runs[g.run];
        r.size_px = g.size_px;
        std::size_t font = 0;
        while (font < r.fonts.size() && r.fonts[font] != g.font) ++font;
        if (font == r.fonts.size()) r.fonts.push_back(g.font);
        r.glyphs.push_back(TextGlyph{g.glyph_id, static_cast<std::uint16_t>(font),
                                     Point{static_cast<float>(x), static_cast<float>(g.y)},
                                     static_cast<float>(g.rotate_deg)});
    }
    for (std::size_t r = 0; r < builders.size(); ++r) {
        if (!used[r]) continue;
        if (std::optional<Path> p = builders[r].finish()) {
            runs[r].outline = std::make_shared<const Path>(std::move(*p));
            out.push_back(LaidOutText{std::move(runs[r]), run_styles[r], boxes[r]});
        }
    }
    return out;
}

}  // namespace vellum::detail
