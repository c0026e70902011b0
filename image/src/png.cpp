// PNG reading and writing through libpng.
//
// libpng reports errors by longjmp. A longjmp that skips a frame with a non-trivial destructor
// is undefined behaviour in C++, so every libpng call lives in one of the small "guarded"
// functions below: each sets its own jump target, has only trivial locals and calls nothing
// that owns resources. The C++ code around them allocates, converts and turns failures into
// Result errors.

#include "vellum/image/png.h"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "output_file.h"

namespace vellum {
namespace {

// Documented limits (png.h): 32768 pixels a side and 1 GiB decoded.
constexpr std::uint32_t kMaxSide = 32768;
constexpr std::uint64_t kMaxDecodedBytes = std::uint64_t{1} << 30;

// ---------------------------------------------------------------------------------------------
// Pixel conversion. Premultiplying rounds to nearest: (c·a + 127) / 255 is round(c·a / 255)
// for integers, exact for a = 0 and a = 255.

std::uint8_t premultiply(std::uint8_t c, std::uint8_t a) {
    return static_cast<std::uint8_t>((static_cast<unsigned>(c) * a + 127u) / 255u);
}

// The inverse, rounded to nearest and clamped (a premultiplied channel may exceed alpha in
// a malformed pixmap): round(c·255 / a) = (c·255 + a/2) / a.
std::uint8_t unpremultiply(std::uint8_t c, std::uint8_t a) {
    if (a == 0) return 0;
    if (a == 255) return c;
    const unsigned v = (static_cast<unsigned>(c) * 255u + a / 2u) / a;
    return static_cast<std::uint8_t>(v > 255u ? 255u : v);
}

void unpremultiply_row(std::span<const Rgba8> src, std::uint8_t* dst) {
    for (const Rgba8& p : src) {
        *dst++ = unpremultiply(p.r, p.a);
        *dst++ = unpremultiply(p.g, p.a);
        *dst++ = unpremultiply(p.b, p.a);
        *dst++ = p.a;
    }
}

// ---------------------------------------------------------------------------------------------
// Shared error plumbing. The context structs are trivial so a longjmp may skip them.

struct ErrorSink {
    char message[256];
    bool failed;
};

extern "C" void on_png_error(png_structp png, png_const_charp msg) {
    auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
    std::snprintf(sink->message, sizeof sink->message, "%s", msg != nullptr ? msg : "error");
    sink->failed = true;
    png_longjmp(png, 1);
}

// Warnings (bad CRC in an ancillary chunk, unknown sRGB profile) do not stop decoding.
extern "C" void on_png_warning(png_structp, png_const_charp) {}

// ---------------------------------------------------------------------------------------------
// Reading.

struct MemoryReader {
    const std::uint8_t* data;
    std::size_t size;
    std::size_t pos;
};

extern "C" void read_from_memory(png_structp png, png_bytep out, png_size_t n) {
    auto* r = static_cast<MemoryReader*>(png_get_io_ptr(png));
    if (n > r->size - r->pos) png_error(png, "unexpected end of data");
    std::memcpy(out, r->data + r->pos, n);
    r->pos += n;
}

struct ReadContext {
    ErrorSink err;
    MemoryReader reader;
    png_structp png;
    png_infop info;
    png_uint_32 width;
    png_uint_32 height;
    png_size_t rowbytes;
};

// Creates the read structs, reads the header and sets up the transforms that turn every
// colour type and depth into 8-bit RGBA. False on error (message in ctx->err).
bool guarded_read_header(ReadContext* ctx) {
    ctx->png =
        png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx->err, on_png_error, on_png_warning);
    if (ctx->png == nullptr) return false;
    ctx->info = png_create_info_struct(ctx->png);
    if (ctx->info == nullptr) return false;
    if (setjmp(png_jmpbuf(ctx->png))) return false;

    png_set_read_fn(ctx->png, &ctx->reader, read_from_memory);
    // libpng's own default caps the width at 1e6; we check our documented limit after the
    // header instead, so that an oversized image reports kLimit rather than a parse error.
    png_set_user_limits(ctx->png, 0x7fffffff, 0x7fffffff);
    png_read_info(ctx->png, ctx->info);
    ctx->width = png_get_image_width(ctx->png, ctx->info);
    ctx->height = png_get_image_height(ctx->png, ctx->info);
    if (ctx->width > kMaxSide || ctx->height > kMaxSide ||
        std::uint64_t{ctx->width} * ctx->height * 4u > kMaxDecodedBytes) {
        return true;  // The caller reports kLimit before reading any pixels.
    }

