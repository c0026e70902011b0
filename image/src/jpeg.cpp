// JPEG decoding through libjpeg (libjpeg-turbo on Debian). libjpeg reports fatal errors by
// calling error_exit, which must not return: it longjmps back here. Every libjpeg call lives in
// one of the small "guarded" functions below: each sets its own jump target and holds only
// trivially destructible state, and the buffers they fill are owned by the caller, so a jump
// skips no destructor.
//
// Memory is bounded before it is spent: the header is read first, the output size (scaled by
// n/8 through libjpeg's DCT scaling when less is needed) is checked against
// DecodeOptions::max_pixels, and libjpeg's own whole-image buffers (progressive and
// multi-scan files keep every coefficient of the full-size image) are capped through
// max_memory_to_use, past which libjpeg fails cleanly (it has no backing store).

#include "vellum/image/jpeg.h"

// jpeglib.h needs size_t and FILE declared first.
#include <algorithm>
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
// libjpeg's whole-image coefficient buffers may take this many bytes per pixel of the decoded
// budget (a full-size progressive 4:4:4 file needs 6: three 16-bit coefficients a pixel), with
// this floor, so a small budget still decodes ordinary progressive photos.
constexpr std::uint64_t kLibjpegBytesPerBudgetPixel = 8;
constexpr std::uint64_t kMinLibjpegMemory = std::uint64_t{64} << 20;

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

// The decompressor and its error state, trivially destructible (a longjmp may skip it); the
// caller's Decoder destroys it.
struct Context {
    jpeg_decompress_struct cinfo;
    ErrorState err;
    bool created;
};

// Creates the decompressor and reads the header. False on error (message in ctx->err).
bool guarded_read_header(Context* ctx, const std::uint8_t* data, std::size_t size,
                         std::uint64_t memory_limit) {
    ctx->cinfo.err = jpeg_std_error(&ctx->err.mgr);
    ctx->err.mgr.error_exit = on_error_exit;
    ctx->err.mgr.output_message = on_output_message;
    ctx->err.message[0] = '\0';
    if (setjmp(ctx->err.jump) != 0) return false;
    jpeg_create_decompress(&ctx->cinfo);
    ctx->created = true;
    ctx->cinfo.mem->max_memory_to_use = static_cast<long>(memory_limit);
    jpeg_mem_src(&ctx->cinfo, data, static_cast<unsigned long>(size));
    jpeg_read_header(&ctx->cinfo, TRUE);
    return true;
}

// Sets the scale and output colour space and computes the output size.
bool guarded_prepare(Context* ctx, unsigned scale_eighths) {
    if (setjmp(ctx->err.jump) != 0) return false;
    // CMYK and YCCK come out as (inverted, Adobe) CMYK; everything else as RGB.
    const bool cmyk =
        ctx->cinfo.jpeg_color_space == JCS_CMYK || ctx->cinfo.jpeg_color_space == JCS_YCCK;
    ctx->cinfo.out_color_space = cmyk ? JCS_CMYK : JCS_RGB;
    ctx->cinfo.scale_num = scale_eighths;
    ctx->cinfo.scale_denom = 8;
    jpeg_calc_output_dimensions(&ctx->cinfo);
    return true;
}

// Decodes every scanline, each through `row` (output_width × output_components bytes), into
// `out` (output_width × output_height RGBA8 pixels, rows top-down).
bool guarded_decode(Context* ctx, JSAMPLE* row, Rgba8* out) {
    if (setjmp(ctx->err.jump) != 0) return false;
    jpeg_start_decompress(&ctx->cinfo);
    const std::size_t width = ctx->cinfo.output_width;
    const bool cmyk = ctx->cinfo.output_components == 4;
    while (ctx->cinfo.output_scanline < ctx->cinfo.output_height) {
        Rgba8* dst = out + static_cast<std::size_t>(ctx->cinfo.output_scanline) * width;
        JSAMPROW rows[1] = {row};
        if (jpeg_read_scanlines(&ctx->cinfo, rows, 1) != 1) break;  // the rest stays grey
        const JSAMPLE* src = row;
        for (std::size_t x = 0; x < width; ++x, ++dst) {
            if (cmyk) {
                // Adobe writes inverted CMYK: r = c·k/255 with the stored (inverted) values.
                const unsigned k = src[3];
                *dst = Rgba8{static_cast<std::uint8_t>((src[0] * k + 127) / 255),
                             static_cast<std::uint8_t>((src[1] * k + 127) / 255),
                             static_cast<std::uint8_t>((src[2] * k + 127) / 255), 255};
                src += 4;
            } else {
                *dst = Rgba8{src[0], src[1], src[2], 255};
                src += 3;
            }
        }
    }
    jpeg_finish_decompress(&ctx->cinfo);
    return true;
}

