// Raster images decoded at the size they are drawn, within the document's decoded-pixel budget
// (svg/src/image.cpp, SvgOptions::output and max_image_pixels): the pixmap the reader makes,
// and a Cairo render of a small decode against one of the full-size decode.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "../image/jpeg_encode.h"
#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/image/png.h"
#include "vellum/svg/svg.h"

namespace vellum {
namespace {

std::string base64(const std::vector<std::uint8_t>& bytes) {
    static constexpr char kDigits[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t b0 = bytes[i];
        const std::uint32_t b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0;
        const std::uint32_t b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
        const std::uint32_t v = b0 << 16 | b1 << 8 | b2;
        out += kDigits[v >> 18];
        out += kDigits[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? kDigits[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? kDigits[v & 63] : '=';
    }
    return out;
}

// A 512 × 384 smooth JPEG as a data: URI.
const std::string& smooth_jpeg_uri() {
    static const std::string uri =
        "data:image/jpeg;base64," +
        base64(test::encode_rgb(test::smooth_picture(512, 384), 512, 384));
    return uri;
}

std::string svg(const std::string& size, const std::string& body) {
    return "<svg xmlns='http://www.w3.org/2000/svg' " + size + ">" + body + "</svg>";
}

// Every image paint in the scene, masks and pattern tiles included.
void collect(const Group& g, std::vector<const ImagePaint*>& out) {
    for (const Node& n : g.children) {
        if (const auto* s = std::get_if<Shape>(&n.item)) {
            if (s->fill) {
                if (const auto* p = std::get_if<ImagePaint>(&s->fill->paint)) out.push_back(p);
                if (const auto* p = std::get_if<ScenePattern>(&s->fill->paint)) {
                    if (p->content != nullptr) collect(*p->content, out);
                }
            }
        } else if (const auto* c = std::get_if<Group>(&n.item)) {
            collect(*c, out);
        }
    }
    for (const Mask* m : {g.clip.get(), g.mask.get()}) {
        if (m != nullptr && m->content != nullptr) collect(*m->content, out);
    }
}

std::vector<const ImagePaint*> images(const SvgDocument& doc) {
    std::vector<const ImagePaint*> out;
    collect(doc.scene.root, out);
    return out;
}

SvgDocument parse(const std::string& text, const SvgOptions& options = {}) {
    auto doc = parse_svg(text, options);
    EXPECT_TRUE(doc.ok()) << (doc.ok() ? "" : doc.error().message);
    return doc.ok() ? std::move(*doc) : SvgDocument{};
}

bool mentions(const SvgDocument& doc, const std::string& what) {
    return std::any_of(doc.diagnostics.begin(), doc.diagnostics.end(), [&](const Diagnostic& d) {
        return d.message.find(what) != std::string::npos;
    });
}

int image_width(const std::string& text, const SvgOptions& options = {}) {
    const SvgDocument doc = parse(text, options);
    const auto found = images(doc);
    return found.size() == 1 && found[0]->image != nullptr ? found[0]->image->width() : -1;
}

SvgOptions full_size() {
    SvgOptions o;
    o.output.zoom = std::numeric_limits<double>::infinity();
    return o;
}

TEST(SvgImageDecode, DrawnSmallDecodesSmallAndRendersAlike) {
    // Drawn at 64 × 48: 1/8 of 512 × 384 covers it exactly.
    const std::string text = svg("width='64' height='48'", "<image width='64' height='48' href='" +
                                                               smooth_jpeg_uri() + "'/>");
    const SvgDocument small = parse(text);
    const SvgDocument full = parse(text, full_size());
    ASSERT_EQ(images(small).size(), 1u);
    ASSERT_EQ(images(full).size(), 1u);
    EXPECT_EQ(images(small)[0]->image->width(), 64);
    EXPECT_EQ(images(small)[0]->image->height(), 48);
    EXPECT_EQ(images(full)[0]->image->width(), 512);
    RenderOptions o;
    o.width_px = 64;
    o.height_px = 48;
    CairoRenderer cairo;
    auto a = cairo.render(small.scene, o);
    auto b = cairo.render(full.scene, o);
    ASSERT_TRUE(a.ok() && b.ok());
    // The same picture: the small decode averages 8 × 8 blocks, Cairo's downscaling of the full
    // one filters its own way; on this smooth picture they agree within 8 levels per channel
    // (measured: 4 at most).
    int worst = 0;
    for (int y = 0; y < 48; ++y) {
        for (int x = 0; x < 64; ++x) {
            const Rgba8 p = a->at(x, y);
            const Rgba8 q = b->at(x, y);
            worst = std::max({worst, std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b),
                              std::abs(p.a - q.a)});
        }
    }
    EXPECT_LE(worst, 8);
}

TEST(SvgImageDecode, TheDrawnSizeCountsEveryScaleAboveTheImage) {
    const std::string image = "<image width='64' height='48' href='" + smooth_jpeg_uri() + "'/>";
    const std::string size = "width='64' height='48'";
    // The output: --width 128 of a 64-wide document (2/8), --zoom 3 (3/8).
    SvgOptions wide;
    wide.output.width_px = 128;
    EXPECT_EQ(image_width(svg(size, image), wide), 128);
    SvgOptions zoom;
    zoom.output.zoom = 3;
    EXPECT_EQ(image_width(svg(size, image), zoom), 192);
    // The root's viewBox (a 640-unit box on 64 px: 1/10 of the user units), a group's and the
    // image's own transform, a nested svg's viewBox, and a use's.
    EXPECT_EQ(
        image_width(svg("width='64' height='48' viewBox='0 0 640 480'",
                        "<image width='640' height='480' href='" + smooth_jpeg_uri() + "'/>")),
        64);
    EXPECT_EQ(image_width(svg(size, "<g transform='scale(4)'>" + image + "</g>")), 256);
    // Drawn at nothing: the smallest decode.
    EXPECT_EQ(image_width(svg(size, "<g transform='scale(0)'>" + image + "</g>")), 64);
    EXPECT_EQ(image_width(svg(size, "<image transform='scale(2)' width='64' height='48' href='" +
                                        smooth_jpeg_uri() + "'/>")),
              128);
    EXPECT_EQ(image_width(svg(size,
                              "<svg width='64' height='48' viewBox='0 0 16 12'>"
                              "<image width='16' height='12' href='" +
                                  smooth_jpeg_uri() + "'/></svg>")),
              64);
    EXPECT_EQ(image_width(svg(size, "<defs><g id='i'>" + image +
                                        "</g></defs><use href='#i' transform='scale(5)'/>")),
              320);
    // A mask's objectBoundingBox content: the box scales it, by its larger side on both axes
    // (an upper bound): 64 × 64 wanted, 2/8 covers it.
    const SvgDocument masked = parse(
        svg(size,
            "<mask id='m' maskContentUnits='objectBoundingBox'><image width='1' height='1' "
            "preserveAspectRatio='none' href='" +
                smooth_jpeg_uri() + "'/></mask><rect width='64' height='48' mask='url(#m)'/>"));
    ASSERT_EQ(images(masked).size(), 1u);
    EXPECT_EQ(images(masked)[0]->image->width(), 128);
    // Pattern tiles are sized when rendering: full size.
    const SvgDocument pattern =
        parse(svg(size, "<pattern id='p' width='64' height='48' patternUnits='userSpaceOnUse'>" +
                            image + "</pattern><rect width='64' height='48' fill='url(#p)'/>"));
    ASSERT_EQ(images(pattern).size(), 1u);
    EXPECT_EQ(images(pattern)[0]->image->width(), 512);
}

TEST(SvgImageDecode, OneImageDrawnTwiceDecodesOncePerSize) {
    const std::string a = "<image width='64' height='48' href='" + smooth_jpeg_uri() + "'/>";
    const std::string b =
        "<image y='48' width='128' height='96' href='" + smooth_jpeg_uri() + "'/>";
    const SvgDocument doc = parse(svg("width='128' height='144'", a + a + b));
    const auto found = images(doc);
    ASSERT_EQ(found.size(), 3u);
    EXPECT_EQ(found[0]->image, found[1]->image);  // shared
    EXPECT_EQ(found[0]->image->width(), 64);
    EXPECT_EQ(found[2]->image->width(), 128);
}

TEST(SvgImageDecode, TheBudgetIsSharedByTheDocumentsImages) {
    // Room for one full-size decode (196,608 px) and a little: the second image, drawn as
    // large, is decoded smaller to fit (with a diagnostic), the third not at all.
    SvgOptions options;
    options.max_image_pixels = 512 * 384 + 512 * 384 / 16 + 100;
    // Three hrefs for one JPEG (base64 skips the space), so that none is a cached load.
    const auto image = [](int spaces) {
        std::string uri = smooth_jpeg_uri();
        uri.insert(uri.find(',') + 1, std::string(static_cast<std::size_t>(spaces), ' '));
        return "<image width='512' height='384' href='" + uri + "'/>";
    };
    const SvgDocument doc =
        parse(svg("width='512' height='384'", image(0) + image(1) + image(2)), options);
    const auto found = images(doc);
    ASSERT_EQ(found.size(), 2u);
    EXPECT_EQ(found[0]->image->width(), 512);
    EXPECT_EQ(found[1]->image->width(), 128);  // 2/8: 128 × 96 fits the 12,388 px left
    EXPECT_TRUE(mentions(doc, "below its drawn size"));
    EXPECT_TRUE(mentions(doc, "image not rendered"));
    // The render's image pixels stay within the budget.
    std::uint64_t pixels = 0;
    for (const ImagePaint* p : found) {
        pixels += static_cast<std::uint64_t>(p->image->width()) *
                  static_cast<std::uint64_t>(p->image->height());
    }
    EXPECT_LE(pixels, options.max_image_pixels);
}

TEST(SvgImageDecode, APngPastTheBudgetIsLeftOut) {
    // A PNG of 1.1 Mpx over a budget of 1 Mpx: not rendered, and what it would have cost is not
    // taken from the budget, so the image after it still decodes.
    Pixmap small(6, 5);
    small.fill(Rgba8{0, 255, 0, 255});
    auto bytes = encode_png(small);
    ASSERT_TRUE(bytes.ok());
    const std::string ok = "data:image/png;base64," + base64(*bytes);
    SvgOptions options;
    options.max_image_pixels = 1'000'000;
    Pixmap huge_pixmap(1100, 1000);
    auto huge = encode_png(huge_pixmap);
    ASSERT_TRUE(huge.ok());
    const std::string over = "data:image/png;base64," + base64(*huge);
    const SvgDocument doc = parse(
        svg("width='10' height='10'", "<image width='10' height='10' href='" + over +
                                          "'/><image width='10' height='10' href='" + ok + "'/>"),
        options);
    const auto found = images(doc);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0]->image->width(), 6);
    EXPECT_TRUE(mentions(doc, "1100x1000"));
}

}  // namespace
}  // namespace vellum