    const int color_type = png_get_color_type(ctx->png, ctx->info);
    // Palette → RGB, grey below 8 bits → 8 bits, tRNS → an alpha channel.
    png_set_expand(ctx->png);
    // 16 → 8 bits rounding to nearest (png_set_strip_16 would truncate).
    png_set_scale_16(ctx->png);
    if (color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_GRAY_ALPHA) {
        png_set_gray_to_rgb(ctx->png);
    }
    // Opaque after expansion: add alpha = 255. Images with tRNS gain alpha from the expand.
    if ((color_type & PNG_COLOR_MASK_ALPHA) == 0 &&
        png_get_valid(ctx->png, ctx->info, PNG_INFO_tRNS) == 0) {
        png_set_add_alpha(ctx->png, 0xff, PNG_FILLER_AFTER);
    }
    // Adam7: libpng de-interlaces when the whole image is read with png_read_image.
    png_set_interlace_handling(ctx->png);
    png_read_update_info(ctx->png, ctx->info);
    ctx->rowbytes = png_get_rowbytes(ctx->png, ctx->info);
    return true;
}

// Reads every row into `rows` (height pointers to rowbytes each) and the trailing chunks.
bool guarded_read_image(ReadContext* ctx, png_bytepp rows) {
    if (setjmp(png_jmpbuf(ctx->png))) return false;
    png_read_image(ctx->png, rows);
    png_read_end(ctx->png, nullptr);
    return true;
}

// Owns the read structs for the C++ side.
struct ReadStructs {
    ReadContext ctx{};
    ~ReadStructs() {
        if (ctx.png != nullptr) {
            png_destroy_read_struct(&ctx.png, ctx.info != nullptr ? &ctx.info : nullptr, nullptr);
        }
    }
};

// ---------------------------------------------------------------------------------------------
// Writing: one encoder for files, stdout and memory, fed a row at a time.

struct WriteContext {
    ErrorSink err;
    png_structp png;
    png_infop info;
    std::FILE* file;                    // Null when writing to memory.
    std::vector<std::uint8_t>* memory;  // Null when writing to a file.
};

extern "C" void write_to_sink(png_structp png, png_bytep data, png_size_t n) {
    auto* ctx = static_cast<WriteContext*>(png_get_io_ptr(png));
    if (ctx->file != nullptr) {
        if (std::fwrite(data, 1, n, ctx->file) != n) png_error(png, std::strerror(errno));
    } else {
        ctx->memory->insert(ctx->memory->end(), data, data + n);
    }
}

extern "C" void flush_sink(png_structp png) {
    auto* ctx = static_cast<WriteContext*>(png_get_io_ptr(png));
    if (ctx->file != nullptr) std::fflush(ctx->file);
}

bool guarded_write_header(WriteContext* ctx, png_uint_32 width, png_uint_32 height) {
    ctx->png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, &ctx->err, on_png_error, on_png_warning);
    if (ctx->png == nullptr) return false;
    ctx->info = png_create_info_struct(ctx->png);
    if (ctx->info == nullptr) return false;
    if (setjmp(png_jmpbuf(ctx->png))) return false;
    png_set_write_fn(ctx->png, ctx, write_to_sink, flush_sink);
    png_set_user_limits(ctx->png, 0x7fffffff, 0x7fffffff);
    png_set_IHDR(ctx->png, ctx->info, width, height, 8, PNG_COLOR_TYPE_RGB_ALPHA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(ctx->png, ctx->info);
    return true;
}

bool guarded_write_row(WriteContext* ctx, png_const_bytep row) {
    if (setjmp(png_jmpbuf(ctx->png))) return false;
    png_write_row(ctx->png, row);
    return true;
}

bool guarded_write_end(WriteContext* ctx) {
    if (setjmp(png_jmpbuf(ctx->png))) return false;
    png_write_end(ctx->png, nullptr);
    return true;
}

Error png_failure(ErrorCode code, const std::string& where, const ErrorSink& err) {
    return make_error(code, where + ": " + (err.failed ? err.message : "libpng out of memory"));
}

// Output files (the temporary sibling, write-through for devices): output_file.h.
using detail::OutputFile;

// A PNG encoder over WriteContext that owns the libpng structs.
class Encoder {
  public:
    Encoder() = default;
    Encoder(const Encoder&) = delete;
    Encoder& operator=(const Encoder&) = delete;
    ~Encoder() {
        if (ctx_.png != nullptr) {
            png_destroy_write_struct(&ctx_.png, ctx_.info != nullptr ? &ctx_.info : nullptr);
        }
    }

