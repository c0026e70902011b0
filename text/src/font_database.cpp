// FontDatabase: face scanning (FreeType for added files, fontconfig for system fonts), CSS font
// matching (CSS Fonts 4 §5.2) and per-character fallback.

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <set>
#include <system_error>
#include <unordered_map>

#include "font_impl.h"
#include "ft_handles.h"
#include "vellum/text/font_database.h"

namespace vellum::text {
namespace {

std::string to_lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

// CSS family names arrive with quotes and spaces from style sheets; SVG parsers may leave them.
std::string_view trim_family(std::string_view name) {
    const auto is_junk = [](char c) {
        return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '"' || c == '\'';
    };
    while (!name.empty() && is_junk(name.front())) name.remove_prefix(1);
    while (!name.empty() && is_junk(name.back())) name.remove_suffix(1);
    return name;
}

bool is_font_file(const std::filesystem::path& p) {
    const std::string ext = to_lower(p.extension().string());
    return ext == ".ttf" || ext == ".otf" || ext == ".ttc" || ext == ".otc";
}

std::string cache_key(const std::filesystem::path& path, int index) {
    return path.string() + '#' + std::to_string(index);
}

std::string fc_string(FcPattern* p, const char* object, int n = 0) {
    FcChar8* s = nullptr;
    if (FcPatternGetString(p, object, n, &s) != FcResultMatch || s == nullptr) return {};
    return reinterpret_cast<const char*>(s);
}

// The family fontconfig substitutes for a (generic) name, e.g. "serif" → "DejaVu Serif".
std::string fc_family_for(const char* name) {
    detail::FcPatternPtr pattern(FcNameParse(reinterpret_cast<const FcChar8*>(name)));
    if (!pattern) return {};
    FcConfigSubstitute(nullptr, pattern.get(), FcMatchPattern);
    FcDefaultSubstitute(pattern.get());
    FcResult result = FcResultNoMatch;
    detail::FcPatternPtr match(FcFontMatch(nullptr, pattern.get(), &result));
    if (!match) return {};
    return fc_string(match.get(), FC_FAMILY);
}

FontStyle style_from_fc_slant(int slant) {
    if (slant >= FC_SLANT_OBLIQUE) return FontStyle::kOblique;
    if (slant >= FC_SLANT_ITALIC) return FontStyle::kItalic;
    return FontStyle::kNormal;
}

// CSS Fonts 4 §5.2 step 4, font-weight: the search order as a rank, lower is better.
// group 0 searches one way from the desired weight, group 1 the other, group 2 (only for
// desired weights in 400..500) the weights above 500.
std::pair<int, int> weight_rank(int desired, int w) {
    if (w == desired) return {0, 0};
    if (desired >= 400 && desired <= 500) {
        if (w > desired && w <= 500) return {0, w - desired};
        if (w < desired) return {1, desired - w};
        return {2, w - desired};
    }
    if (desired < 400) {
        if (w < desired) return {0, desired - w};
        return {1, w - desired};
    }
    if (w > desired) return {0, w - desired};
    return {1, desired - w};
}

}  // namespace

std::optional<GenericFamily> parse_generic_family(std::string_view name) {
    const std::string n = to_lower(trim_family(name));
    if (n == "serif") return GenericFamily::kSerif;
    if (n == "sans-serif") return GenericFamily::kSansSerif;
    if (n == "cursive") return GenericFamily::kCursive;
    if (n == "fantasy") return GenericFamily::kFantasy;
    if (n == "monospace") return GenericFamily::kMonospace;
    return std::nullopt;
}

std::optional<std::size_t> match_style_and_weight(std::span<const FaceInfo> faces, int weight,
                                                  FontStyle style) {
    if (faces.empty()) return std::nullopt;
    weight = std::clamp(weight, kMinFontWeight, kMaxFontWeight);
    // Style first (CSS Fonts 4 §5.2 step 4, font-style): italic falls back to oblique then
    // normal; oblique to italic then normal; normal to oblique then italic.
    using S = FontStyle;
    std::array<S, 3> order{S::kNormal, S::kOblique, S::kItalic};
    if (style == S::kItalic) order = {S::kItalic, S::kOblique, S::kNormal};
    if (style == S::kOblique) order = {S::kOblique, S::kItalic, S::kNormal};
    for (const S s : order) {
        std::optional<std::size_t> best;
        std::pair<int, int> best_rank{};
        for (std::size_t i = 0; i < faces.size(); ++i) {
            if (faces[i].style != s) continue;
            const auto rank = weight_rank(weight, faces[i].weight);
            if (!best || rank < best_rank) {  // strict: the earliest face wins ties
                best = i;
                best_rank = rank;
            }
        }
        if (best) return best;
    }
    return std::nullopt;
}

struct FontDatabase::Impl {
    FontDatabaseOptions options;
    detail::FtLibrary scan_library;  // only for reading names while scanning
    std::vector<FaceInfo> faces;     // added faces first, then system ones
    std::size_t added_count = 0;
    std::set<std::string> added_files;
    std::map<std::string, FontPtr> loaded;  // by cache_key(); null = failed to load
    std::unordered_map<char32_t, FontPtr> last_resort;
    std::array<std::string, 5> generic;
    std::string default_family;         // empty = the sans-serif mapping
    std::array<bool, 5> generic_set{};  // set_generic_family() calls win over fontconfig's
    bool system_pending = false;        // system fonts asked for but not enumerated yet
    bool fontconfig_ok = false;

