// cairo-ft faces over Vellum's FreeType faces, and TextRun glyphs through Cairo (issue #5).
#include "cairo_text.h"

#include <cairo-ft.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <unordered_map>
#include <vector>

namespace vellum::cairo_detail {
namespace {

// Cairo draws through FT_Faces of its own, opened from the same file and face index as the
// Font's (so the same outlines), rather than through Font::native_ft_face() itself: cairo-ft
// caches the char size and FT_Set_Transform it last set on a face and skips setting them again,
// so sharing one FT_Face with Vellum's outline and atlas code made each side load glyphs at the
// other's size or shear (seen as slanted Vellum outlines after a rotated Cairo run). Fonts
// loaded from memory have no file: they share the native face, under the Font's lock, with
// the transform reset after each use (Vellum sets the size itself before each load).
struct CairoFace {
    cairo_font_face_t* face = nullptr;
    bool shared = false;  // true: the Font's native FT_Face
};

// The user-data key under which a cairo font face keeps its Font (and its own FT_Face) alive:
// cairo's font-face and scaled-font caches may hold the face after the walk.
const cairo_user_data_key_t kFontKey{};

struct FaceOwner {
    text::FontPtr font;
    FT_Face own_face = nullptr;
};

FT_Library cairo_ft_library() {
    // One library for the process, never freed: cairo may hold faces until exit.
    static FT_Library library = [] {
        FT_Library l = nullptr;
        return FT_Init_FreeType(&l) == 0 ? l : nullptr;
    }();
    return library;
}

CairoFace make_face(const text::FontPtr& font) {
    FT_Face ft = nullptr;
    bool shared = false;
    if (!font->path().empty() && cairo_ft_library() != nullptr &&
        FT_New_Face(cairo_ft_library(), font->path().c_str(), font->face_index(), &ft) == 0) {
        shared = false;
    } else {
        ft = static_cast<FT_Face>(font->native_ft_face());
        shared = true;
    }
    // FT_LOAD_NO_HINTING matches Vellum's unhinted outlines and atlas rasters.
    cairo_font_face_t* face = cairo_ft_font_face_create_for_ft_face(ft, FT_LOAD_NO_HINTING);
    auto* owner = new FaceOwner{font, shared ? nullptr : ft};
    if (cairo_font_face_status(face) != CAIRO_STATUS_SUCCESS ||
        cairo_font_face_set_user_data(face, &kFontKey, owner, [](void* p) {
            auto* o = static_cast<FaceOwner*>(p);
            if (o->own_face != nullptr) FT_Done_Face(o->own_face);
            delete o;
        }) != CAIRO_STATUS_SUCCESS) {
        if (owner->own_face != nullptr) FT_Done_Face(owner->own_face);
        delete owner;
        cairo_font_face_destroy(face);
        return {};
    }
    return {face, shared};
}

// The face for `font`, made once per Font and kept (with the Font) for the process: the
// reference renders few fonts, and a kept face keeps cairo's glyph caches warm.
CairoFace face_for(const text::FontPtr& font) {
    static std::mutex mutex;
    static std::unordered_map<std::uint64_t, CairoFace> faces;
    const std::lock_guard<std::mutex> lock(mutex);
    auto it = faces.find(font->id());
    if (it == faces.end()) it = faces.emplace(font->id(), make_face(font)).first;
    return it->second;
}

// Sets the face, size and font options explicitly (docs/architecture.md §4: no Cairo default relied
// on).
void set_font(cairo_t* cr, cairo_font_face_t* face, double size_px, cairo_antialias_t aa) {
    cairo_set_font_face(cr, face);
    cairo_set_font_size(cr, size_px);
    cairo_font_options_t* options = cairo_font_options_create();
    cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_antialias(
        options, aa == CAIRO_ANTIALIAS_NONE ? CAIRO_ANTIALIAS_NONE : CAIRO_ANTIALIAS_GRAY);
    cairo_font_options_set_subpixel_order(options, CAIRO_SUBPIXEL_ORDER_DEFAULT);
    cairo_set_font_options(cr, options);
    cairo_font_options_destroy(options);
}

// Calls f(face, glyphs) for each stretch of consecutive unrotated glyphs of one font, and
// f(face, {glyph at 0, 0}) inside a rotated CTM for each rotated glyph.
template <typename F>
void for_each_glyph_batch(cairo_t* cr, const TextRun& run, cairo_antialias_t aa, F&& f) {
    if (!(run.size_px > 0.0f) || !std::isfinite(run.size_px)) return;
    std::vector<CairoFace> faces(run.fonts.size());
    std::vector<cairo_glyph_t> batch;
    std::size_t batch_font = 0;
    const auto flush = [&] {
        if (batch.empty()) return;
        const CairoFace& face = faces[batch_font];
        if (face.face != nullptr) {
            set_font(cr, face.face, static_cast<double>(run.size_px), aa);
            if (face.shared) {
                // Cairo loads glyphs through the Font's FT_Face: hold its lock (font.h), and
                // leave no transform behind for Vellum's own loads.
                const std::unique_lock<std::mutex> lock = run.fonts[batch_font]->lock_native_face();
                f(batch);
                FT_Set_Transform(static_cast<FT_Face>(run.fonts[batch_font]->native_ft_face()),
                                 nullptr, nullptr);
            } else {
                f(batch);
            }
        }
        batch.clear();
    };
    for (const TextGlyph& g : run.glyphs) {
        if (g.font >= run.fonts.size() || run.fonts[g.font] == nullptr) continue;
        if (faces[g.font].face == nullptr) faces[g.font] = face_for(run.fonts[g.font]);
        if (g.font != batch_font) flush();
        batch_font = g.font;
        if (g.rotate_deg == 0.0f) {
            batch.push_back(cairo_glyph_t{g.glyph_id, static_cast<double>(g.position.x),
                                          static_cast<double>(g.position.y)});
            continue;
        }
        flush();
        cairo_save(cr);
        cairo_translate(cr, static_cast<double>(g.position.x), static_cast<double>(g.position.y));
        // Clockwise with y down, as TextGlyph::rotate_deg.
        cairo_rotate(cr, static_cast<double>(g.rotate_deg) * std::numbers::pi / 180.0);
        batch.push_back(cairo_glyph_t{g.glyph_id, 0.0, 0.0});
        flush();
        cairo_restore(cr);
    }
    flush();
}

}  // namespace

bool use_show_glyphs(const TextRun& run, TextMode mode) {
    return mode == TextMode::kAtlas && !run.has_rotation();
}

void text_path(cairo_t* cr, const TextRun& run, cairo_antialias_t antialias) {
    cairo_new_path(cr);
    // The path is not part of the graphics state: it survives the save/restore around rotated
    // glyphs, each segment fixed in device space when added.
    for_each_glyph_batch(cr, run, antialias, [&](const std::vector<cairo_glyph_t>& glyphs) {
        cairo_glyph_path(cr, glyphs.data(), static_cast<int>(glyphs.size()));
    });
}

void show_text_glyphs(cairo_t* cr, const TextRun& run, cairo_antialias_t antialias) {
    cairo_new_path(cr);
    for_each_glyph_batch(cr, run, antialias, [&](const std::vector<cairo_glyph_t>& glyphs) {
        cairo_show_glyphs(cr, glyphs.data(), static_cast<int>(glyphs.size()));
    });
}

}  // namespace vellum::cairo_detail
