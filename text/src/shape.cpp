// Shaping: itemise by font (fallback) and script, shape each run with HarfBuzz, then apply CSS
// letter- and word-spacing.

#include <hb.h>

#include <algorithm>
#include <cmath>

#include "font_impl.h"
#include "utf8.h"
#include "vellum/text/shape.h"

namespace vellum::text {
namespace {

// Characters that should stay in the font of the character before them when it has them:
// combining marks (a base and its marks must be shaped together to position the marks),
// joiners and variation selectors.
bool sticks_to_previous(hb_unicode_funcs_t* ufuncs, char32_t cp) {
    if (cp == 0x200C || cp == 0x200D) return true;  // ZWNJ, ZWJ
    if ((cp >= 0xFE00 && cp <= 0xFE0F) || (cp >= 0xE0100 && cp <= 0xE01EF)) return true;  // VS
    switch (hb_unicode_general_category(ufuncs, cp)) {
        case HB_UNICODE_GENERAL_CATEGORY_NON_SPACING_MARK:
        case HB_UNICODE_GENERAL_CATEGORY_SPACING_MARK:
        case HB_UNICODE_GENERAL_CATEGORY_ENCLOSING_MARK:
            return true;
        default:
            return false;
    }
}

// CSS Text 3 §8.1 word-separator characters.
bool is_word_separator(char32_t cp) {
    return cp == 0x0020 || cp == 0x00A0 || cp == 0x1361 || cp == 0x10100 || cp == 0x10101 ||
           cp == 0x1039F || cp == 0x1091F;
}

hb_feature_t make_feature(std::string_view tag, std::uint32_t value) {
    char t[4] = {' ', ' ', ' ', ' '};  // OpenType pads short tags with spaces
    for (std::size_t i = 0; i < 4 && i < tag.size(); ++i) t[i] = tag[i];
    hb_feature_t f;
    f.tag = HB_TAG(t[0], t[1], t[2], t[3]);
    f.value = value;
    f.start = HB_FEATURE_GLOBAL_START;
    f.end = HB_FEATURE_GLOBAL_END;
    return f;
}

bool is_real_script(hb_script_t s) {
    return s != HB_SCRIPT_COMMON && s != HB_SCRIPT_INHERITED && s != HB_SCRIPT_UNKNOWN;
}

}  // namespace

Point GlyphRun::total_advance() const {
    Point sum;
    for (const ShapedGlyph& g : glyphs) sum += g.advance;
    return sum;
}

std::vector<Point> GlyphRun::positions(Point origin) const {
    std::vector<Point> out;
    out.reserve(glyphs.size());
    Point pen = origin;
    for (const ShapedGlyph& g : glyphs) {
        out.push_back(pen + g.offset);
        pen += g.advance;
    }
    return out;
}

GlyphRun shape(const FontPtr& font, std::string_view utf8, const ShapeOptions& options) {
    if (!font) return {};
    const FontPtr chain[1] = {font};
    return shape(chain, nullptr, utf8, options);
}

GlyphRun shape(FontDatabase& database, const FontQuery& query, std::string_view utf8,
               const ShapeOptions& options) {
    const std::vector<FontPtr> chain = database.fallback_chain(query);
    return shape(chain, &database, utf8, options);
}

GlyphRun shape(std::span<const FontPtr> chain, FontDatabase* database, std::string_view utf8,
               const ShapeOptions& options) {
    GlyphRun run;
    if (chain.empty() || !chain.front() || !(options.size_px > 0.0f) ||
        !std::isfinite(options.size_px)) {
        return run;
    }
    run.size_px = options.size_px;
    if (utf8.empty()) return run;
    // Cluster values are byte offsets and ShapedGlyph::cluster is 32-bit.
    if (utf8.size() > 0xFFFFFFFFu) utf8 = utf8.substr(0, 0xFFFFFFFFu);

    const detail::DecodedText text = detail::decode_utf8(utf8);
    const std::size_t n = text.codepoints.size();
    hb_unicode_funcs_t* ufuncs = hb_unicode_funcs_get_default();

    // 1. A font per character: first of the chain with the glyph, then the last resort.
    // Only fonts actually used are listed; the first of the chain always is, as index 0 holds
    // .notdef for characters no font has.
    run.fonts.push_back(chain.front());
    const auto font_slot = [&](const FontPtr& f) {
        for (std::size_t i = 0; i < run.fonts.size(); ++i) {
            if (run.fonts[i] == f) return static_cast<std::uint16_t>(i);
        }
        run.fonts.push_back(f);
        return static_cast<std::uint16_t>(run.fonts.size() - 1);
    };
    std::vector<std::uint16_t> font_of(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const char32_t cp = text.codepoints[i];
        // Controls ("\n", "\t") and format characters (ZWSP, bidi marks) draw nothing, so
        // they never need a font of their own: searching the fallback fonts (and so loading
        // every face of the database) for a "\n" would be pure waste.
        const auto category = hb_unicode_general_category(ufuncs, cp);
        if (category == HB_UNICODE_GENERAL_CATEGORY_CONTROL ||
            category == HB_UNICODE_GENERAL_CATEGORY_FORMAT) {
            font_of[i] = i > 0 ? font_of[i - 1] : 0;
            continue;
        }
        // A mark or joiner the base's font lacks still gets its own fallback (drawn
        // unattached).
        if (i > 0 && sticks_to_previous(ufuncs, cp) && run.fonts[font_of[i - 1]]->has_glyph(cp)) {
            font_of[i] = font_of[i - 1];
            continue;
        }
        bool found = false;
        for (std::size_t f = 0; f < chain.size() && !found; ++f) {
            if (chain[f] && chain[f]->has_glyph(cp)) {
                font_of[i] = font_slot(chain[f]);
                found = true;
            }
        }
        if (!found && database != nullptr) {
            if (FontPtr f = database->last_resort_for_char(cp)) font_of[i] = font_slot(f);
        }
    }

    // 2. A script per character; Common/Inherited ones (spaces, digits, marks) join their
    // neighbours (UAX #24 lite): the previous real script, or the next one at the start.
    std::vector<hb_script_t> script(n, HB_SCRIPT_COMMON);
    hb_script_t last = HB_SCRIPT_COMMON;
    for (std::size_t i = 0; i < n; ++i) {
        const hb_script_t s = hb_unicode_script(ufuncs, text.codepoints[i]);
        if (is_real_script(s)) last = s;
        script[i] = last;
    }
    hb_script_t next = HB_SCRIPT_COMMON;
    for (std::size_t i = n; i-- > 0;) {
        if (is_real_script(script[i])) {
            next = script[i];
        } else {
            script[i] = next;
        }
    }

    // 3. Features, the same for every run.
    std::vector<hb_feature_t> features;
    features.push_back(make_feature("kern", options.kerning ? 1u : 0u));
    const bool ligatures = options.ligatures && options.letter_spacing_px == 0.0f;
    features.push_back(make_feature("liga", ligatures ? 1u : 0u));
    features.push_back(make_feature("clig", ligatures ? 1u : 0u));
    for (const FontFeature& f : options.features) {
        if (!f.tag.empty()) features.push_back(make_feature(f.tag, f.value));
    }
    const hb_language_t language =
        options.language.empty()
            ? nullptr
            : hb_language_from_string(options.language.c_str(),
                                      static_cast<int>(options.language.size()));

    // 4. Shape each maximal run of one font and one script.
    detail::HbBuffer buffer(hb_buffer_create());
    for (std::size_t start = 0; start < n;) {
        std::size_t end = start + 1;
        while (end < n && font_of[end] == font_of[start] && script[end] == script[start]) ++end;
        const Font& font = *run.fonts[font_of[start]];
        hb_buffer_clear_contents(buffer.get());
        // The whole text is passed as context (for contextual forms across run boundaries);
        // clusters come back as codepoint indices into it.
        hb_buffer_add_codepoints(
            buffer.get(), reinterpret_cast<const hb_codepoint_t*>(text.codepoints.data()),
            static_cast<int>(n), static_cast<unsigned>(start), static_cast<int>(end - start));
        if (options.direction == TextDirection::kLeftToRight) {
            hb_buffer_set_direction(buffer.get(), HB_DIRECTION_LTR);
        } else if (options.direction == TextDirection::kRightToLeft) {
            hb_buffer_set_direction(buffer.get(), HB_DIRECTION_RTL);
        }
        hb_buffer_set_script(buffer.get(), script[start]);
        if (language != nullptr) hb_buffer_set_language(buffer.get(), language);
        hb_buffer_guess_segment_properties(buffer.get());
        hb_shape(font.impl().hb_font.get(), buffer.get(), features.data(),
                 static_cast<unsigned>(features.size()));

        unsigned count = 0;
        const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buffer.get(), &count);
        const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buffer.get(), &count);
        const float scale = options.size_px / static_cast<float>(font.units_per_em());
        for (unsigned g = 0; g < count; ++g) {
            ShapedGlyph sg;
            sg.glyph_id = info[g].codepoint;
            sg.cluster = text.byte_offsets[std::min<std::size_t>(info[g].cluster, n - 1)];
            sg.font = font_of[start];
            // HarfBuzz is y up; Vellum is y down.
            sg.advance = {static_cast<float>(pos[g].x_advance) * scale,
                          -static_cast<float>(pos[g].y_advance) * scale};
            sg.offset = {static_cast<float>(pos[g].x_offset) * scale,
                         -static_cast<float>(pos[g].y_offset) * scale};
            run.glyphs.push_back(sg);
        }
        start = end;
    }

    // 5. CSS spacing, after shaping: once per cluster, on its last glyph in visual order.
    if (options.letter_spacing_px != 0.0f || options.word_spacing_px != 0.0f) {
        for (std::size_t g = 0; g < run.glyphs.size(); ++g) {
            const bool cluster_end =
                g + 1 == run.glyphs.size() || run.glyphs[g + 1].cluster != run.glyphs[g].cluster;
            if (!cluster_end) continue;
            ShapedGlyph& sg = run.glyphs[g];
            sg.advance.x += options.letter_spacing_px;
            std::size_t pos = sg.cluster;
            if (is_word_separator(detail::decode_utf8(utf8, pos))) {
                sg.advance.x += options.word_spacing_px;
            }
        }
    }
    return run;
}

}  // namespace vellum::text
