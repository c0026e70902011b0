// The `image` element's data (image.h): data: URIs (RFC 2397), file references under the
// file-access policy (svg.h's SvgOptions: the document's folder and resource_dirs, regular files
// only, librsvg's rule), decoding by signature, and placement through preserveAspectRatio (SVG 2
// §8.2's viewBox mapping with the image's intrinsic box as the viewBox).

#include "image.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <map>
#include <sstream>
#include <utility>
#include <variant>

#include "masking.h"
#include "vellum/base/bounded_read.h"
#include "vellum/base/path_policy.h"
#include "vellum/image/jpeg.h"
#include "vellum/image/png.h"
#include "vellum/vector/path_builder.h"

namespace vellum::detail {
namespace {

// Image files and decompressed SVGZ above this are refused (the document limit, svg.cpp).
constexpr std::size_t kMaxImageBytes = std::size_t{64} << 20;
// SVG images inside SVG images nest at most this deep: each level is a full document parse,
// and an image referring to its own file would otherwise recurse forever (resvg's
// structure/image/recursive-2 "should not crash").
constexpr int kMaxImageNesting = 4;
thread_local int g_image_nesting = 0;
// SVG image documents per top-level document (image.h, load_image).
constexpr int kMaxImageDocuments = 256;
thread_local int g_image_documents = 0;
// Scene nodes copied out of SVG images per top-level document (image.h, load_image): the
// expanded-element limit of svg.cpp, for what `use` of images copies.
constexpr std::size_t kMaxImageNodes = 1'000'000;
thread_local std::size_t g_image_nodes = 0;
// Decoded images of the current top-level document, by base directory and href.
thread_local std::map<std::pair<std::string, std::string>, Result<ImageContent>> g_cache;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

std::string_view trim_ws(std::string_view s) {
    while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
}

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) {
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    }
    return out;
}

int base64_value(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+' || c == '-') return 62;  // '-' and '_': the URL-safe alphabet too.
    if (c == '/' || c == '_') return 63;
    return -1;
}

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

std::optional<std::vector<std::uint8_t>> decode_base64(std::string_view text) {
    std::vector<std::uint8_t> out;
    out.reserve(text.size() / 4 * 3 + 3);
    std::uint32_t acc = 0;
    int bits = 0;
    bool padding = false;
    for (char c : text) {
        if (is_space(c)) continue;
        if (c == '=') {
            padding = true;
            continue;
        }
        const int v = base64_value(c);
        if (v < 0 || padding) return std::nullopt;  // a stray character, or data after '='
        acc = (acc << 6) | static_cast<std::uint32_t>(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<std::uint8_t>(acc >> bits));
            acc &= (1u << bits) - 1u;
        }
    }
    // One leftover sextet cannot encode a byte: the data was cut.
    if (bits >= 6) return std::nullopt;
    return out;
}

std::vector<std::uint8_t> decode_percent(std::string_view text) {
    std::vector<std::uint8_t> out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '%' && i + 2 < text.size()) {
            const int hi = hex_value(text[i + 1]);
            const int lo = hex_value(text[i + 2]);
            if (hi >= 0 && lo >= 0) {
                out.push_back(static_cast<std::uint8_t>(hi * 16 + lo));
                i += 2;
                continue;
            }
        }
        out.push_back(static_cast<std::uint8_t>(text[i]));
    }
    return out;
}

Result<std::vector<std::uint8_t>> gunzip(std::span<const std::uint8_t> in) {
    z_stream z{};
    // 16 + MAX_WBITS: a gzip header, not a zlib one (zlib.h, inflateInit2).
    if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) {
        return make_error(ErrorCode::kParse, "svgz: zlib initialisation failed");
    }
    z.next_in = const_cast<Bytef*>(in.data());
    z.avail_in = static_cast<uInt>(std::min(in.size(), std::size_t{kMaxImageBytes}));
    std::vector<std::uint8_t> out;
    std::array<std::uint8_t, 16384> chunk{};
    int status = Z_OK;
    while (status == Z_OK) {
        z.next_out = chunk.data();
        z.avail_out = static_cast<uInt>(chunk.size());
        status = inflate(&z, Z_NO_FLUSH);
        if (status != Z_OK && status != Z_STREAM_END) break;
        out.insert(out.end(), chunk.data(), chunk.data() + (chunk.size() - z.avail_out));
        if (out.size() > kMaxImageBytes) {
            inflateEnd(&z);
            return make_error(ErrorCode::kLimit, "svgz: decompresses to more than 64 MiB");
        }
    }
    inflateEnd(&z);
    if (status != Z_STREAM_END) return make_error(ErrorCode::kParse, "svgz: corrupt gzip data");
    return out;
}