    // fontconfig's set-up and listing cost milliseconds to tens of them (its config files and
    // caches), so they wait for the first query: a document without text never pays them.
    void ensure_system_fonts() {
        if (!system_pending) return;
        system_pending = false;
        if (FcInit() != FcTrue) return;
        fontconfig_ok = true;
        add_system_fonts();
        constexpr std::array<const char*, 5> kNames{"serif", "sans-serif", "cursive", "fantasy",
                                                    "monospace"};
        for (std::size_t i = 0; i < kNames.size(); ++i) {
            if (generic_set[i]) continue;
            std::string family = fc_family_for(kNames[i]);
            if (!family.empty()) generic[i] = std::move(family);
        }
    }

    FaceInfo* find_face(const std::filesystem::path& path, int index) {
        for (FaceInfo& f : faces) {
            if (f.face_index == index && f.path == path) return &f;
        }
        return nullptr;
    }

    FontPtr load_face(const FaceInfo& info) {
        const std::string key = cache_key(info.path, info.face_index);
        auto it = loaded.find(key);
        if (it != loaded.end()) return it->second;
        auto font = Font::from_file(info.path, info.face_index);
        FontPtr ptr = font ? font.value() : nullptr;
        loaded.emplace(key, ptr);
        return ptr;
    }

    // The mapped family name for a query entry: generic names through `generic`.
    std::string resolve(std::string_view name) const {
        if (auto g = parse_generic_family(name)) return generic[static_cast<std::size_t>(*g)];
        return std::string(trim_family(name));
    }

    // The best loadable face of one family, or null when the database has none of it.
    FontPtr match_family(std::string_view family, int weight, FontStyle style) {
        const std::string wanted = to_lower(family);
        if (wanted.empty()) return nullptr;
        std::vector<FaceInfo> candidates;
        for (const FaceInfo& f : faces) {
            if (to_lower(f.family) == wanted) candidates.push_back(f);
        }
        // A face that fails to load drops out and the match is made again without it.
        while (!candidates.empty()) {
            const auto pick = match_style_and_weight(candidates, weight, style);
            if (!pick) break;
            if (FontPtr font = load_face(candidates[*pick])) return font;
            candidates.erase(candidates.begin() + static_cast<std::ptrdiff_t>(*pick));
        }
        return nullptr;
    }

    const std::string& effective_default() const {
        return default_family.empty() ? generic[static_cast<std::size_t>(GenericFamily::kSansSerif)]
                                      : default_family;
    }