    Status start(std::FILE* file, std::vector<std::uint8_t>* memory, int width, int height,
                 const std::string& where) {
        where_ = where;
        if (width <= 0 || height <= 0) {
            return make_error(ErrorCode::kInvalid, where + ": cannot encode an empty image (" +
                                                       std::to_string(width) + "x" +
                                                       std::to_string(height) + ")");
        }
        ctx_.file = file;
        ctx_.memory = memory;
        width_ = width;
        height_ = height;
        row_.resize(static_cast<std::size_t>(width) * 4);
        if (!guarded_write_header(&ctx_, static_cast<png_uint_32>(width),
                                  static_cast<png_uint_32>(height))) {
            return png_failure(ErrorCode::kIo, where_, ctx_.err);
        }
        return Ok{};
    }

    int rows_written() const { return rows_; }

    Status write_row(std::span<const Rgba8> pixels) {
        if (rows_ >= height_) {
            return make_error(ErrorCode::kInvalid,
                              where_ + ": more rows than the declared " + std::to_string(height_));
        }
        unpremultiply_row(pixels, row_.data());
        if (!guarded_write_row(&ctx_, row_.data())) {
            return png_failure(ErrorCode::kIo, where_, ctx_.err);
        }
        ++rows_;
        return Ok{};
    }

    Status end() {
        if (rows_ != height_) {
            return make_error(ErrorCode::kInvalid, where_ + ": " + std::to_string(rows_) +
                                                       " rows written of " +
                                                       std::to_string(height_));
        }
        if (!guarded_write_end(&ctx_)) return png_failure(ErrorCode::kIo, where_, ctx_.err);
        return Ok{};
    }

  private:
    WriteContext ctx_{};
    std::string where_;
    std::vector<std::uint8_t> row_;  // One unpremultiplied row: memory stays bounded.
    int width_ = 0;
    int height_ = 0;
    int rows_ = 0;
};

Status encode_all(Encoder& encoder, const Pixmap& pixmap) {
    for (int y = 0; y < pixmap.height(); ++y) {
        if (Status s = encoder.write_row(pixmap.row(y)); !s) return s;
    }
    return encoder.end();
}

}  // namespace

// The first chunk whose declared length runs past the data, described; nullopt when every
// chunk up to IEND (or the end) fits. libpng allocates and zeroes a text chunk's declared
// length before it reads the data: a 147-byte data: URI the fuzzer made declared a 224 MB tEXt
// and cost a second and 277 MB of memory before failing; no chunk can be longer than its file.
std::optional<std::string> chunk_past_the_end(std::span<const std::uint8_t> bytes) {
    std::size_t at = 8;  // past the signature
    while (bytes.size() - at >= 8) {
        const std::uint32_t length = (std::uint32_t{bytes[at]} << 24) |
                                     (std::uint32_t{bytes[at + 1]} << 16) |
                                     (std::uint32_t{bytes[at + 2]} << 8) | bytes[at + 3];
        const std::string type(reinterpret_cast<const char*>(bytes.data() + at + 4), 4);
        // Length, type, data and CRC.
        if (std::uint64_t{length} + 12u > bytes.size() - at) {
            return "chunk '" + type + "' declares " + std::to_string(length) +
                   " bytes, past the end of the data";
        }
        if (type == "IEND") break;
        at += std::size_t{length} + 12u;
    }
    return std::nullopt;
}

Result<Pixmap> decode_png(std::span<const std::uint8_t> bytes) {
    const std::string where = "PNG";
    if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) {
        return make_error(ErrorCode::kParse, where + ": not a PNG file (bad signature)");
    }
    if (std::optional<std::string> bad = chunk_past_the_end(bytes)) {
        return make_error(ErrorCode::kParse, where + ": " + *bad);
    }
    ReadStructs rs;
    rs.ctx.reader = MemoryReader{bytes.data(), bytes.size(), 0};
    if (!guarded_read_header(&rs.ctx)) return png_failure(ErrorCode::kParse, where, rs.ctx.err);
    if (rs.ctx.width > kMaxSide || rs.ctx.height > kMaxSide ||
        std::uint64_t{rs.ctx.width} * rs.ctx.height * 4u > kMaxDecodedBytes) {
        return make_error(ErrorCode::kLimit, where + ": image " + std::to_string(rs.ctx.width) +
                                                 "x" + std::to_string(rs.ctx.height) +
                                                 " exceeds the 32768 px / 1 GiB limit");
    }
    const int width = static_cast<int>(rs.ctx.width);
    const int height = static_cast<int>(rs.ctx.height);
    if (rs.ctx.rowbytes != static_cast<std::size_t>(width) * 4) {
        // The transforms above always give RGBA8; anything else is a libpng surprise.
        return make_error(ErrorCode::kUnsupported, where + ": unexpected decoded row layout");
    }
    Pixmap pixmap(width, height);
    std::vector<png_bytep> rows(static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y) {
        rows[static_cast<std::size_t>(y)] = reinterpret_cast<png_bytep>(pixmap.row(y).data());
    }
    if (!guarded_read_image(&rs.ctx, rows.data())) {
        return png_failure(ErrorCode::kParse, where, rs.ctx.err);
    }
    for (Rgba8& p : pixmap.pixels()) {
        p.r = premultiply(p.r, p.a);
        p.g = premultiply(p.g, p.a);
        p.b = premultiply(p.b, p.a);
    }
    return pixmap;
}