// Owns the context for the C++ side.
struct Decoder {
    Context ctx{};
    ~Decoder() {
        if (ctx.created) jpeg_destroy_decompress(&ctx.cinfo);
    }
};

// libjpeg's output size for a side of `full` pixels scaled by n/8 (jdiv_round_up).
std::uint64_t scaled(JDIMENSION full, unsigned n) { return (std::uint64_t{full} * n + 7) / 8; }

// The scale in eighths: the smallest at least `options`' size on both sides, then smaller
// while the result passes max_pixels; 0 when even 1/8 does.
unsigned choose_scale(JDIMENSION w, JDIMENSION h, const DecodeOptions& options) {
    unsigned n = 8;
    if (options.min_width > 0 || options.min_height > 0) {
        const auto min_w = static_cast<std::uint64_t>(std::max(options.min_width, 1));
        const auto min_h = static_cast<std::uint64_t>(std::max(options.min_height, 1));
        n = 1;
        while (n < 8 && (scaled(w, n) < min_w || scaled(h, n) < min_h)) ++n;
    }
    while (n > 0 && scaled(w, n) * scaled(h, n) > options.max_pixels) --n;
    return n;
}

Error parse_error(const Context& ctx) {
    return make_error(ErrorCode::kParse, std::string("jpeg: ") + ctx.err.message);
}

Result<ImageSize> read_size(Decoder& d, std::span<const std::uint8_t> bytes,
                            std::uint64_t memory_limit) {
    if (bytes.size() < 4 || bytes[0] != 0xFF || bytes[1] != 0xD8) {
        return make_error(ErrorCode::kParse, "jpeg: not a JPEG (no SOI marker)");
    }
    if (!guarded_read_header(&d.ctx, bytes.data(), bytes.size(), memory_limit)) {
        return parse_error(d.ctx);
    }
    const JDIMENSION w = d.ctx.cinfo.image_width;
    const JDIMENSION h = d.ctx.cinfo.image_height;
    if (w > kMaxSide || h > kMaxSide) {
        return make_error(ErrorCode::kLimit, "jpeg: image " + std::to_string(w) + "x" +
                                                 std::to_string(h) +
                                                 " is larger than 32768 px a side (limit)");
    }
    return ImageSize{static_cast<int>(w), static_cast<int>(h)};
}

}  // namespace

ImageSize jpeg_decoded_size(ImageSize full, const DecodeOptions& options) {
    if (full.width <= 0 || full.height <= 0) return {};
    const auto w = static_cast<JDIMENSION>(full.width);
    const auto h = static_cast<JDIMENSION>(full.height);
    const unsigned n = choose_scale(w, h, options);
    if (n == 0) return {};
    return ImageSize{static_cast<int>(scaled(w, n)), static_cast<int>(scaled(h, n))};
}

Result<ImageSize> jpeg_size(std::span<const std::uint8_t> bytes) {
    Decoder d;
    return read_size(d, bytes, kMinLibjpegMemory);
}

Result<Pixmap> decode_jpeg(std::span<const std::uint8_t> bytes, const DecodeOptions& options) {
    const std::uint64_t memory_limit =
        std::max(kMinLibjpegMemory, std::min(options.max_pixels, std::uint64_t{1} << 40) *
                                        kLibjpegBytesPerBudgetPixel);
    Decoder d;
    Result<ImageSize> size = read_size(d, bytes, memory_limit);
    if (!size) return size.error();
    const auto w = static_cast<JDIMENSION>(size->width);
    const auto h = static_cast<JDIMENSION>(size->height);
    const unsigned n = choose_scale(w, h, options);
    if (n == 0) {
        return make_error(ErrorCode::kLimit,
                          "jpeg: image " + std::to_string(w) + "x" + std::to_string(h) +
                              " exceeds the decoded-pixel budget of " +
                              std::to_string(options.max_pixels) + " even at 1/8 scale (limit)");
    }
    if (!guarded_prepare(&d.ctx, n)) return parse_error(d.ctx);
    const jpeg_decompress_struct& c = d.ctx.cinfo;
    // libjpeg's own arithmetic must agree with ours; anything else is refused, not trusted.
    if (c.output_width != scaled(w, n) || c.output_height != scaled(h, n) ||
        (c.output_components != 3 && c.output_components != 4)) {
        return make_error(ErrorCode::kUnsupported, "jpeg: unexpected output layout");
    }
    // Rows libjpeg does not deliver (cut data) stay mid-grey, as libjpeg fills them.
    Pixmap out(static_cast<int>(c.output_width), static_cast<int>(c.output_height));
    out.fill(Rgba8{128, 128, 128, 255});
    std::vector<JSAMPLE> row(static_cast<std::size_t>(c.output_width) *
                             static_cast<std::size_t>(c.output_components));
    if (!guarded_decode(&d.ctx, row.data(), out.pixels().data())) return parse_error(d.ctx);
    return out;
}

}  // namespace vellum