    void add_system_fonts() {
        detail::FcPatternPtr pattern(FcPatternCreate());
        FcPatternAddBool(pattern.get(), FC_SCALABLE, FcTrue);
        detail::FcObjectSetPtr objects(
            FcObjectSetBuild(FC_FAMILY, FC_STYLE, FC_FILE, FC_INDEX, FC_WEIGHT, FC_SLANT, nullptr));
        detail::FcFontSetPtr set(FcFontList(nullptr, pattern.get(), objects.get()));
        if (!set) return;
        for (int i = 0; i < set->nfont; ++i) {
            FcPattern* p = set->fonts[i];
            FaceInfo base;
            base.path = fc_string(p, FC_FILE);
            if (base.path.empty()) continue;
            int index = 0;
            FcPatternGetInteger(p, FC_INDEX, 0, &index);
            if ((index >> 16) != 0) continue;  // variable-font named instances: default only
            base.face_index = index;
            base.style_name = fc_string(p, FC_STYLE);
            double weight = FC_WEIGHT_REGULAR;
            FcPatternGetDouble(p, FC_WEIGHT, 0, &weight);
            base.weight = std::clamp(static_cast<int>(FcWeightToOpenTypeDouble(weight) + 0.5),
                                     kMinFontWeight, kMaxFontWeight);
            int slant = FC_SLANT_ROMAN;
            FcPatternGetInteger(p, FC_SLANT, 0, &slant);
            base.style = style_from_fc_slant(slant);
            base.system = true;
            // One entry per family name the face answers to (fontconfig lists localised and
            // legacy names too), so any of them matches.
            for (int n = 0;; ++n) {
                std::string family = fc_string(p, FC_FAMILY, n);
                if (family.empty()) break;
                FaceInfo info = base;
                info.family = std::move(family);
                faces.push_back(std::move(info));
            }
        }
    }
};

FontDatabase::FontDatabase(FontDatabaseOptions options) : impl_(std::make_unique<Impl>()) {
    impl_->options = options;
    impl_->scan_library = detail::make_ft_library();
    impl_->generic = {"DejaVu Serif", "DejaVu Sans", "DejaVu Sans", "DejaVu Sans",
                      "DejaVu Sans Mono"};
    impl_->system_pending = !options.skip_system_fonts;
}

FontDatabase::~FontDatabase() = default;
FontDatabase::FontDatabase(FontDatabase&&) noexcept = default;
FontDatabase& FontDatabase::operator=(FontDatabase&&) noexcept = default;

Result<int> FontDatabase::add_font_file(const std::filesystem::path& path) {
    std::error_code ec;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
    const std::filesystem::path& p = ec ? path : canonical;
    if (impl_->added_files.count(p.string()) != 0) return 0;
    if (!impl_->scan_library) return make_error(ErrorCode::kFont, "FreeType failed to initialise");
    if (!std::filesystem::is_regular_file(p, ec)) {
        return make_error(ErrorCode::kIo, "no font file " + p.string());
    }
    std::vector<FaceInfo> found;
    long count = 1;
    for (long i = 0; i < count; ++i) {
        FT_Face face = nullptr;
        if (FT_New_Face(impl_->scan_library.get(), p.c_str(), i, &face) != 0 || face == nullptr) {
            if (i == 0) return make_error(ErrorCode::kFont, "FreeType cannot open " + p.string());
            continue;
        }
        detail::FtFace owner(face);
        count = face->num_faces;
        FaceDescription d = describe_face(face);
        FaceInfo info;
        info.family = std::move(d.family);
        info.style_name = std::move(d.style_name);
        info.weight = d.weight;
        info.style = d.style;
        info.path = p;
        info.face_index = static_cast<int>(i);
        found.push_back(std::move(info));
    }
    impl_->added_files.insert(p.string());
    const auto at = impl_->faces.begin() + static_cast<std::ptrdiff_t>(impl_->added_count);
    impl_->faces.insert(at, found.begin(), found.end());
    impl_->added_count += found.size();
    impl_->last_resort.clear();  // a new face may cover characters nothing covered before
    return static_cast<int>(found.size());
}

Result<int> FontDatabase::add_font_dir(const std::filesystem::path& dir) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
        return make_error(ErrorCode::kIo, "not a font directory: " + dir.string());
    }
    // Sorted, so the face order (and so tie-breaking) does not depend on the file system.
    std::vector<std::filesystem::path> files;
    for (auto it = std::filesystem::recursive_directory_iterator(
             dir, std::filesystem::directory_options::skip_permission_denied, ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
        if (it->is_regular_file(ec) && is_font_file(it->path())) files.push_back(it->path());
    }
    if (ec) return make_error(ErrorCode::kIo, "cannot list " + dir.string() + ": " + ec.message());
    std::sort(files.begin(), files.end());
    int added = 0;
    for (const auto& f : files) {
        auto n = add_font_file(f);
        if (n) added += *n;  // unreadable or non-font files are skipped, as documented
    }
    return added;
}

