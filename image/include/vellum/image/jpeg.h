#pragma once

#include <cstdint>
#include <span>

#include "vellum/base/result.h"
#include "vellum/image/decode_options.h"
#include "vellum/image/pixmap.h"

namespace vellum {

/// Decodes a JPEG (baseline or progressive; greyscale, YCbCr, RGB or CMYK, through libjpeg)
/// from memory into an opaque premultiplied RGBA8 pixmap, scaled down by n/8 (n = 1..8) when
/// `options` asks for less than the full size (DecodeOptions::min_width/min_height) or the full
/// size would pass options.max_pixels. The size is checked from the header before any pixel is
/// allocated. Errors: kParse when the data is not a valid JPEG (the message is libjpeg's),
/// kLimit when it is larger than 32768×32768 pixels or, even at 1/8, than options.max_pixels.
/// Truncated data decodes as far as it goes, the rest grey, as libjpeg does.
Result<Pixmap> decode_jpeg(std::span<const std::uint8_t> bytes, const DecodeOptions& options = {});

/// The size decode_jpeg makes of a JPEG whose header declares `full` (n/8 of it, rounded up, for
/// the n it chooses from `options`); {0, 0} when even 1/8 passes options.max_pixels. Callers use
/// it to share one decode among requests that come to the same size.
ImageSize jpeg_decoded_size(ImageSize full, const DecodeOptions& options);

/// The size a JPEG's header declares (its frame header), without decoding any pixel. Errors as
/// decode_jpeg's (kParse; kLimit past 32768 a side).
Result<ImageSize> jpeg_size(std::span<const std::uint8_t> bytes);

}  // namespace vellum