std::size_t count_nodes(const Group& g) {
    std::size_t n = 1;
    for (const Node& c : g.children) {
        const auto* child = std::get_if<Group>(&c.item);
        n += child != nullptr ? count_nodes(*child) : 1;
    }
    return n;
}

Result<ImageContent> decode_svg(std::span<const std::uint8_t> bytes, const SvgOptions& options) {
    if (++g_image_documents > kMaxImageDocuments) {
        return make_error(ErrorCode::kLimit, "more than " + std::to_string(kMaxImageDocuments) +
                                                 " SVG images in the document (limit)");
    }
    if (g_image_nesting >= kMaxImageNesting) {
        return make_error(ErrorCode::kLimit, "SVG images nested deeper than " +
                                                 std::to_string(kMaxImageNesting) + " (limit)");
    }
    ++g_image_nesting;
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    Result<SvgDocument> doc = parse_svg(text, options);
    --g_image_nesting;
    if (!doc) return doc.error();
    ImageContent content;
    content.nodes = count_nodes(doc->scene.root);
    content.width = static_cast<double>(doc->scene.width);
    content.height = static_cast<double>(doc->scene.height);
    content.svg = std::move(doc->scene);
    return content;
}

// The viewBox → viewport mapping (SVG 2 §8.2), for box (0, 0, bw, bh) onto `vp`. Returns
// nullopt for an invalid preserveAspectRatio.
std::optional<Transform> aspect_transform(double bw, double bh, const Rect& vp,
                                          std::string_view par, bool* slice) {
    std::istringstream words{std::string(par)};
    std::string align = "xMidYMid";
    std::string mode = "meet";
    words >> align;
    if (align == "defer") words >> align;
    if (!(words >> mode)) mode = "meet";
    static constexpr std::string_view kAligns[] = {"none",     "xMinYMin", "xMidYMin", "xMaxYMin",
                                                   "xMinYMid", "xMidYMid", "xMaxYMid", "xMinYMax",
                                                   "xMidYMax", "xMaxYMax"};
    if (std::find(std::begin(kAligns), std::end(kAligns), align) == std::end(kAligns) ||
        (mode != "meet" && mode != "slice")) {
        return std::nullopt;
    }
    const auto vw = static_cast<double>(vp.width());
    const auto vh = static_cast<double>(vp.height());
    double sx = vw / bw;
    double sy = vh / bh;
    *slice = false;
    if (align != "none") {
        *slice = mode == "slice";
        sx = sy = *slice ? std::max(sx, sy) : std::min(sx, sy);
    }
    double tx = static_cast<double>(vp.left);
    double ty = static_cast<double>(vp.top);
    const double free_x = vw - bw * sx;
    const double free_y = vh - bh * sy;
    if (align.find("xMid") != std::string::npos) tx += free_x / 2.0;
    if (align.find("xMax") != std::string::npos) tx += free_x;
    if (align.find("YMid") != std::string::npos) ty += free_y / 2.0;
    if (align.find("YMax") != std::string::npos) ty += free_y;
    return Transform(sx, 0, 0, sy, tx, ty);
}

std::optional<Path> rect_path(double w, double h) {
    const auto fw = static_cast<float>(w);
    const auto fh = static_cast<float>(h);
    return PathBuilder()
        .move_to({0, 0})
        .line_to({fw, 0})
        .line_to({fw, fh})
        .line_to({0, fh})
        .close()
        .finish();
}

}  // namespace

void reset_image_state() {
    g_cache.clear();
    g_image_documents = 0;
    g_image_nodes = 0;
}

int& image_base_depth() {
    thread_local int depth = 0;
    return depth;
}

std::optional<std::vector<std::uint8_t>> decode_data_uri(std::string_view uri,
                                                         std::string* media_type) {
    uri = trim_ws(uri);
    if (uri.size() < 5 || lower(uri.substr(0, 5)) != "data:") return std::nullopt;
    const std::size_t comma = uri.find(',');
    if (comma == std::string_view::npos) return std::nullopt;
    std::string_view header = uri.substr(5, comma - 5);
    const std::string_view data = uri.substr(comma + 1);
    bool base64 = false;
    if (header.size() >= 7 && lower(header.substr(header.size() - 7)) == ";base64") {
        base64 = true;
        header.remove_suffix(7);
    }
    if (media_type != nullptr) {
        const std::string_view type = trim_ws(header.substr(0, header.find(';')));
        *media_type = lower(type);
    }
    if (base64) return decode_base64(data);
    return decode_percent(data);
}

