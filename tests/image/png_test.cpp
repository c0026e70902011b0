// PNG reading and writing: rounding of premultiplication, every colour type libpng offers,
// errors and the no-partial-file rule.

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vellum/image/png.h"

namespace vellum {
namespace {

namespace fs = std::filesystem;

// ---- A raw libpng writer, so tests can make PNGs of any colour type and depth. --------------

struct RawPng {
    int width;
    int height;
    int bit_depth;
    int color_type;
    int interlace;
    const png_color* palette;  // For PNG_COLOR_TYPE_PALETTE.
    int palette_size;
    const png_byte* trns;  // Palette alpha values, or null.
    int trns_count;
    const png_byte* const* rows;  // Packed rows in the file's own format.
    std::vector<std::uint8_t>* out;
};

extern "C" void raw_write(png_structp png, png_bytep data, png_size_t n) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
    out->insert(out->end(), data, data + n);
}
extern "C" void raw_flush(png_structp) {}

// Trivial locals only: libpng may longjmp out of here.
bool write_raw_png_guarded(const RawPng* spec, png_structp png, png_infop info) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_write_fn(png, spec->out, raw_write, raw_flush);
    png_set_IHDR(png, info, static_cast<png_uint_32>(spec->width),
                 static_cast<png_uint_32>(spec->height), spec->bit_depth, spec->color_type,
                 spec->interlace, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (spec->palette != nullptr) png_set_PLTE(png, info, spec->palette, spec->palette_size);
    if (spec->trns != nullptr) png_set_tRNS(png, info, spec->trns, spec->trns_count, nullptr);
    png_write_info(png, info);
    // png_write_image handles the interlace passes itself.
    png_write_image(png, const_cast<png_bytepp>(spec->rows));
    png_write_end(png, nullptr);
    return true;
}

std::vector<std::uint8_t> write_raw_png(const RawPng& spec_in) {
    std::vector<std::uint8_t> out;
    RawPng spec = spec_in;
    spec.out = &out;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    const bool ok = write_raw_png_guarded(&spec, png, info);
    png_destroy_write_struct(&png, &info);
    EXPECT_TRUE(ok);
    return out;
}

// Row pointers into a packed byte buffer.
std::vector<const png_byte*> row_pointers(const std::vector<std::uint8_t>& bytes, int height) {
    std::vector<const png_byte*> rows;
    const std::size_t stride = bytes.size() / static_cast<std::size_t>(height);
    for (int y = 0; y < height; ++y)
        rows.push_back(bytes.data() + stride * static_cast<std::size_t>(y));
    return rows;
}

// Reads the straight RGBA8 bytes of an encoded PNG with libpng's simplified API (8-bit sRGB
// formats are not premultiplied there).
std::vector<std::uint8_t> straight_rgba(const std::vector<std::uint8_t>& png_bytes) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    EXPECT_NE(png_image_begin_read_from_memory(&image, png_bytes.data(), png_bytes.size()), 0);
    image.format = PNG_FORMAT_RGBA;
    std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(image));
    EXPECT_NE(png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr), 0);
    return pixels;
}

std::string out_path(const std::string& name) {
    const fs::path dir = fs::path(VELLUM_TEST_OUT_DIR) / "png";
    fs::create_directories(dir);
    return (dir / name).string();
}

// No file in `dir` whose name starts with `stem` (the temporary sibling included).
bool nothing_named(const fs::path& dir, const std::string& stem) {
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().filename().string().rfind(stem, 0) == 0) return false;
    }
    return true;
}

Rgba8 rgba(int r, int g, int b, int a) {
    return Rgba8{static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g),
                 static_cast<std::uint8_t>(b), static_cast<std::uint8_t>(a)};
}

// ---- Round trips and rounding. ---------------------------------------------------------------

