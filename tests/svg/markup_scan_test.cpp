// The markup pre-scan (markup_scan.h, issue #12): what libxml2 2.9 would spend quadratic time
// on is refused with the start tag's position, however it is hidden; real markup (DOCTYPEs,
// entities, CDATA, comments, quoted '>') passes untouched; and a document that is not
// well-formed still gets libxml2's own error at its own position.

#include <gtest/gtest.h>

#include <string>

#include "markup_scan.h"
#include "vellum/svg/svg.h"

namespace vellum {
namespace {

using detail::MarkupLimits;
using detail::MarkupScan;
using detail::scan_markup;

const std::string kOpen = "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>";

std::string attributes(int n, const std::string& value = "v") {
    std::string out;
    for (int i = 0; i < n; ++i) out += " a" + std::to_string(i) + "='" + value + "'";
    return out;
}

std::string error_of(const std::string& text) {
    SvgOptions options;
    options.filename = "t.svg";
    const Result<SvgDocument> r = parse_svg(text, options);
    return r.ok() ? std::string() : r.error().message;
}

TEST(SvgMarkupScan, TooManyAttributesAreRefusedAtTheStartTag) {
    const MarkupLimits limits;
    const std::string at_limit = kOpen + "\n<rect" +
                                 attributes(static_cast<int>(limits.max_attributes_per_element)) +
                                 "/></svg>";
    EXPECT_EQ(error_of(at_limit), "");
    const std::string past = kOpen + "\n  <g/>\n  <rect" +
                             attributes(static_cast<int>(limits.max_attributes_per_element) + 1) +
                             "/></svg>";
    EXPECT_EQ(error_of(past), "t.svg:3:3: an element with more than 1000 attributes (limit)");
}

TEST(SvgMarkupScan, HiddenAttributesAreCountedAll) {
    // Quoted values holding '>', '/>' and the other quote; a comment holding a quote and a
    // tag; a CDATA section and a PI holding tags; character references in values.
    const std::string hidden =
        "<?xml version='1.0'?><?pi \"> <rect ?>" + kOpen +
        "<!-- \" > <rect a='x'/> --><style><![CDATA[ <rect a='> ]]></style>\n<rect" +
        attributes(1001, "&#62;/>\"&lt;") + "/></svg>";
    EXPECT_EQ(error_of(hidden), "t.svg:2:1: an element with more than 1000 attributes (limit)");
    // Namespace declarations count as attributes.
    std::string xmlns;
    for (int i = 0; i < 1001; ++i)
        xmlns += " xmlns:p" + std::to_string(i) + "='urn:" + std::to_string(i) + "'";
    EXPECT_NE(error_of(kOpen + "<g" + xmlns + "/></svg>").find("more than 1000 attributes"),
              std::string::npos);
}

TEST(SvgMarkupScan, DtdDefaultsAndEntityTagsCount) {
    std::string defs;
    for (int i = 0; i < 600; ++i) defs += " d" + std::to_string(i) + " CDATA 'v'";
    const std::string dtd = "<!DOCTYPE svg [\n<!ATTLIST rect" + defs + ">\n]>\n";
    // 600 defaults + 500 written: past the limit on every <rect>, none on <g>.
    EXPECT_EQ(
        error_of(dtd + kOpen + "<g" + attributes(500) + "/>\n<rect" + attributes(500) + "/></svg>"),
        "t.svg:5:1: an element with more than 1000 attributes (limit)");
    // A tag inside an entity's value, behind character references, is bounded too (reported
    // at the entity's declaration).
    const std::string entity = "<!DOCTYPE svg [\n<!ENTITY e \"&#60;rect" + attributes(1001) +
                               "/>\">\n]>\n" + kOpen + "&e;</svg>";
    EXPECT_EQ(error_of(entity), "t.svg:2:1: an element with more than 1000 attributes (limit)");
}

TEST(SvgMarkupScan, EntityReferencesInTextCountWhatTheyExpandTo) {
    MarkupLimits limits;
    limits.max_text_references = 100;
    // e2 makes 1 + 10 × (1 + 3) = 41 references a use: two uses pass, three do not.
    const std::string dtd =
        "<!DOCTYPE r [<!ENTITY e0 'x&amp;&#65;&e1;&e1;&e1;'><!ENTITY e1 'y'>"
        "<!ENTITY e2 '&e0;&e0;&e0;&e0;&e0;&e0;&e0;&e0;&e0;&e0;'>]>";
    EXPECT_FALSE(scan_markup(dtd + "<r>&e2;&e2;&amp;&#65;</r>", limits).refusal);
    const MarkupScan three = scan_markup(dtd + "<r>&e2;&e2;<x a='&e2;'/>&e2;</r>", limits);
    ASSERT_TRUE(three.refusal);
    EXPECT_EQ(three.refusal->offset,
              dtd.size() + 24);  // the third in text; the attribute's is free
}

TEST(SvgMarkupScan, NamespacesInScopeAndElementsAreBounded) {
    MarkupLimits limits;
    limits.max_namespaces_in_scope = 4;
    limits.max_elements = 5;
    const std::string ns = "<a xmlns:p='u' xmlns:q='u'>";
    // Two declarations per level: the third level brings six into scope.
    const MarkupScan deep = scan_markup(ns + ns + ns + "</a></a></a>", limits);
    ASSERT_TRUE(deep.refusal);
    EXPECT_EQ(deep.refusal->offset, 2 * ns.size());
    // Siblings do not add up: each closes its declarations.
    EXPECT_FALSE(scan_markup("<r>" + ns + "</a>" + ns + "</a>" + ns + "</a></r>", limits).refusal);
    const MarkupScan many = scan_markup("<r><b/><b/><b/><b/><b/></r>", limits);
    ASSERT_TRUE(many.refusal);
    EXPECT_EQ(many.refusal->offset, 19u);  // the sixth start tag
}

TEST(SvgMarkupScan, RealMarkupPassesWithItsTags) {
    const std::string text =
        "\xEF\xBB\xBF<?xml version='1.0' encoding='ISO-8859-1'?>\n"
        "<!DOCTYPE svg PUBLIC '-//W3C//DTD SVG 1.1//EN' 'http://x/svg11.dtd' [\n"
        "  <!ENTITY ns_svg 'http://www.w3.org/2000/svg'> <!-- ] > -->\n"
        "  <!ENTITY Rect \"<rect width='1' height='1'/>\"> <?pi ]>?>\n"
        "  <!ATTLIST svg xmlns:x CDATA #IMPLIED>\n"
        "]>\n"
        "<svg xmlns='&ns_svg;' a='>' b=\"/>\">&Rect;<g\n  id='g'><![CDATA[<x>]]></g></svg>\n";
    const MarkupScan scan = scan_markup(text);
    EXPECT_FALSE(scan.refusal);
    EXPECT_EQ(scan.parse_bytes, text.size());
    ASSERT_EQ(scan.tags.size(), 2u);  // the entity's <rect> is not the document's
    EXPECT_EQ(scan.tags[0].name, "svg");
    EXPECT_EQ(scan.tags[1].name, "g");
    EXPECT_EQ(text.substr(scan.tags[1].begin, scan.tags[1].end - scan.tags[1].begin),
              "<g\n  id='g'>");
}

TEST(SvgMarkupScan, MalformedMarkupStopsLibxmlWhereItIs) {
    // libxml2 gets the text only to just past the first error, so it reports that error at
    // its position and never reads the start tag of 200,000 attributes after it.
    const std::string bad = kOpen + "\n<rect a='<'/>\n<rect" + attributes(200'000) + "/></svg>";
    const MarkupScan scan = scan_markup(bad);
    EXPECT_FALSE(scan.refusal);
    EXPECT_EQ(scan.parse_bytes, bad.find("<'/>") + 1);
    const std::string message = error_of(bad);
    EXPECT_EQ(message.substr(0, 9), "t.svg:2:1") << message;
    EXPECT_NE(message.find("'<'"), std::string::npos) << message;  // libxml2's own words
    // An unclosed tag at the end: the whole text, libxml2's message as before.
    EXPECT_EQ(scan_markup(kOpen + "<rect").parse_bytes, kOpen.size() + 5);
}

TEST(SvgMarkupScan, EncodingsTheByteScanCannotReadAreRefused) {
    EXPECT_TRUE(scan_markup("<?xml version='1.0' encoding='UTF-7'?><svg/>").refusal);
    EXPECT_FALSE(scan_markup("<?xml version='1.0' encoding='windows-1252'?><svg/>").refusal);
    // UTF-16 is scanned through a UTF-8 copy: still bounded.
    std::string utf8 = "<svg" + attributes(1001) + "/>";
    std::string utf16 = "\xFF\xFE";
    for (const char c : utf8) {
        utf16.push_back(c);
        utf16.push_back('\0');
    }
    const MarkupScan scan = scan_markup(utf16);
    ASSERT_TRUE(scan.refusal);
    EXPECT_NE(scan.refusal->message.find("attributes"), std::string::npos);
}

TEST(SvgMarkupScan, PositionsComeFromTheStartTags) {
    // Two <rect>s on one line: each warning names its own element and attribute (the old
    // search found the first "<rect" of the line for both).
    SvgOptions options;
    options.filename = "t.svg";
    const Result<SvgDocument> r = parse_svg(
        kOpen + "<rect width='1' height='x'/><rect width='1'\n height='y'/></svg>", options);
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.value().diagnostics.size(), 2u);
    EXPECT_EQ(r.value().diagnostics[0].pos.line, 1);
    EXPECT_EQ(r.value().diagnostics[0].pos.column, static_cast<int>(kOpen.size()) + 17);
    EXPECT_EQ(r.value().diagnostics[1].pos.line, 2);
    EXPECT_EQ(r.value().diagnostics[1].pos.column, 2);
}

}  // namespace
}  // namespace vellum
