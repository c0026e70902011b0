#pragma once

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "vellum/base/result.h"
#include "vellum/image/decode_options.h"
#include "vellum/image/pixmap.h"

namespace vellum {

/// Reads a PNG file (any bit depth, colour type or interlacing libpng accepts) into a
/// premultiplied RGBA8 pixmap. Errors: kIo when the file cannot be read, kParse when it is not a
/// valid PNG, kLimit when it is larger than 32768×32768 or 1 GiB decoded.
Result<Pixmap> read_png(const std::string& path);
/// Reads a PNG from memory. The size the header (IHDR) declares is checked against the limits
/// above and options.max_pixels before any pixel is allocated (kLimit); PNG cannot scale while
/// decoding, so options.min_width/min_height are not used.
Result<Pixmap> decode_png(std::span<const std::uint8_t> bytes, const DecodeOptions& options = {});
/// The size a PNG's header declares, without decoding any pixel. Errors as decode_png's
/// (kParse; kLimit past 32768 a side).
Result<ImageSize> png_size(std::span<const std::uint8_t> bytes);

/// Writes `pixmap` as 8-bit straight RGBA (PNG is unpremultiplied). `path` "-" writes stdout.
/// On failure no partial file is left behind.
Status write_png(const Pixmap& pixmap, const std::string& path);
/// Encodes to memory.
Result<std::vector<std::uint8_t>> encode_png(const Pixmap& pixmap);

/// Writes a PNG a band of rows at a time, so an image far larger than memory can be written
/// (the GL backend's tiled output). Rows are premultiplied RGBA8 of the declared width.
class PngStreamWriter {
  public:
    PngStreamWriter() = default;
    ~PngStreamWriter();
    PngStreamWriter(const PngStreamWriter&) = delete;
    PngStreamWriter& operator=(const PngStreamWriter&) = delete;

    /// Opens `path` ("-" for stdout) for a width×height image.
    Status open(const std::string& path, int width, int height);
    /// Appends rows; the total must reach exactly the declared height before finish().
    Status write_rows(const Pixmap& band);
    /// Completes the file. Without it (or on any error) the destructor removes the partial
    /// file.
    Status finish();

  private:
    struct State;
    State* state_ = nullptr;
};

}  // namespace vellum