TEST(Png, EveryPremultipliedValueSurvivesARoundTrip) {
    // Pixel (c, a) for every c ≤ a: unpremultiplying rounds to nearest and premultiplying rounds
    // to nearest, and the error of the first, scaled by a/255 < 1, is under half a level, so
    // the round trip is exact. Truncation in either direction breaks this.
    Pixmap pixmap(256, 256);
    for (int a = 0; a < 256; ++a) {
        for (int c = 0; c < 256; ++c) {
            const int v = c <= a ? c : a;
            pixmap.at(c, a) = rgba(v, v / 2, a - v, a);
        }
    }
    auto bytes = encode_png(pixmap);
    ASSERT_TRUE(bytes.ok()) << bytes.error().message;
    auto back = decode_png(*bytes);
    ASSERT_TRUE(back.ok()) << back.error().message;
    ASSERT_EQ(back->width(), 256);
    ASSERT_EQ(back->height(), 256);
    for (int a = 0; a < 256; ++a) {
        for (int c = 0; c < 256; ++c) {
            ASSERT_EQ(back->at(c, a), pixmap.at(c, a)) << "c=" << c << " a=" << a;
        }
    }
}

TEST(Png, WritesStraightAlphaRoundedToNearest) {
    Pixmap pixmap(3, 1);
    pixmap.at(0, 0) = rgba(100, 50, 0, 128);  // 100·255/128 = 199.2, 50·255/128 = 99.6.
    pixmap.at(1, 0) = rgba(1, 0, 0, 2);       // 1·255/2 = 127.5 → 128.
    pixmap.at(2, 0) = rgba(7, 7, 7, 0);       // Invalid premultiplied: alpha 0 writes zeros.
    auto bytes = encode_png(pixmap);
    ASSERT_TRUE(bytes.ok());
    const std::vector<std::uint8_t> px = straight_rgba(*bytes);
    ASSERT_EQ(px.size(), 12u);
    EXPECT_EQ(std::vector<std::uint8_t>(px.begin(), px.begin() + 4),
              (std::vector<std::uint8_t>{199, 100, 0, 128}));
    EXPECT_EQ(std::vector<std::uint8_t>(px.begin() + 4, px.begin() + 8),
              (std::vector<std::uint8_t>{128, 0, 0, 2}));
    EXPECT_EQ(px[11], 0);
}

TEST(Png, ReadsStraightRgbaPremultipliedWithRounding) {
    // (1, 128): 128/255 = 0.502 → 1 (truncation gives 0); (254, 1) → 0.996 → 1;
    // (200, 128) → 100.4 → 100; (255, 255) stays.
    const std::vector<std::uint8_t> raw = {1,   254, 200, 128, 254, 254, 254, 1,
                                           200, 0,   255, 128, 255, 255, 255, 255};
    const auto rows = row_pointers(raw, 1);
    const auto bytes = write_raw_png({4, 1, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
                                      nullptr, 0, nullptr, 0, rows.data(), nullptr});
    auto px = decode_png(bytes);
    ASSERT_TRUE(px.ok()) << px.error().message;
    EXPECT_EQ(px->at(0, 0), rgba(1, 127, 100, 128));
    EXPECT_EQ(px->at(1, 0), rgba(1, 1, 1, 1));
    EXPECT_EQ(px->at(2, 0), rgba(100, 0, 128, 128));
    EXPECT_EQ(px->at(3, 0), rgba(255, 255, 255, 255));
}

TEST(Png, ReadsPaletteWithTransparency) {
    const png_color palette[3] = {{0, 0, 0}, {255, 0, 0}, {0, 0, 255}};
    const png_byte trns[2] = {0, 255};                   // Entry 2 has no tRNS value: opaque.
    const std::vector<std::uint8_t> raw = {0b00011000};  // 2-bit indices 0, 1, 2, 0.
    const auto rows = row_pointers(raw, 1);
    const auto bytes = write_raw_png({4, 1, 2, PNG_COLOR_TYPE_PALETTE, PNG_INTERLACE_NONE, palette,
                                      3, trns, 2, rows.data(), nullptr});
    auto px = decode_png(bytes);
    ASSERT_TRUE(px.ok()) << px.error().message;
    EXPECT_EQ(px->at(0, 0), rgba(0, 0, 0, 0));
    EXPECT_EQ(px->at(1, 0), rgba(255, 0, 0, 255));
    EXPECT_EQ(px->at(2, 0), rgba(0, 0, 255, 255));
    EXPECT_EQ(px->at(3, 0), rgba(0, 0, 0, 0));
}

