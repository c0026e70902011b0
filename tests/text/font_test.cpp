// Font loading: files, collections (.ttc with a face index), CFF outlines, metadata, errors.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <vector>

#include "text_test_util.h"
#include "vellum/text/font.h"

namespace vellum::text {
namespace {

using testing::dejavu;

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t get_u32(const std::vector<std::uint8_t>& b, std::size_t at) {
    return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) |
           (std::uint32_t{b[at + 2]} << 8) | std::uint32_t{b[at + 3]};
}
void append_u32(std::vector<std::uint8_t>& b, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) b.push_back(static_cast<std::uint8_t>(v >> shift));
}

// A TrueType collection (OpenType spec, "TTC header") of whole single fonts laid end to end;
// each font's table offsets become absolute by adding where the font starts.
std::vector<std::uint8_t> make_ttc(const std::vector<std::vector<std::uint8_t>>& fonts) {
    const auto padded = [](std::size_t n) { return (n + 3) / 4 * 4; };
    std::vector<std::uint32_t> bases;
    std::size_t at = padded(12 + 4 * fonts.size());
    for (const auto& f : fonts) {
        bases.push_back(static_cast<std::uint32_t>(at));
        at = padded(at + f.size());
    }
    std::vector<std::uint8_t> out;
    append_u32(out, 0x74746366);  // 'ttcf'
    append_u32(out, 0x00010000);  // version 1.0
    append_u32(out, static_cast<std::uint32_t>(fonts.size()));
    for (std::uint32_t base : bases) append_u32(out, base);
    for (std::size_t i = 0; i < fonts.size(); ++i) {
        while (out.size() < bases[i]) out.push_back(0);
        const std::vector<std::uint8_t>& f = fonts[i];
        const std::size_t tables = (std::size_t{f[4]} << 8) | f[5];
        out.insert(out.end(), f.begin(), f.begin() + 12);
        for (std::size_t t = 0; t < tables; ++t) {
            const std::size_t record = 12 + 16 * t;
            append_u32(out, get_u32(f, record));                 // tag
            append_u32(out, get_u32(f, record + 4));             // checksum
            append_u32(out, get_u32(f, record + 8) + bases[i]);  // offset, now absolute
            append_u32(out, get_u32(f, record + 12));            // length
        }
        const auto rest = static_cast<std::ptrdiff_t>(12 + 16 * tables);
        out.insert(out.end(), f.begin() + rest, f.end());
    }
    return out;
}

TEST(Font, LoadsDejaVuWithMetadata) {
    VELLUM_REQUIRE_DEJAVU();
    FontPtr regular = testing::load_or_fail(dejavu("DejaVuSans.ttf"));
    FontPtr bold = testing::load_or_fail(dejavu("DejaVuSans-Bold.ttf"));
    FontPtr oblique = testing::load_or_fail(dejavu("DejaVuSans-Oblique.ttf"));
    ASSERT_TRUE(regular && bold && oblique);
    EXPECT_EQ(regular->family(), "DejaVu Sans");
    EXPECT_EQ(regular->weight(), 400);
    EXPECT_EQ(regular->style(), FontStyle::kNormal);
    EXPECT_EQ(bold->weight(), 700);
    EXPECT_EQ(oblique->style(), FontStyle::kOblique);
    EXPECT_EQ(regular->units_per_em(), 2048);
    EXPECT_TRUE(regular->is_scalable());
    EXPECT_NE(regular->id(), bold->id());
    EXPECT_EQ(regular->path(), dejavu("DejaVuSans.ttf"));
    EXPECT_NE(regular->native_ft_face(), nullptr);
    EXPECT_NE(regular->native_hb_font(), nullptr);

    const FontMetrics m = regular->metrics(20.0f);
    EXPECT_GT(m.ascent_px, 15.0f);  // DejaVu's ascender is 0.928 em
    EXPECT_LT(m.ascent_px, 20.0f);
    EXPECT_GT(m.descent_px, 3.0f);  // and its descender 0.236 em
    EXPECT_NEAR(regular->metrics(40.0f).ascent_px, 2.0f * m.ascent_px, 1e-4f);
    EXPECT_FLOAT_EQ(regular->metrics(-1.0f).ascent_px, 0.0f);

    ASSERT_TRUE(regular->glyph_for(U'A').has_value());
    EXPECT_FALSE(regular->glyph_for(0x10FFFD).has_value());  // private use, plane 16
    const float a = regular->advance_px(*regular->glyph_for(U'A'), 16.0f);
    EXPECT_NEAR(regular->advance_px(*regular->glyph_for(U'A'), 32.0f), 2.0f * a, 1e-4f);
}

TEST(Font, ErrorsAreResults) {
    auto missing = Font::from_file("/nonexistent/font.ttf");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().code, ErrorCode::kIo);

    const std::vector<std::uint8_t> junk(256, 0x5A);
    auto bad = Font::from_memory(junk);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().code, ErrorCode::kFont);

    auto empty = Font::from_memory({});
    EXPECT_FALSE(empty.ok());
}

TEST(Font, FaceIndexOutOfRangeFails) {
    VELLUM_REQUIRE_DEJAVU();
    auto font = Font::from_file(dejavu("DejaVuSans.ttf"), 3);
    ASSERT_FALSE(font.ok());
    EXPECT_EQ(font.error().code, ErrorCode::kFont);
    auto count = Font::face_count(dejavu("DejaVuSans.ttf"));
    ASSERT_TRUE(count.ok());
    EXPECT_EQ(*count, 1);
}

TEST(Font, CollectionFacesByIndex) {
    VELLUM_REQUIRE_DEJAVU();
    const auto ttc =
        make_ttc({read_bytes(dejavu("DejaVuSans.ttf")), read_bytes(dejavu("DejaVuSans-Bold.ttf"))});
    const std::filesystem::path dir = std::filesystem::path(VELLUM_TEST_OUT_DIR) / "text";
    std::filesystem::create_directories(dir);
    const auto path = dir / "dejavu-pair.ttc";
    {
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char*>(ttc.data()),
                  static_cast<std::streamsize>(ttc.size()));
    }
    auto count = Font::face_count(path);
    ASSERT_TRUE(count.ok()) << count.error().message;
    EXPECT_EQ(*count, 2);
    FontPtr first = testing::load_or_fail(path, 0);
    FontPtr second = testing::load_or_fail(path, 1);
    ASSERT_TRUE(first && second);
    EXPECT_EQ(first->weight(), 400);
    EXPECT_EQ(second->weight(), 700);
    EXPECT_EQ(second->face_index(), 1);
    EXPECT_FALSE(Font::from_file(path, 2).ok());
}

TEST(Font, OpenTypeCffLoads) {
    VELLUM_REQUIRE_CORPUS();
    FontPtr cff = testing::load_or_fail(testing::corpus("CFF-and-SBIX.otf"));
    ASSERT_TRUE(cff);
    // FreeType calls sbix faces unscalable; the CFF table still gives outlines.
    EXPECT_TRUE(cff->is_scalable());
    EXPECT_GT(cff->glyph_count(), 0);
}

TEST(Font, FromFamilyUsesFontconfig) {
    VELLUM_REQUIRE_DEJAVU();
    auto font = Font::from_family("DejaVu Sans", 700);
    if (!font.ok()) GTEST_SKIP() << "fontconfig has no fonts: " << font.error().message;
    // fontconfig may prefer another installed family; only check what it promises.
    if ((*font)->family() != "DejaVu Sans")
        GTEST_SKIP() << "fontconfig picked " << (*font)->family();
    EXPECT_EQ((*font)->weight(), 700);
}

}  // namespace
}  // namespace vellum::text