Result<ImageContent> decode_image(std::span<const std::uint8_t> bytes, std::string_view media_type,
                                  const SvgOptions& options) {
    constexpr std::array<std::uint8_t, 8> kPng = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    const auto starts = [&](std::span<const std::uint8_t> sig) {
        return bytes.size() >= sig.size() && std::equal(sig.begin(), sig.end(), bytes.begin());
    };
    const auto raster = [](Result<Pixmap> pixmap) -> Result<ImageContent> {
        if (!pixmap) return pixmap.error();
        if (pixmap->width() <= 0 || pixmap->height() <= 0) {
            return make_error(ErrorCode::kParse, "the image is empty");
        }
        ImageContent content;
        content.width = pixmap->width();
        content.height = pixmap->height();
        content.raster = std::make_shared<const Pixmap>(std::move(*pixmap));
        return content;
    };
    if (starts(kPng)) return raster(decode_png(bytes));
    if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF) {
        return raster(decode_jpeg(bytes));
    }
    if (bytes.size() >= 2 && bytes[0] == 0x1F && bytes[1] == 0x8B) {
        auto text = gunzip(bytes);
        if (!text) return text.error();
        return decode_svg(*text, options);
    }
    // Text: SVG unless the media type says another format we do not decode (GIF, WebP, ...).
    if (!media_type.empty() && media_type != "image/svg+xml" && media_type != "image/png" &&
        media_type != "image/jpeg" && media_type != "image/jpg" && media_type != "text/xml" &&
        media_type != "application/xml") {
        return make_error(ErrorCode::kParse,
                          "image type '" + std::string(media_type) + "' is not supported");
    }
    return decode_svg(bytes, options);
}

namespace {

// The canonical folders whose trees `image` may read (SvgOptions: base_dir, resource_dirs);
// one that does not resolve allows nothing.
std::vector<std::string> allowed_roots(const SvgOptions& options) {
    std::vector<std::string> roots;
    if (!options.base_dir.empty()) {
        if (Result<std::string> c = canonical_path(options.base_dir)) roots.push_back(*c);
    }
    for (const std::string& dir : options.resource_dirs) {
        if (Result<std::string> c = canonical_path(dir)) roots.push_back(*c);
    }
    return roots;
}

// An error that reads "PATH: reason", as the other image messages say it: "image 'NAME': reason".
Error image_error(Error e, const std::string& path, const std::string& named) {
    if (e.message.rfind(path, 0) == 0) {
        e.message = "image '" + named + "'" + e.message.substr(path.size());
    }
    return e;
}

// A parse error about a referenced file, without the file's text: libxml2 quotes tag names
// and the PNG checks quote chunk types, so a local file read as an image would show its
// content through --verbose. The file, the position (for SVG) and the format remain.
Error without_file_text(const Error& error, const std::string& file) {
    std::string_view m = error.message;
    std::string where = file;
    std::string format = "SVG";
    if (m.rfind(file + ":", 0) == 0) {
        // "FILE:LINE:COL: ..." from parse_svg: keep LINE:COL.
        m.remove_prefix(file.size() + 1);
        const std::size_t colon = m.find(':');
        const std::size_t end = colon == std::string_view::npos ? colon : m.find(':', colon + 1);
        const std::string_view pos = m.substr(0, end);
        if (end != std::string_view::npos && !pos.empty() &&
            pos.find_first_not_of("0123456789:") == std::string_view::npos) {
            where += ":" + std::string(pos);
        }
    } else if (m.rfind("PNG", 0) == 0) {
        format = "PNG";
    } else if (lower(m.substr(0, 4)) == "jpeg") {
        format = "JPEG";
    }
    return make_error(ErrorCode::kParse, where + ": not a valid " + format + " image");
}

Result<ImageContent> load_uncached(std::string_view href, const SvgOptions& options) {
    if (href.size() >= 5 && lower(href.substr(0, 5)) == "data:") {
        std::string type;
        const std::optional<std::vector<std::uint8_t>> bytes = decode_data_uri(href, &type);
        if (!bytes) return make_error(ErrorCode::kParse, "malformed data: URI");
        SvgOptions nested = options;
        // A data: SVG has no location of its own: no external references.
        nested.allow_external = false;
        return decode_image(*bytes, type, nested);
    }
    if (!options.allow_external) {
        return make_error(ErrorCode::kInvalid, "external image '" + std::string(href) +
                                                   "' is not loaded (--no-external)");
    }
    std::string_view path = href;
    if (path.size() >= 7 && lower(path.substr(0, 7)) == "file://") path.remove_prefix(7);
    if (path.find("://") != std::string_view::npos) {
        return make_error(ErrorCode::kInvalid,
                          "image URL '" + std::string(href) + "' is not loaded (no network)");
    }
    std::filesystem::path file(std::string{path});
    if (file.is_relative()) file = std::filesystem::path(options.base_dir) / file;
    const std::string named = file.string();
    const std::vector<std::string> roots = allowed_roots(options);
    if (roots.empty()) {
        return make_error(ErrorCode::kInvalid,
                          "image '" + named +
                              "' is not loaded: the document has no folder (stdin) and no "
                              "resource folder is given (--resources-dir)");
    }
    // The policy is checked on the canonical path, so neither ".." nor a symlink leads out.
    Result<std::string> canonical = canonical_path(named);
    if (!canonical) return image_error(canonical.error(), named, named);
    if (!path_is_within_any(*canonical, roots)) {
        return make_error(ErrorCode::kInvalid,
                          "image '" + named +
                              "' is outside the document's folder and the resource folders "
                              "(not loaded; widen with --resources-dir)");
    }
    // Regular files only (a FIFO would block, a device never end), bounded, named by the
    // reference in messages.
    ReadOptions read;
    read.limit_bytes = kMaxImageBytes;
    Result<std::vector<std::uint8_t>> bytes = read_file_bounded(*canonical, read);
    if (!bytes) return image_error(bytes.error(), *canonical, named);
    SvgOptions nested = options;
    nested.filename = named;
    nested.base_dir = file.parent_path().string();
    // The top document's allowed trees stay the nested document's (its own folder is inside).
    nested.resource_dirs = roots;
    std::string ext = lower(file.extension().string());
    const std::string type = ext == ".svg" || ext == ".svgz" ? "image/svg+xml" : "";
    Result<ImageContent> content = decode_image(*bytes, type, nested);
    if (!content && content.error().code == ErrorCode::kParse) {
        return without_file_text(content.error(), named);
    }
    return content;
}

}  // namespace