TEST(Png, ReadsLowDepthGrey) {
    const std::vector<std::uint8_t> raw = {0b00011011};  // 2-bit levels 0, 1, 2, 3.
    const auto rows = row_pointers(raw, 1);
    const auto bytes = write_raw_png({4, 1, 2, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, nullptr, 0,
                                      nullptr, 0, rows.data(), nullptr});
    auto px = decode_png(bytes);
    ASSERT_TRUE(px.ok()) << px.error().message;
    EXPECT_EQ(px->at(0, 0), rgba(0, 0, 0, 255));
    EXPECT_EQ(px->at(1, 0), rgba(85, 85, 85, 255));
    EXPECT_EQ(px->at(2, 0), rgba(170, 170, 170, 255));
    EXPECT_EQ(px->at(3, 0), rgba(255, 255, 255, 255));
}

TEST(Png, ReadsGreyAlpha) {
    const std::vector<std::uint8_t> raw = {200, 128, 10, 255};
    const auto rows = row_pointers(raw, 1);
    const auto bytes = write_raw_png({2, 1, 8, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_INTERLACE_NONE,
                                      nullptr, 0, nullptr, 0, rows.data(), nullptr});
    auto px = decode_png(bytes);
    ASSERT_TRUE(px.ok()) << px.error().message;
    EXPECT_EQ(px->at(0, 0), rgba(100, 100, 100, 128));
    EXPECT_EQ(px->at(1, 0), rgba(10, 10, 10, 255));
}

TEST(Png, Reads16BitRoundedToNearest) {
    // Big-endian 16-bit RGB: 0x12FF/257 = 18.9 → 19 (strip_16 would truncate to 0x12 = 18);
    // 0xFFFF → 255; 0x0080/257 = 0.5 → 0 (just under one half: 128/257).
    const std::vector<std::uint8_t> raw = {0x12, 0xFF, 0xFF, 0xFF, 0x00, 0x80};
    const auto rows = row_pointers(raw, 1);
    const auto bytes = write_raw_png({1, 1, 16, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, nullptr, 0,
                                      nullptr, 0, rows.data(), nullptr});
    auto px = decode_png(bytes);
    ASSERT_TRUE(px.ok()) << px.error().message;
    EXPECT_EQ(px->at(0, 0), rgba(19, 255, 0, 255));
}

TEST(Png, ReadsInterlaced) {
    constexpr int kSize = 11;  // Not a multiple of 8, so every Adam7 pass has partial blocks.
    std::vector<std::uint8_t> raw;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            raw.push_back(static_cast<std::uint8_t>(x * 20));
            raw.push_back(static_cast<std::uint8_t>(y * 20));
            raw.push_back(static_cast<std::uint8_t>(x + y));
        }
    }
    const auto rows = row_pointers(raw, kSize);
    const auto bytes = write_raw_png({kSize, kSize, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_ADAM7,
                                      nullptr, 0, nullptr, 0, rows.data(), nullptr});
    auto px = decode_png(bytes);
    ASSERT_TRUE(px.ok()) << px.error().message;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            ASSERT_EQ(px->at(x, y), rgba(x * 20, y * 20, x + y, 255)) << x << "," << y;
        }
    }
}

// ---- Errors. ---------------------------------------------------------------------------------

TEST(Png, GarbageIsAParseError) {
    const std::vector<std::uint8_t> junk = {'n', 'o', 't', ' ', 'a', ' ', 'p', 'n', 'g', '!'};
    auto px = decode_png(junk);
    ASSERT_FALSE(px.ok());
    EXPECT_EQ(px.error().code, ErrorCode::kParse);
}

TEST(Png, TruncatedAndCorruptFilesAreParseErrors) {
    Pixmap pixmap(16, 16);
    pixmap.fill(rgba(10, 20, 30, 255));
    auto bytes = encode_png(pixmap);
    ASSERT_TRUE(bytes.ok());
    std::vector<std::uint8_t> truncated(bytes->begin(), bytes->begin() + 40);
    auto a = decode_png(truncated);
    ASSERT_FALSE(a.ok());
    EXPECT_EQ(a.error().code, ErrorCode::kParse);
    std::vector<std::uint8_t> corrupt = *bytes;
    corrupt[20] ^= 0xFF;  // Inside IHDR: its CRC no longer matches.
    auto b = decode_png(corrupt);
    ASSERT_FALSE(b.ok());
    EXPECT_EQ(b.error().code, ErrorCode::kParse);
}

