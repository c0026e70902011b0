// Layout: break opportunities, greedy lines within the width, alignment, hard breaks.

#include <gtest/gtest.h>

#include "text_test_util.h"
#include "vellum/text/layout.h"

namespace vellum::text {
namespace {

std::vector<std::uint32_t> offsets(std::string_view s) {
    std::vector<std::uint32_t> out;
    for (const auto& b : find_line_breaks(s)) out.push_back(b.byte_offset);
    return out;
}

TEST(LineBreaks, SpacesHyphensIdeographsAndHardBreaks) {
    EXPECT_EQ(offsets("ab cd  ef"), (std::vector<std::uint32_t>{3, 7}));  // not at the end
    EXPECT_EQ(offsets("well-known"), (std::vector<std::uint32_t>{5}));
    EXPECT_TRUE(offsets("-5").empty());  // no break after a leading minus
    EXPECT_EQ(offsets("\u4e00\u4e8c"), (std::vector<std::uint32_t>{3}));
    const auto hard = find_line_breaks("a\nb\r\nc");
    ASSERT_EQ(hard.size(), 2u);
    EXPECT_EQ(hard[0].byte_offset, 2u);
    EXPECT_TRUE(hard[0].mandatory);
    EXPECT_EQ(hard[1].byte_offset, 5u);  // after CR LF, not between them
    EXPECT_TRUE(hard[1].mandatory);
    EXPECT_TRUE(find_line_breaks("").empty());
}

class LayoutTest : public ::testing::Test {
  protected:
    void SetUp() override {
        VELLUM_REQUIRE_DEJAVU();
        chain_.push_back(testing::load_or_fail(testing::dejavu("DejaVuSans.ttf")));
        ASSERT_TRUE(chain_[0]);
        shape_.size_px = 20.0f;
    }
    std::vector<FontPtr> chain_;
    ShapeOptions shape_;
};

TEST_F(LayoutTest, WrapsWithinWidth) {
    const std::string text = "The quick brown fox jumps over the lazy dog";
    LayoutOptions opts;
    opts.max_width_px = 150.0f;
    const TextLayout layout = layout_text(chain_, nullptr, text, shape_, opts);
    ASSERT_GT(layout.lines.size(), 2u);
    std::uint32_t expected_begin = 0;
    for (const LayoutLine& line : layout.lines) {
        EXPECT_LE(line.width_px, 150.0f);
        EXPECT_EQ(line.byte_begin, expected_begin);
        expected_begin = line.byte_end;
        // Each line but the last could not take the next word.
    }
    EXPECT_EQ(expected_begin, text.size());
    for (std::size_t i = 0; i + 1 < layout.lines.size(); ++i) {
        const LayoutLine& l = layout.lines[i];
        const LayoutLine& next = layout.lines[i + 1];
        std::uint32_t word_end = next.byte_begin;
        while (word_end < text.size() && text[word_end] != ' ') ++word_end;
        const TextLayout longer = layout_text(
            chain_, nullptr, text.substr(l.byte_begin, word_end - l.byte_begin), shape_, {});
        EXPECT_GT(longer.lines[0].width_px, 150.0f) << "line " << i << " broke too early";
    }
    EXPECT_FLOAT_EQ(layout.lines[1].baseline_y_px - layout.lines[0].baseline_y_px,
                    layout.line_height_px);
    EXPECT_EQ(layout.lines[0].first_glyph, 0u);
}

TEST_F(LayoutTest, AlignmentAndAnchors) {
    LayoutOptions opts;
    opts.max_width_px = 300.0f;
    opts.align = TextAlign::kCenter;
    const TextLayout centred = layout_text(chain_, nullptr, "Hi there", shape_, opts);
    ASSERT_EQ(centred.lines.size(), 1u);
    const LayoutLine& c = centred.lines[0];
    EXPECT_NEAR(c.x_px + c.width_px * 0.5f, 150.0f, 1e-3f);
    EXPECT_NEAR(centred.glyphs[0].position.x, c.x_px, 1e-3f);

    opts.align = TextAlign::kEnd;
    const TextLayout right = layout_text(chain_, nullptr, "Hi there", shape_, opts);
    EXPECT_NEAR(right.lines[0].x_px + right.lines[0].width_px, 300.0f, 1e-3f);

    LayoutOptions anchor;  // infinite width: align around x = 0, as SVG text-anchor
    anchor.align = TextAlign::kEnd;
    const TextLayout end = layout_text(chain_, nullptr, "Hi", shape_, anchor);
    EXPECT_NEAR(end.lines[0].x_px, -end.lines[0].width_px, 1e-3f);
    EXPECT_LT(end.bounds.left, 0.0f);
    EXPECT_NEAR(end.bounds.right, 0.0f, 1e-3f);
}

TEST_F(LayoutTest, HardBreaksAndOverlongWords) {
    const TextLayout hard = layout_text(chain_, nullptr, "one\ntwo", shape_, {});
    ASSERT_EQ(hard.lines.size(), 2u);
    EXPECT_EQ(hard.glyphs.size(), 6u);  // the "\n" draws nothing
    EXPECT_EQ(hard.lines[1].byte_begin, 4u);
    EXPECT_NEAR(hard.glyphs[3].position.x, 0.0f, 1e-3f);
    EXPECT_GT(hard.glyphs[3].position.y, 0.0f);

    LayoutOptions narrow;
    narrow.max_width_px = 10.0f;
    const TextLayout over = layout_text(chain_, nullptr, "wide words", shape_, narrow);
    ASSERT_EQ(over.lines.size(), 2u);  // each word alone on its line, overflowing
    EXPECT_GT(over.lines[0].width_px, 10.0f);
    EXPECT_TRUE(layout_text(chain_, nullptr, "", shape_, {}).glyphs.empty());
}

}  // namespace
}  // namespace vellum::text