std::span<const FaceInfo> FontDatabase::faces() const {
    impl_->ensure_system_fonts();
    return impl_->faces;
}

void FontDatabase::set_default_family(std::string family) {
    impl_->default_family = std::move(family);
}
const std::string& FontDatabase::default_family() const {
    impl_->ensure_system_fonts();
    return impl_->effective_default();
}

void FontDatabase::set_generic_family(GenericFamily generic, std::string family) {
    impl_->generic[static_cast<std::size_t>(generic)] = std::move(family);
    impl_->generic_set[static_cast<std::size_t>(generic)] = true;
}
const std::string& FontDatabase::generic_family(GenericFamily generic) const {
    impl_->ensure_system_fonts();
    return impl_->generic[static_cast<std::size_t>(generic)];
}

FontPtr FontDatabase::load(std::size_t index) {
    impl_->ensure_system_fonts();
    if (index >= impl_->faces.size()) return nullptr;
    return impl_->load_face(impl_->faces[index]);
}

std::vector<FontPtr> FontDatabase::fallback_chain(const FontQuery& query) {
    impl_->ensure_system_fonts();
    std::vector<FontPtr> chain;
    const auto push = [&](FontPtr f) {
        if (!f) return;
        for (const auto& c : chain) {
            if (c == f) return;
        }
        chain.push_back(std::move(f));
    };
    for (const std::string& name : query.families) {
        push(impl_->match_family(impl_->resolve(name), query.weight, query.style));
    }
    push(impl_->match_family(impl_->effective_default(), query.weight, query.style));
    if (chain.empty()) {
        for (std::size_t i = 0; i < impl_->faces.size() && chain.empty(); ++i) push(load(i));
    }
    return chain;
}

FontPtr FontDatabase::match(const FontQuery& query) {
    auto chain = fallback_chain(query);
    return chain.empty() ? nullptr : chain.front();
}

FontPtr FontDatabase::font_for_char(const FontQuery& query, char32_t codepoint) {
    for (const FontPtr& f : fallback_chain(query)) {
        if (f->has_glyph(codepoint)) return f;
    }
    return last_resort_for_char(codepoint);
}

FontPtr FontDatabase::last_resort_for_char(char32_t codepoint) {
    impl_->ensure_system_fonts();
    auto it = impl_->last_resort.find(codepoint);
    if (it != impl_->last_resort.end()) return it->second;
    FontPtr found;
    // Added faces: load each in order (they are few: a corpus folder, an app's fonts).
    for (std::size_t i = 0; i < impl_->added_count && !found; ++i) {
        FontPtr f = load(i);
        if (f && f->has_glyph(codepoint)) found = std::move(f);
    }
    // System faces: loading them all would read hundreds of files, so fontconfig picks one by
    // its cached charsets.
    if (!found && impl_->fontconfig_ok) {
        detail::FcPatternPtr pattern(FcPatternCreate());
        detail::FcCharSetPtr charset(FcCharSetCreate());
        FcCharSetAddChar(charset.get(), codepoint);
        FcPatternAddCharSet(pattern.get(), FC_CHARSET, charset.get());
        FcPatternAddBool(pattern.get(), FC_SCALABLE, FcTrue);
        FcConfigSubstitute(nullptr, pattern.get(), FcMatchPattern);
        FcDefaultSubstitute(pattern.get());
        FcResult result = FcResultNoMatch;
        detail::FcPatternPtr match(FcFontMatch(nullptr, pattern.get(), &result));
        if (match) {
            const std::string file = fc_string(match.get(), FC_FILE);
            int index = 0;
            FcPatternGetInteger(match.get(), FC_INDEX, 0, &index);
            if (!file.empty()) {
                FaceInfo info;
                info.path = file;
                info.face_index = index & 0xFFFF;
                FontPtr f = impl_->load_face(info);
                if (f && f->has_glyph(codepoint)) found = std::move(f);
            }
        }
    }
    impl_->last_resort.emplace(codepoint, found);
    return found;
}

}  // namespace vellum::text