TEST(Png, AChunkLongerThanTheDataIsRefusedBeforeAllocating) {
    // The fuzzer's case: a damaged length in a tiny file (libpng would allocate and zero the
    // declared 224 MB for a text chunk before finding the data missing).
    Pixmap pixmap(4, 4);
    pixmap.fill(rgba(10, 20, 30, 255));
    auto bytes = encode_png(pixmap);
    ASSERT_TRUE(bytes.ok());
    std::vector<std::uint8_t> damaged = *bytes;
    // The chunk after IHDR (8 + 25 bytes in): its length field.
    const std::size_t at = 8 + 25;
    damaged[at] = 0x0D;
    damaged[at + 1] = 0x5E;
    damaged[at + 2] = 0xDF;
    damaged[at + 3] = 0xCA;
    auto px = decode_png(damaged);
    ASSERT_FALSE(px.ok());
    EXPECT_EQ(px.error().code, ErrorCode::kParse);
    EXPECT_NE(px.error().message.find("past the end of the data"), std::string::npos)
        << px.error().message;
    // The undamaged file still reads: the check walks the real chunk lengths.
    EXPECT_TRUE(decode_png(*bytes).ok());
}

TEST(Png, MissingFileIsAnIoError) {
    auto px = read_png(out_path("does-not-exist.png"));
    ASSERT_FALSE(px.ok());
    EXPECT_EQ(px.error().code, ErrorCode::kIo);
    EXPECT_NE(px.error().message.find("does-not-exist.png"), std::string::npos);
}

TEST(Png, OversizedImageIsALimitError) {
    // 40000 × 1 is a small file but over the 32768 px side limit.
    const std::vector<std::uint8_t> raw(40000, 0);
    const auto rows = row_pointers(raw, 1);
    const auto bytes = write_raw_png({40000, 1, 8, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, nullptr,
                                      0, nullptr, 0, rows.data(), nullptr});
    auto px = decode_png(bytes);
    ASSERT_FALSE(px.ok());
    EXPECT_EQ(px.error().code, ErrorCode::kLimit);
}

// An encoded PNG with its IHDR patched to declare `width` × `height` (CRC mended); the data
// stays the small image's.
std::vector<std::uint8_t> declaring(std::vector<std::uint8_t> bytes, std::uint32_t width,
                                    std::uint32_t height) {
    // IHDR's data starts after the signature, the length and the type: 8 + 4 + 4.
    const std::size_t at = 16;
    for (int i = 0; i < 4; ++i) {
        bytes[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(width >> (24 - 8 * i));
        bytes[at + 4 + static_cast<std::size_t>(i)] =
            static_cast<std::uint8_t>(height >> (24 - 8 * i));
    }
    // The CRC covers the type and the 13 data bytes.
    const uLong crc = crc32(0, bytes.data() + 12, 17);
    for (int i = 0; i < 4; ++i) {
        bytes[29 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(crc >> (24 - 8 * i));
    }
    return bytes;
}

TEST(Png, SizeComesFromTheHeaderAlone) {
    Pixmap pixmap(6, 5);
    auto bytes = encode_png(pixmap);
    ASSERT_TRUE(bytes.ok());
    auto size = png_size(*bytes);
    ASSERT_TRUE(size.ok()) << size.error().message;
    EXPECT_EQ(size->width, 6);
    EXPECT_EQ(size->height, 5);
    auto huge = png_size(declaring(*bytes, 16384, 16384));
    ASSERT_TRUE(huge.ok()) << huge.error().message;
    EXPECT_EQ(huge->width, 16384);
    EXPECT_EQ(png_size(declaring(*bytes, 40000, 1)).error().code, ErrorCode::kLimit);
}

TEST(Png, ThePixelBudgetIsCheckedBeforeDecoding) {
    Pixmap pixmap(6, 5);
    pixmap.fill(rgba(1, 2, 3, 255));
    auto bytes = encode_png(pixmap);
    ASSERT_TRUE(bytes.ok());
    DecodeOptions options;
    options.max_pixels = 30;
    EXPECT_TRUE(decode_png(*bytes, options).ok());
    options.max_pixels = 29;
    auto small = decode_png(*bytes, options);
    ASSERT_FALSE(small.ok());
    EXPECT_EQ(small.error().code, ErrorCode::kLimit);
    // 10000² declared over 6 × 5 of data: refused as too large (from the header), not as
    // corrupt data (which reading the pixels would have found).
    options.max_pixels = 1'000'000;
    auto bomb = decode_png(declaring(*bytes, 10000, 10000), options);
    ASSERT_FALSE(bomb.ok());
    EXPECT_EQ(bomb.error().code, ErrorCode::kLimit);
    EXPECT_NE(bomb.error().message.find("10000x10000"), std::string::npos) << bomb.error().message;
    // min_width/min_height do not apply to PNG: full size.
    options.min_width = 2;
    options.min_height = 2;
    auto full = decode_png(*bytes, options);
    ASSERT_TRUE(full.ok());
    EXPECT_EQ(full->width(), 6);
}

TEST(Png, FileRoundTripLeavesNoTemporaryFile) {
    const std::string path = out_path("round-trip.png");
    Pixmap pixmap(5, 3);
    pixmap.fill(rgba(40, 30, 20, 64));
    ASSERT_TRUE(write_png(pixmap, path).ok());
    auto back = read_png(path);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->at(4, 2), rgba(40, 30, 20, 64));
    for (const auto& entry : fs::directory_iterator(fs::path(path).parent_path())) {
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
    }
}

TEST(Png, FailedWritesLeaveNoFile) {
    const fs::path dir = fs::path(out_path("x")).parent_path();
    Pixmap pixmap(4, 4);
    // A directory that does not exist.
    Status s = write_png(pixmap, (dir / "no-such-dir" / "a.png").string());
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().code, ErrorCode::kIo);
    // An empty image cannot be a PNG.
    s = write_png(Pixmap(), (dir / "empty.png").string());
    ASSERT_FALSE(s.ok());
    EXPECT_TRUE(nothing_named(dir, "empty.png"));
}

