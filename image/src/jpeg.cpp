// JPEG decoding through libjpeg (libjpeg-turbo on Debian). libjpeg reports fatal errors by
// calling error_exit, which must not return: it longjmps back here. The frame that calls
// setjmp (decode_into) holds only trivially destructible state, and the output buffer is
// owned by the caller, so the jump skips no destructor.

#include "vellum/image/jpeg.h"

// jpeglib.h needs size_t and FILE declared first.
#include <csetjmp>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <jpeglib.h>

namespace vellum {
namespace {

// The same limit as read_png (image/png.h): 32768 a side.
constexpr JDIMENSION kMaxSide = 32768;

struct ErrorState {
    jpeg_error_mgr mgr;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
};

void on_error_exit(j_common_ptr cinfo) {
    auto* state = reinterpret_cast<ErrorState*>(cinfo->err);
    (*cinfo->err->format_message)(cinfo, state->message);
    std::longjmp(state->jump, 1);
}

// Warnings (corrupt but decodable data) are not fatal: silence libjpeg's stderr output.
void on_output_message(j_common_ptr) {}

enum class Outcome { kOk, kInvalid, kTooLarge };

// Decodes into `rgb` (3 bytes a pixel, rows top-down).
Outcome decode_into(const std::uint8_t* data, std::size_t size, std::vector<std::uint8_t>& rgb,
                    int& width, int& height, char (&message)[JMSG_LENGTH_MAX]) {
    jpeg_decompress_struct cinfo;
    ErrorState err;
    cinfo.err = jpeg_std_error(&err.mgr);
    err.mgr.error_exit = on_error_exit;
    err.mgr.output_message = on_output_message;
    err.message[0] = '\0';
    if (setjmp(err.jump) != 0) {
        std::memcpy(message, err.message, sizeof message);
        jpeg_destroy_decompress(&cinfo);
        return Outcome::kInvalid;
    }
    jpeg_create_decompress(&cinfo);
    jpeg_mem_src(&cinfo, data, static_cast<unsigned long>(size));
    jpeg_read_header(&cinfo, TRUE);
    // CMYK and YCCK come out as (inverted, Adobe) CMYK; everything else as RGB.
    const bool cmyk = cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK;
    cinfo.out_color_space = cmyk ? JCS_CMYK : JCS_RGB;
    jpeg_start_decompress(&cinfo);
    if (cinfo.output_width > kMaxSide || cinfo.output_height > kMaxSide) {
        jpeg_destroy_decompress(&cinfo);
        return Outcome::kTooLarge;
    }
    width = static_cast<int>(cinfo.output_width);
    height = static_cast<int>(cinfo.output_height);
    const auto components = static_cast<std::size_t>(cinfo.output_components);
    const std::size_t row_bytes = static_cast<std::size_t>(cinfo.output_width) * components;
    rgb.assign(row_bytes * cinfo.output_height, 0x80);
    while (cinfo.output_scanline < cinfo.output_height) {
        JSAMPROW row = rgb.data() + static_cast<std::size_t>(cinfo.output_scanline) * row_bytes;
        jpeg_read_scanlines(&cinfo, &row, 1);
    }
    jpeg_finish_decompress(&cinfo);
    jpeg_destroy_decompress(&cinfo);
    if (cmyk) {
        // Adobe writes inverted CMYK: r = c·k/255 with the stored (inverted) values.
        std::vector<std::uint8_t> out(static_cast<std::size_t>(width) *
                                      static_cast<std::size_t>(height) * 3);
        for (std::size_t i = 0, o = 0; i + 3 < rgb.size(); i += 4, o += 3) {
            const unsigned k = rgb[i + 3];
            for (std::size_t c = 0; c < 3; ++c) {
                out[o + c] = static_cast<std::uint8_t>((rgb[i + c] * k + 127) / 255);
            }
        }
        rgb.swap(out);
    }
    return Outcome::kOk;
}

}  // namespace

Result<Pixmap> decode_jpeg(std::span<const std::uint8_t> bytes) {
    if (bytes.size() < 4 || bytes[0] != 0xFF || bytes[1] != 0xD8) {
        return make_error(ErrorCode::kParse, "jpeg: not a JPEG (no SOI marker)");
    }
    std::vector<std::uint8_t> rgb;
    int width = 0, height = 0;
    char message[JMSG_LENGTH_MAX] = {};
    switch (decode_into(bytes.data(), bytes.size(), rgb, width, height, message)) {
        case Outcome::kInvalid:
            return make_error(ErrorCode::kParse, std::string("jpeg: ") + message);
        case Outcome::kTooLarge:
            return make_error(ErrorCode::kLimit, "jpeg: larger than 32768 px a side");
        case Outcome::kOk:
            break;
    }
    Pixmap out(width, height);
    const std::uint8_t* src = rgb.data();
    for (int y = 0; y < height; ++y) {
        for (Rgba8& p : out.row(y)) {
            p = Rgba8{src[0], src[1], src[2], 255};
            src += 3;
        }
    }
    return out;
}

}  // namespace vellum
