// TextLayout: UAX #14-lite break opportunities, greedy line filling, alignment.

#include <hb.h>

#include <algorithm>
#include <cmath>

#include "utf8.h"
#include "vellum/text/layout.h"

namespace vellum::text {
namespace {

bool is_hard_break(char32_t cp) {
    return cp == '\n' || cp == '\r' || cp == 0x0B || cp == 0x0C || cp == 0x2028 || cp == 0x2029;
}
bool is_space(char32_t cp) { return cp == ' ' || cp == '\t' || cp == 0x3000; }
// Trailing characters that take no width at a line end (CSS Text 3 §4.1.3 hangs them).
bool is_trimmed(char32_t cp) { return is_space(cp) || is_hard_break(cp); }

bool is_letter(char32_t cp) {
    switch (hb_unicode_general_category(hb_unicode_funcs_get_default(), cp)) {
        case HB_UNICODE_GENERAL_CATEGORY_UPPERCASE_LETTER:
        case HB_UNICODE_GENERAL_CATEGORY_LOWERCASE_LETTER:
        case HB_UNICODE_GENERAL_CATEGORY_TITLECASE_LETTER:
        case HB_UNICODE_GENERAL_CATEGORY_MODIFIER_LETTER:
        case HB_UNICODE_GENERAL_CATEGORY_OTHER_LETTER:
            return true;
        default:
            return false;
    }
}

// UAX #14 classes ID (ideographs) and the kana that behave like them: a break is allowed
// on either side.
bool is_ideographic(char32_t cp) {
    return (cp >= 0x3040 && cp <= 0x30FF) || (cp >= 0x3400 && cp <= 0x4DBF) ||
           (cp >= 0x4E00 && cp <= 0x9FFF) || (cp >= 0xF900 && cp <= 0xFAFF) ||
           (cp >= 0x20000 && cp <= 0x3FFFF);
}

}  // namespace

std::vector<BreakOpportunity> find_line_breaks(std::string_view utf8) {
    const detail::DecodedText text = detail::decode_utf8(utf8);
    const std::size_t n = text.codepoints.size();
    const auto offset_after = [&](std::size_t i) {
        return i + 1 < n ? text.byte_offsets[i + 1] : static_cast<std::uint32_t>(utf8.size());
    };
    std::vector<BreakOpportunity> out;
    const auto add = [&](std::uint32_t at, bool mandatory) {
        if (at == 0) return;
        if (!out.empty() && out.back().byte_offset == at) {
            out.back().mandatory = out.back().mandatory || mandatory;
            return;
        }
        out.push_back({at, mandatory});
    };
    for (std::size_t i = 0; i < n; ++i) {
        const char32_t cp = text.codepoints[i];
        const char32_t next = i + 1 < n ? text.codepoints[i + 1] : 0;
        if (is_hard_break(cp)) {
            if (cp == '\r' && next == '\n') continue;  // CR LF is one break, after the LF
            add(offset_after(i), true);
        } else if (is_space(cp)) {
            // After the whole run of spaces: spaces hang at the end of the line (LB7, LB18).
            if (i + 1 < n && !is_space(next) && !is_hard_break(next)) add(offset_after(i), false);
        } else if ((cp == '-' || cp == 0x2010) && i > 0 && i + 1 < n &&
                   is_letter(text.codepoints[i - 1]) && is_letter(next)) {
            add(offset_after(i), false);  // LB21 lite: after a hyphen inside a word
        } else if (i + 1 < n && !is_space(next) && !is_hard_break(next) &&
                   (is_ideographic(cp) || is_ideographic(next))) {
            add(offset_after(i), false);  // LB31 lite: around ideographs
        }
    }
    return out;
}

TextLayout layout_text(FontDatabase& database, const FontQuery& query, std::string_view utf8,
                       const ShapeOptions& shape_options, const LayoutOptions& options) {
    const std::vector<FontPtr> chain = database.fallback_chain(query);
    return layout_text(chain, &database, utf8, shape_options, options);
}

TextLayout layout_text(std::span<const FontPtr> chain, FontDatabase* database,
                       std::string_view utf8, const ShapeOptions& shape_options,
                       const LayoutOptions& options) {
    TextLayout layout;
    GlyphRun run = shape(chain, database, utf8, shape_options);
    layout.size_px = run.size_px;
    if (run.fonts.empty()) return layout;
    const FontMetrics metrics = run.fonts.front()->metrics(run.size_px);
    layout.line_height_px =
        options.line_height_px > 0.0f ? options.line_height_px : metrics.line_height_px();
    layout.fonts = run.fonts;

    // Clusters in logical order with their total advance, so widths of byte ranges are
    // prefix-sum differences whatever the glyph (visual) order.
    struct Cluster {
        std::uint32_t byte;
        float advance;
        bool trimmed;
    };
    std::vector<Cluster> clusters;
    for (const ShapedGlyph& g : run.glyphs) clusters.push_back({g.cluster, g.advance.x, false});
    std::sort(clusters.begin(), clusters.end(),
              [](const Cluster& a, const Cluster& b) { return a.byte < b.byte; });
    std::vector<Cluster> merged;
    for (const Cluster& c : clusters) {
        if (!merged.empty() && merged.back().byte == c.byte) {
            merged.back().advance += c.advance;
        } else {
            std::size_t pos = c.byte;
            merged.push_back({c.byte, c.advance, is_trimmed(detail::decode_utf8(utf8, pos))});
        }
    }
    const auto first_at_or_after = [&](std::uint32_t byte) {
        return static_cast<std::size_t>(
            std::lower_bound(merged.begin(), merged.end(), byte,
                             [](const Cluster& c, std::uint32_t b) { return c.byte < b; }) -
            merged.begin());
    };
    const auto trimmed_width = [&](std::uint32_t begin, std::uint32_t end) {
        std::size_t a = first_at_or_after(begin), b = first_at_or_after(end);
        while (b > a && merged[b - 1].trimmed) --b;
        float w = 0.0f;
        for (std::size_t i = a; i < b; ++i) w += merged[i].advance;
        return w;
    };

    // Greedy filling: take the last opportunity that fits; a lone overlong word overflows.
    std::vector<BreakOpportunity> breaks = find_line_breaks(utf8);
    const auto text_end = static_cast<std::uint32_t>(utf8.size());
    if (breaks.empty() || breaks.back().byte_offset != text_end) breaks.push_back({text_end, true});
    std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges;
    std::uint32_t line_start = 0;
    // The last opportunity known to fit on the current line; 0 = none yet (a line never
    // ends at offset 0). A plain value, not an optional: GCC 12 warns on the pair copy below.
    std::uint32_t last_fit = 0;
    for (std::size_t i = 0; i < breaks.size();) {
        const BreakOpportunity& o = breaks[i];
        const bool fits = trimmed_width(line_start, o.byte_offset) <= options.max_width_px;
        if (fits || last_fit == 0) {
            if (o.mandatory || !fits) {
                ranges.emplace_back(line_start, o.byte_offset);
                line_start = o.byte_offset;
                last_fit = 0;
            } else {
                last_fit = o.byte_offset;
            }
            ++i;
        } else {
            ranges.emplace_back(line_start, last_fit);
            line_start = last_fit;
            last_fit = 0;  // and look at the same opportunity again from the new start
        }
    }

    const bool unbounded = !std::isfinite(options.max_width_px);
    for (std::size_t li = 0; li < ranges.size(); ++li) {
        const auto [begin, end] = ranges[li];
        LayoutLine line;
        line.byte_begin = begin;
        line.byte_end = end;
        line.width_px = trimmed_width(begin, end);
        line.baseline_y_px = static_cast<float>(li) * layout.line_height_px;
        const float box = unbounded ? 0.0f : options.max_width_px;
        switch (options.align) {
            case TextAlign::kStart:
                line.x_px = 0.0f;
                break;
            case TextAlign::kCenter:
                line.x_px = (box - line.width_px) * 0.5f;
                break;
            case TextAlign::kEnd:
                line.x_px = box - line.width_px;
                break;
        }
        line.first_glyph = layout.glyphs.size();
        // The line's glyphs keep their shaped (visual) order; the pen restarts at the line's x.
        float x = line.x_px;
        for (std::size_t g = 0; g < run.glyphs.size(); ++g) {
            const ShapedGlyph& sg = run.glyphs[g];
            if (sg.cluster < begin || sg.cluster >= end) continue;
            std::size_t pos = sg.cluster;
            if (is_hard_break(detail::decode_utf8(utf8, pos))) continue;  // draws as .notdef
            PositionedGlyph pg;
            pg.glyph_id = sg.glyph_id;
            pg.font = sg.font;
            pg.cluster = sg.cluster;
            pg.position = {x + sg.offset.x, line.baseline_y_px + sg.offset.y};
            layout.glyphs.push_back(pg);
            x += sg.advance.x;
        }
        line.glyph_count = layout.glyphs.size() - line.first_glyph;
        layout.bounds = layout.bounds.joined(
            Rect::from_ltrb(line.x_px, line.baseline_y_px - metrics.ascent_px,
                            line.x_px + line.width_px, line.baseline_y_px + metrics.descent_px));
        layout.lines.push_back(line);
    }
    return layout;
}

}  // namespace vellum::text
