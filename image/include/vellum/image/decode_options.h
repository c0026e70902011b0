#pragma once

// What a raster decoder (png.h, jpeg.h) is allowed to allocate and how large a result the
// caller needs. Decoders read the header first and check the size it declares against
// max_pixels before any pixel is allocated, so a small file declaring a huge image (a decoder
// bomb) costs nothing.

#include <cstdint>

namespace vellum {

/// An image's size in pixels, as its header declares it.
struct ImageSize {
    int width = 0;
    int height = 0;
};

/// Limits and a size hint for one decode.
struct DecodeOptions {
    /// The most pixels the decoded pixmap may hold; a larger one is an ErrorCode::kLimit error,
    /// found from the header before any pixel is allocated. Decoders that can scale while
    /// decoding go below min_width × min_height to stay within it. Default: 2^28 (1 GiB of
    /// RGBA8).
    std::uint64_t max_pixels = std::uint64_t{1} << 28;
    /// The smallest size the caller needs, in pixels; 0 or less: the full size. A decoder that
    /// can scale while decoding (JPEG: n/8 for n = 1..8, through libjpeg's DCT scaling) decodes
    /// at the smallest of its sizes that is at least this large on both sides; others decode
    /// at full size. Default: 0 (full size).
    int min_width = 0;
    int min_height = 0;
};

}  // namespace vellum
