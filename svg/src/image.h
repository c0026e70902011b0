#pragma once

// The SVG `image` element (issue #6; SVG 2 §5.7): data: URIs (base64 or percent-encoded) and
// relative file references holding PNG, JPEG, SVG or SVGZ, placed by x/y/width/height and
// preserveAspectRatio. Raster images become a rectangle filled with an ImagePaint; SVG
// images are parsed as documents of their own and placed as a group. Private to svg/.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vellum/fill/paint.h"
#include "vellum/scene/scene.h"
#include "vellum/svg/svg.h"

namespace vellum::detail {

/// Decodes a data: URI ("data:[<media type>][;base64],<data>"). Base64 skips white space
/// (documents wrap it) and accepts missing padding; percent-encoding is decoded otherwise.
/// `media_type` receives the type ("" when none). nullopt when malformed.
std::optional<std::vector<std::uint8_t>> decode_data_uri(std::string_view uri,
                                                         std::string* media_type = nullptr);

/// The element nesting depth at which an SVG image's document starts (thread-local; 0 outside
/// image loading): svg.cpp sets it to the <image> element's depth while loading, and a
/// document's builder starts counting there, so kMaxNestingDepth bounds the stack across
/// nested documents, not per document.
int& image_base_depth();

/// Starts a top-level document (svg.cpp, when image_base_depth() is 0): forgets the decoded
/// images cached for the last one and its count of SVG image documents.
void reset_image_state();

/// The raster formats `image` decodes.
enum class RasterFormat : std::uint8_t { kNone, kPng, kJpeg };

/// The content of an image reference. A raster image is kept encoded, its size read from the
/// header: it is decoded where it is placed (place_image), at the size it is drawn there.
struct ImageContent {
    /// A raster image's encoded bytes (PNG or JPEG), or null.
    std::shared_ptr<const std::vector<std::uint8_t>> encoded;
    /// The format of `encoded`. Default: kNone.
    RasterFormat format = RasterFormat::kNone;
    /// An SVG image's scene (its size and root group), when not raster.
    std::optional<Scene> svg;
    /// Scene nodes in `svg` (groups and shapes), for the per-document budget. Default: 0.
    std::size_t nodes = 0;
    /// Intrinsic size in user units: pixels, or the SVG document's size.
    double width = 0.0;
    double height = 0.0;
};

/// Device pixels per document unit for `hint` (svg.h's OutputHint) and the document's size
/// (nullopt: not known before the content is built); infinity when the hint needs a size that
/// is not known.
double output_scale(const OutputHint& hint, std::optional<double> width,
                    std::optional<double> height);

/// Decodes `bytes` by their signature (PNG, JPEG, gzip → SVGZ, else SVG text; `media_type`
/// only breaks ties): a raster image's header only (its pixels wait for place_image); an SVG
/// image is parsed with `options` (fonts, base_dir; nested images count against a depth limit
/// of 4). Errors carry a message for the diagnostic.
Result<ImageContent> decode_image(std::span<const std::uint8_t> bytes, std::string_view media_type,
                                  const SvgOptions& options);

/// Resolves an `href` (a data: URI, or a path relative to options.base_dir when
/// options.allow_external) and decodes it (a raster image's header only; its encoded bytes,
/// at most 256 MiB for the document's raster images in all, wait for place_image). Errors say
/// why nothing is drawn. Results are cached per top-level document (an image instanced a
/// million times through `use` loads once), and a document may hold at most 256 SVG images in
/// all, nested ones included (each is a document parse: `use` of images inside images would
/// otherwise multiply), and the scene nodes of the SVG images it places add up to at most
/// 1,000,000 (each `use` of one copies it).
Result<ImageContent> load_image(std::string_view href, const SvgOptions& options);

/// What an `image` element asks for, its lengths resolved to user units.
struct ImagePlacement {
    double x = 0.0;
    double y = 0.0;
    /// nullopt: auto (from the image's intrinsic size and aspect ratio).
    std::optional<double> width;
    std::optional<double> height;
    /// The preserveAspectRatio attribute as written. Default: "xMidYMid meet".
    std::string preserve_aspect_ratio = "xMidYMid meet";
    /// From image-rendering. Default: kBilinear.
    ImageFilter filter = ImageFilter::kBilinear;
    /// The Node::source of the nodes place_image makes (the image element's). Default:
    /// unknown.
    SourcePos source;
    /// Device pixels per user unit where the element is drawn, an upper bound (the largest
    /// scale of the transforms above it and of the output, svg.h's OutputHint); a raster image
    /// is decoded no larger than that needs. Infinity: unknown, full size. Default: infinity.
    double device_scale = std::numeric_limits<double>::infinity();
};

/// The scene node for `content` placed by `placement`: a group mapping the image's
/// intrinsic box onto the viewport, clipped to the viewport when the image overflows it
/// (slice). A raster image is decoded here, at the smallest size that covers its drawn size
/// (placement.device_scale), within what is left of the document's decoded-pixel budget
/// (options.max_image_pixels, over every image of the top-level document); decodes are shared
/// per image and decoded size. nullopt when nothing shows (a zero or negative size, or an
/// image that cannot be decoded). `warn` receives the problems, with the attribute they are
/// about (an invalid preserveAspectRatio falls back to the default; a failed decode names
/// href).
std::optional<Node> place_image(const ImageContent& content, const ImagePlacement& placement,
                                const SvgOptions& options,
                                const std::function<void(std::string_view, std::string)>& warn);

}  // namespace vellum::detail