Result<Pixmap> read_png(const std::string& path) {
    std::FILE* f = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
    if (f == nullptr) {
        return make_error(ErrorCode::kIo, path + ": cannot open: " + std::strerror(errno));
    }
    std::vector<std::uint8_t> bytes;
    std::uint8_t buffer[65536];
    bool read_error = false;
    for (;;) {
        const std::size_t n = std::fread(buffer, 1, sizeof buffer, f);
        bytes.insert(bytes.end(), buffer, buffer + n);
        if (n < sizeof buffer) {
            read_error = std::ferror(f) != 0;
            break;
        }
        // A compressed PNG is smaller than its decoded size, so the decoded limit bounds it.
        if (bytes.size() > kMaxDecodedBytes) {
            if (f != stdin) std::fclose(f);
            return make_error(ErrorCode::kLimit, path + ": file larger than 1 GiB");
        }
    }
    const int saved_errno = errno;
    if (f != stdin) std::fclose(f);
    if (read_error) {
        return make_error(ErrorCode::kIo, path + ": read failed: " + std::strerror(saved_errno));
    }
    Result<Pixmap> result = decode_png(bytes);
    if (!result) {
        Error e = result.error();
        // Name the file rather than the generic "PNG" prefix.
        if (e.message.rfind("PNG: ", 0) == 0) e.message = path + ": " + e.message.substr(5);
        return e;
    }
    return result;
}

Status write_png(const Pixmap& pixmap, const std::string& path) {
    if (pixmap.empty()) {
        return make_error(ErrorCode::kInvalid, path + ": cannot write an empty image");
    }
    OutputFile out;
    if (Status s = out.open(path); !s) return s;
    {
        Encoder encoder;
        if (Status s = encoder.start(out.file(), nullptr, pixmap.width(), pixmap.height(), path);
            !s) {
            return s;  // `out` removes the temporary file.
        }
        if (Status s = encode_all(encoder, pixmap); !s) return s;
    }
    return out.commit();
}

Result<std::vector<std::uint8_t>> encode_png(const Pixmap& pixmap) {
    std::vector<std::uint8_t> bytes;
    Encoder encoder;
    if (Status s = encoder.start(nullptr, &bytes, pixmap.width(), pixmap.height(), "PNG"); !s) {
        return s.error();
    }
    if (Status s = encode_all(encoder, pixmap); !s) return s.error();
    return bytes;
}

// ---------------------------------------------------------------------------------------------
// PngStreamWriter

struct PngStreamWriter::State {
    OutputFile out;
    Encoder encoder;  // Declared after `out`: destroyed first, while the file is still open.
    int width = 0;
};

PngStreamWriter::~PngStreamWriter() { delete state_; }

Status PngStreamWriter::open(const std::string& path, int width, int height) {
    delete state_;
    state_ = nullptr;
    if (width <= 0 || height <= 0) {
        return make_error(ErrorCode::kInvalid, path + ": cannot write an empty image");
    }
    auto* state = new State;
    if (Status s = state->out.open(path); !s) {
        delete state;
        return s;
    }
    if (Status s = state->encoder.start(state->out.file(), nullptr, width, height, path); !s) {
        delete state;
        return s;
    }
    state->width = width;
    state_ = state;
    return Ok{};
}

Status PngStreamWriter::write_rows(const Pixmap& band) {
    if (state_ == nullptr) {
        return make_error(ErrorCode::kInvalid, "PngStreamWriter: not open (or failed earlier)");
    }
    Status status = Ok{};
    if (band.width() != state_->width) {
        status = make_error(ErrorCode::kInvalid, "PngStreamWriter: band width " +
                                                     std::to_string(band.width()) +
                                                     " != " + std::to_string(state_->width));
    }
    for (int y = 0; status && y < band.height(); ++y)
        status = state_->encoder.write_row(band.row(y));
    if (!status) {
        // libpng's state is undefined after an error: give up now and remove the partial file.
        delete state_;
        state_ = nullptr;
    }
    return status;
}

Status PngStreamWriter::finish() {
    if (state_ == nullptr) {
        return make_error(ErrorCode::kInvalid, "PngStreamWriter: not open (or failed earlier)");
    }
    Status s = state_->encoder.end();
    if (s) s = state_->out.commit();
    delete state_;  // On failure this removes the partial file.
    state_ = nullptr;
    return s;
}

}  // namespace vellum
