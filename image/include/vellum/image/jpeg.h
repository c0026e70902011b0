#pragma once

#include <cstdint>
#include <span>

#include "vellum/base/result.h"
#include "vellum/image/pixmap.h"

namespace vellum {

/// Decodes a JPEG (baseline or progressive; greyscale, YCbCr, RGB or CMYK, through libjpeg)
/// from memory into an opaque premultiplied RGBA8 pixmap. Errors: kParse when the data is not a
/// valid JPEG (the message is libjpeg's), kLimit when it is larger than 32768×32768 pixels.
/// Truncated data decodes as far as it goes, the rest grey, as libjpeg does.
Result<Pixmap> decode_jpeg(std::span<const std::uint8_t> bytes);

}  // namespace vellum