Result<ImageContent> load_image(std::string_view href, const SvgOptions& options) {
    href = trim_ws(href);
    // allow_external is part of the key: a data: SVG's nested files are refused, the same
    // file's from a document are not.
    auto key = std::make_pair(options.base_dir + (options.allow_external ? "\n1" : "\n0"),
                              std::string(href));
    auto it = g_cache.find(key);
    if (it == g_cache.end()) it = g_cache.insert_or_assign(key, load_uncached(href, options)).first;
    if (it->second && it->second->nodes > 0) {
        g_image_nodes += it->second->nodes;
        if (g_image_nodes > kMaxImageNodes) {
            return make_error(ErrorCode::kLimit, "SVG images copied into the document exceed " +
                                                     std::to_string(kMaxImageNodes) +
                                                     " scene nodes (limit)");
        }
    }
    return it->second;
}

std::optional<Node> place_image(const ImageContent& content, const ImagePlacement& placement,
                                const std::function<void(std::string)>& warn) {
    const double iw = content.width;
    const double ih = content.height;
    if (!(iw > 0.0) || !(ih > 0.0) || !std::isfinite(iw) || !std::isfinite(ih)) {
        return std::nullopt;
    }
    // Auto sizes (SVG 2 §5.7: the intrinsic size, keeping the aspect ratio when one is given).
    double w = placement.width.value_or(0.0);
    double h = placement.height.value_or(0.0);
    if (!placement.width && !placement.height) {
        w = iw;
        h = ih;
    } else if (!placement.width) {
        w = h * iw / ih;
    } else if (!placement.height) {
        h = w * ih / iw;
    }
    if (!(w > 0.0) || !(h > 0.0) || !std::isfinite(w) || !std::isfinite(h)) return std::nullopt;
    const Rect viewport =
        Rect::from_xywh(static_cast<float>(placement.x), static_cast<float>(placement.y),
                        static_cast<float>(w), static_cast<float>(h));
    bool slice = false;
    std::optional<Transform> map =
        aspect_transform(iw, ih, viewport, placement.preserve_aspect_ratio, &slice);
    if (!map) {
        warn("invalid preserveAspectRatio '" + placement.preserve_aspect_ratio + "' ignored");
        map = aspect_transform(iw, ih, viewport, "xMidYMid meet", &slice);
    }
    Group g;
    g.transform = *map;
    if (content.raster != nullptr) {
        std::optional<Path> path = rect_path(iw, ih);
        if (!path) return std::nullopt;
        ImagePaint paint;
        paint.image = content.raster;
        paint.filter = placement.filter;
        // The rectangle bounds the image; padding keeps its edges sharp where sampling would
        // fade into transparency (resvg pads its image pattern the same way).
        paint.extend = Extend::kPad;
        Shape shape;
        shape.path = std::make_shared<const Path>(std::move(*path));
        shape.fill = FillStyle{Paint{std::move(paint)}, FillRule::kNonZero, 1.0f};
        g.children.push_back(Node{std::move(shape), placement.source});
    } else if (content.svg) {
        g.children.push_back(Node{content.svg->root, placement.source});
        // The document's own viewport clips it, as a nested svg's would.
        slice = true;
    } else {
        return std::nullopt;
    }
    if (slice) {
        // The viewport rectangle, in the image's coordinates (inside `map`).
        if (const std::optional<Transform> back = map->inverted()) {
            g.clip = Masking::rect_clip(viewport, *back);
        }
    }
    return Node{std::move(g), placement.source};
}

}  // namespace vellum::detail