TEST(Png, StreamWriterWritesBands) {
    const std::string path = out_path("stream.png");
    PngStreamWriter writer;
    ASSERT_TRUE(writer.open(path, 3, 5).ok());
    for (int band = 0; band < 3; ++band) {
        Pixmap rows(3, band == 2 ? 1 : 2);  // Bands of 2, 2 and 1 rows.
        rows.fill(rgba(band * 50, 0, 0, 255));
        ASSERT_TRUE(writer.write_rows(rows).ok());
    }
    ASSERT_TRUE(writer.finish().ok());
    auto back = read_png(path);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->at(0, 0), rgba(0, 0, 0, 255));
    EXPECT_EQ(back->at(2, 3), rgba(50, 0, 0, 255));
    EXPECT_EQ(back->at(1, 4), rgba(100, 0, 0, 255));
}

TEST(Png, UnfinishedOrShortStreamLeavesNoFile) {
    const fs::path dir = fs::path(out_path("x")).parent_path();
    {
        PngStreamWriter writer;
        ASSERT_TRUE(writer.open((dir / "unfinished.png").string(), 4, 8).ok());
        ASSERT_TRUE(writer.write_rows(Pixmap(4, 3)).ok());
    }  // Destroyed without finish().
    EXPECT_TRUE(nothing_named(dir, "unfinished.png"));

    PngStreamWriter writer;
    ASSERT_TRUE(writer.open((dir / "short.png").string(), 4, 8).ok());
    ASSERT_TRUE(writer.write_rows(Pixmap(4, 3)).ok());
    Status s = writer.finish();  // 3 of 8 rows.
    ASSERT_FALSE(s.ok());
    EXPECT_TRUE(nothing_named(dir, "short.png"));

    PngStreamWriter wide;
    ASSERT_TRUE(wide.open((dir / "wrong-width.png").string(), 4, 8).ok());
    EXPECT_FALSE(wide.write_rows(Pixmap(5, 1)).ok());
    EXPECT_FALSE(wide.finish().ok());
    EXPECT_TRUE(nothing_named(dir, "wrong-width.png"));
}

TEST(Png, FailedWriteKeepsThePreviousFile) {
    const std::string path = out_path("keep.png");
    Pixmap first(2, 2);
    first.fill(rgba(0, 255, 0, 255));
    ASSERT_TRUE(write_png(first, path).ok());
    {
        PngStreamWriter writer;
        ASSERT_TRUE(writer.open(path, 2, 2).ok());
    }  // Abandoned: the old file must be untouched.
    auto back = read_png(path);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back->at(1, 1), rgba(0, 255, 0, 255));
}

}  // namespace
}  // namespace vellum
