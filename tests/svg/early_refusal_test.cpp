// Refusing before building (issue #12): the parse-cost estimate from the document's text
// (svg/src/parse_cost.h), and the expansion count through clip-path and mask references
// (svg.cpp's analysis), each a limit error with the position where it applies, found before
// the tree or the scene takes the memory.

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <utility>

#include "parse_cost.h"
#include "vellum/svg/svg.h"

namespace vellum {
namespace {

std::string doc(const std::string& body) {
    return "<svg xmlns='http://www.w3.org/2000/svg' width='100' height='100'>" + body + "</svg>";
}

TEST(ParseCost, CountsTagsAndAttributesOutsideOtherMarkup) {
    const std::string text =
        "<?xml version='1.0'?>\n"
        "<!DOCTYPE svg [ <!ENTITY e '<rect a=\"1\"/>'> ]>\n"
        "<svg a='1' b=\"x > y = z\">\n"
        "  <!-- <rect a='1'/> -->\n"
        "  <style><![CDATA[ <rect a='1'/> ]]></style>\n"
        "  <rect x='1' y='2'/><g></g>\n"
        "</svg>\n";
    const detail::ParseCost c = detail::estimate_parse_cost(text);
    // svg, style, rect, g; svg's a and b (the quoted '>' and '=' are a value), rect's x and y.
    EXPECT_EQ(c.elements, 4u);
    EXPECT_EQ(c.attributes, 4u);
    EXPECT_DOUBLE_EQ(c.bytes, static_cast<double>(text.size()) + 4 * detail::kBytesPerElement +
                                  4 * detail::kBytesPerAttribute);
    EXPECT_EQ(c.first_over.line, 0);
}

TEST(ParseCost, NamesWhereTheLimitIsPassed) {
    std::string text = "<svg>\n";
    for (int i = 0; i < 100; ++i) text += "  <rect width='1' height='1'/>\n";
    text += "</svg>\n";
    // The text, then 1500 bytes a rect: the 10th rect (line 11) passes 16,000 bytes.
    const double limit = static_cast<double>(text.size()) + detail::kBytesPerElement +
                         9.5 * (detail::kBytesPerElement + 2 * detail::kBytesPerAttribute);
    const detail::ParseCost c = detail::estimate_parse_cost(text, limit);
    EXPECT_EQ(c.first_over.line, 11);
    EXPECT_EQ(c.first_over.column, 3);
    EXPECT_EQ(c.elements, 11u);  // the scan stops there
}

TEST(ParseCost, ADocumentOverTheLimitIsRefusedBeforeParsing) {
    std::string body;
    for (int i = 0; i < 2000; ++i) body += "<rect width='1' height='1' opacity='.5'/>\n";
    SvgOptions options;
    options.filename = "big.svg";
    options.max_parse_bytes = 1'000'000;  // ~2000 B a rect: about rect 450
    Result<SvgDocument> r = parse_svg(doc(body), options);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::kLimit);
    EXPECT_NE(r.error().message.find("big.svg:"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("to parse and build"), std::string::npos) << r.error().message;
    // Within the default limit it parses; with no limit too.
    EXPECT_TRUE(parse_svg(doc(body)).ok());
    options.max_parse_bytes = 0.0;
    EXPECT_TRUE(parse_svg(doc(body), options).ok());
}

// Twelve levels of masks (or clipPaths), each with four children referencing the next: 4^12
// = 16.7 million elements built, which used to take 2 GB before the builder's own count
// stopped it.
std::string reference_tree(const std::string& element, const std::string& property, bool in_sheet) {
    std::string body;
    if (in_sheet) {
        body += "<style>";
        for (int i = 0; i < 12; ++i) {
            body +=
                ".c" + std::to_string(i) + "{" + property + ":url(#r" + std::to_string(i) + ")}";
        }
        body += "</style>";
    }
    const auto link = [&](int i) {
        return in_sheet ? " class='c" + std::to_string(i) + "'"
                        : " " + property + "='url(#r" + std::to_string(i) + ")'";
    };
    body += "<defs>";
    for (int i = 0; i < 12; ++i) {
        body += "<" + element + " id='r" + std::to_string(i) + "'>";
        for (int k = 0; k < 4; ++k) {
            body += "<rect x='" + std::to_string(k) + "' width='50' height='50' fill='white'" +
                    (i < 11 ? link(i + 1) : "") + "/>";
        }
        body += "</" + element + ">";
    }
    return body + "</defs><rect width='100' height='100'" + link(0) + "/>";
}

TEST(EarlyRefusal, ExpansionThroughMasksAndClipPathsIsCountedBeforeBuilding) {
    for (const bool in_sheet : {false, true}) {
        for (const auto& [element, property] :
             {std::pair<std::string, std::string>{"mask", "mask"}, {"clipPath", "clip-path"}}) {
            const auto start = std::chrono::steady_clock::now();
            Result<SvgDocument> r = parse_svg(doc(reference_tree(element, property, in_sheet)));
            const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            ASSERT_FALSE(r.ok()) << element << (in_sheet ? " (sheet)" : "");
            EXPECT_EQ(r.error().code, ErrorCode::kLimit);
            EXPECT_NE(r.error().message.find("expands to more than 1000000 elements through use, "
                                             "clip-path and mask references"),
                      std::string::npos)
                << r.error().message;
            // Counted, not built: building a million masked elements took 20 s and more.
            EXPECT_LT(seconds, 2.0) << element;
        }
    }
}

TEST(EarlyRefusal, ModestMaskReuseStillParses) {
    // 1000 elements sharing one mask of 100 children: 100,000 built, within the limit.
    std::string body = "<mask id='m'>";
    for (int i = 0; i < 100; ++i) body += "<rect width='1' height='1' fill='white'/>";
    body += "</mask>";
    for (int i = 0; i < 1000; ++i) body += "<rect width='10' height='10' mask='url(#m)'/>";
    EXPECT_TRUE(parse_svg(doc(body)).ok());
}

}  // namespace
}  // namespace vellum
