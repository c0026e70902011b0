// SVG document → Scene: XML through libxml2, the element subset of issue #2, presentation
// attributes, `style` declarations and <style> sheets (css.h) with CSS inheritance, viewBox and
// preserveAspectRatio; use, nested svg, symbol, switch and the conditional attributes (#6); and
// the limits that keep hostile documents bounded (the k* constants below).

#include "vellum/svg/svg.h"

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "css.h"
#include "css_match.h"
#include "image.h"
#include "markup_scan.h"
#include "masking.h"
#include "number_parser.h"
#include "paint_server.h"
#include "style.h"
#include "text.h"
#include "vellum/base/bounded_read.h"
#include "vellum/svg/path_data.h"
#include "vellum/vector/dash.h"
#include "vellum/vector/path_builder.h"
#include "xml.h"

namespace vellum {
namespace {

using detail::Length;
using detail::LengthAxis;
using detail::LengthContext;
using detail::LengthUnit;
using detail::trim;

// Documents above this are refused before parsing: far beyond any real illustration, and it
// bounds the parser's memory (libxml2's entity-amplification limits cover the rest, as long as
// XML_PARSE_HUGE stays off).
constexpr std::size_t kMaxDocumentBytes = std::size_t{64} << 20;
constexpr std::string_view kSvgNamespace = "http://www.w3.org/2000/svg";
// Elements deeper than this (counting `use` expansions) make the document an error: it bounds
// the builder's recursion, so no input overflows the stack. libxml2 refuses XML nested deeper
// than 256 on its own; chains of `use` are what can go further. 512 levels take about 3.5 MB
// of stack in a Debug ASan build (about 7 KB a level), well inside the usual 8 MB.
constexpr int kMaxNestingDepth = 512;
// A document with more SVG elements than this is refused (bounds memory and time).
constexpr std::size_t kMaxElements = 1'000'000;
// The scene may hold at most this many elements after `use` expansion: exponential
// "billion laughs" documents through `use` are refused before anything is built.
constexpr std::size_t kMaxExpandedElements = 1'000'000;
// Style rules beyond this many (over all <style> elements), or past this many declarations in
// them, are dropped with a diagnostic (a selector list repeats its declarations in each rule).
constexpr std::size_t kMaxCssRules = 10'000;
constexpr std::size_t kMaxCssDeclarations = 200'000;
// Matching the sheet against the document (css_match.h) may take this many steps (candidate
// rules, key checks, compound tests, ancestor steps; about 10 ns each) before the document is
// refused. An indexed sheet costs about one step per matching rule and element: a 100,000-
// element map styled by a few hundred class rules takes about 10^6.
constexpr std::size_t kMaxStyleSheetWork = 20'000'000;
// Styling may read this many attributes and declarations over all element instances (each
// `use` instance is styled anew; about 0.1-0.5 µs each; an element's past 64 count 9 times,
// and each byte of a value past 64 once). The largest real documents, a million instances
// with a few properties each, read about 10^7.
constexpr std::size_t kMaxStyleWork = 20'000'000;
// Diagnostics kept per document, and the bytes of each (a count of the rest is the last).
// Real documents warn a few hundred times at most.
constexpr std::size_t kMaxDiagnostics = 10'000;
constexpr std::size_t kMaxDiagnosticBytes = 512;
// Path data longer than this is not parsed (the path is skipped with a diagnostic). libxml2
// refuses attribute values over 10,000,000 bytes on its own (while XML_PARSE_HUGE is off).
constexpr std::size_t kMaxPathDataBytes = std::size_t{8} << 20;
// Lengths and coordinates beyond this magnitude are treated as invalid: they would overflow
// the scene's float coordinates.
constexpr double kMaxCoordinate = 1e30;
// The languages `systemLanguage` is matched against (a fixed English user agent).
constexpr std::string_view kUserLanguages[] = {"en", "en-US"};
// resvg's fallback size for a document with neither size nor viewBox and nothing drawn.
constexpr double kDefaultSize = 100.0;

struct XmlDocFree {
    void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
struct ParserCtxtFree {
    void operator()(xmlParserCtxt* c) const { xmlFreeParserCtxt(c); }
};

// The first error libxml2 reports, with its position.
struct XmlErrorCapture {
    bool has_error = false;
    int line = 0;
    int column = 0;
    std::string message;
};

// libxml2 2.9 passes a non-const xmlError*; later versions a const one. Both convert.
void capture_xml_error(void* user, xmlError* error) {
    auto* capture = static_cast<XmlErrorCapture*>(user);
    if (capture->has_error || error == nullptr || error->level < XML_ERR_ERROR) return;
    capture->has_error = true;
    capture->line = error->line;
    capture->column = error->int2;
    std::string message = error->message != nullptr ? error->message : "malformed XML";
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) {
        message.pop_back();
    }
    capture->message = std::move(message);
}

// External entities (SYSTEM "file:///etc/passwd") are never loaded: XML_PARSE_NOENT would
// otherwise substitute them. Internal entities still expand.
xmlParserInputPtr refuse_external_entity(const char* /*url*/, const char* /*id*/,
                                         xmlParserCtxtPtr /*ctxt*/) {
    return nullptr;
}

bool is_svg_element(const xmlNode* n) {
    if (n->type != XML_ELEMENT_NODE) return false;
    // libxml2 parses the replacement text of an internal entity without the namespaces in
    // scope, so elements from "&Rect;" have none: they take their parent's (resvg's
    // elements-via-ENTITY-reference tests). Otherwise an element has no namespace only under
    // an explicit xmlns="" inside SVG content, which is treated the same way (rare).
    while (n != nullptr && n->type == XML_ELEMENT_NODE && n->ns == nullptr) n = n->parent;
    if (n == nullptr || n->type != XML_ELEMENT_NODE) return false;
    return n->ns->href != nullptr &&
           std::string_view(reinterpret_cast<const char*>(n->ns->href)) == kSvgNamespace;
}

using xml::attribute;
std::string_view element_name(const xmlNode* n) { return xml::name(n); }

// Whether a language tag from `systemLanguage` matches the user's languages: equal, or the
// user's language is a prefix followed by "-" (SVG 1.1 §5.8.5), case-insensitively.
bool language_matches(std::string_view tag) {
    auto lower = [](std::string_view s) {
        std::string out(s);
        for (char& c : out) {
            if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
        }
        return out;
    };
    const std::string t = lower(tag);
    for (const std::string_view user : kUserLanguages) {
        const std::string u = lower(user);
        if (t == u ||
            (t.size() > u.size() && t.compare(0, u.size(), u) == 0 && t[u.size()] == '-')) {
            return true;
        }
    }
    return false;
}

// The conditional processing attributes (SVG 2 §5.8.1): requiredExtensions names extensions
// (none are supported, so any value fails), systemLanguage must name a user language, and
// requiredFeatures is ignored (always true in SVG 2, as browsers do).
bool conditions_pass(const xmlNode* n) {
    if (attribute(n, "requiredExtensions")) return false;
    if (const std::optional<std::string> langs = attribute(n, "systemLanguage")) {
        std::string_view rest(*langs);
        while (true) {
            const std::size_t comma = rest.find(',');
            if (language_matches(detail::trim(rest.substr(0, comma)))) return true;
            if (comma == std::string_view::npos) return false;
            rest = rest.substr(comma + 1);
        }
    }
    return true;
}

// Whether the SVG element name is one this reader knows (renders, or skips on purpose).
bool is_known_element(std::string_view name) {
    static constexpr std::string_view kKnown[] = {
        "a",       "circle",         "clipPath", "defs",     "desc",
        "ellipse", "filter",         "g",        "hatch",    "image",
        "line",    "linearGradient", "marker",   "mask",     "metadata",
        "path",    "pattern",        "polygon",  "polyline", "radialGradient",
        "rect",    "script",         "style",    "svg",      "switch",
        "symbol",  "text",           "title",    "use",      "foreignObject",
    };
    return std::find(std::begin(kKnown), std::end(kKnown), name) != std::end(kKnown);
}

// ----------------------------------------------------------------------------- styles

// A viewBox in user units, in double as the transform it becomes.
struct ViewBox {
    double x = 0.0;
    double y = 0.0;
    double width = 0.0;
    double height = 0.0;
};

struct PaintValue {
    // kServer: a url() to a paint server (paint_server.h).
    enum class Kind { kNone, kColor, kCurrentColor, kServer };
    Kind kind = Kind::kNone;
    Color color;  // kColor; for kServer the fallback colour when `fallback` is kColor.
    const xmlNode* server = nullptr;
    Kind fallback = Kind::kNone;  // kServer: what paints when the server cannot.
};

// The computed style of an element. The inherited properties come first; opacity and display
// are not inherited (reset for each element).
struct ComputedStyle {
    PaintValue fill{PaintValue::Kind::kColor, Color::black()};
    PaintValue stroke;
    FillRule fill_rule = FillRule::kNonZero;
    float fill_opacity = 1.0f;
    float stroke_opacity = 1.0f;
    Length stroke_width{1.0, LengthUnit::kNone};
    LineCap cap = LineCap::kButt;
    LineJoin join = LineJoin::kMiter;
    float miter_limit = 4.0f;
    std::vector<Length> dashes;  // Empty: none.
    Length dash_offset;
    Color color = Color::black();
    bool visible = true;
    // The computed font size in user units, for em and ex. Default: 12, resvg's medium (its
    // Options::font_size), which the conformance references are rendered with; CSS says 16.
    double font_size = 12.0;
    // Not inherited.
    float opacity = 1.0f;
    bool display_none = false;
    // Only read on viewports (nested svg, symbol); their default is hidden.
    bool overflow_visible = false;
    // clip-rule is inherited (read in clip mode, masking.h); clip-path and mask are not: the
    // referenced ids, "" for none.
    FillRule clip_rule = FillRule::kNonZero;
    // image-rendering (inherited): optimizeSpeed and pixelated sample nearest.
    ImageFilter image_filter = ImageFilter::kBilinear;
    std::string clip_path;
    std::string mask;
    // font-family, font-weight, text-anchor, ... (text.h); inherited.
    detail::TextStyle text;
};

// The value `table` gives the keyword `text`, if it lists it (keywords are case-sensitive,
// as SVG's presentation attribute values are).
template <typename T>
std::optional<T> keyword(std::string_view text,
                         std::initializer_list<std::pair<std::string_view, T>> table) {
    for (const auto& [word, v] : table) {
        if (text == word) return v;
    }
    return std::nullopt;
}

std::optional<float> parse_opacity(std::string_view text) {
    // <alpha-value>: a number or a percentage, clamped to [0, 1].
    detail::NumberScanner s(trim(text));
    const std::optional<double> v = s.number();
    if (!v || !std::isfinite(*v)) return std::nullopt;
    double value = *v;
    if (s.consume('%')) value /= 100.0;
    if (!s.at_end()) return std::nullopt;
    return static_cast<float>(std::clamp(value, 0.0, 1.0));
}

// ----------------------------------------------------------------------------- the builder

class Builder {
  public:
    Builder(std::string_view text, const SvgOptions& options, xmlDoc* doc,
            std::vector<detail::StartTag> tags)
        : text_(text), options_(options), doc_(doc), tags_(std::move(tags)) {
        // Line starts, for attribute columns.
        line_starts_.push_back(0);
        for (std::size_t i = 0; i < text.size(); ++i) {
            if (text[i] == '\n') line_starts_.push_back(i + 1);
        }
        index_ids(xmlDocGetRootElement(doc), 0);
        if (!fatal_ && element_count_ > kMaxElements) {
            fatal_ = format_pos({1, 1}) + ": the document has more than " +
                     std::to_string(kMaxElements) + " elements (limit)";
        }
        if (!fatal_) analyze(xmlDocGetRootElement(doc), 0);
        // An SVG image's document is built from as deep as its <image> element (image.h), so
        // build_element's nesting limit bounds the stack across documents too.
        depth_ = detail::image_base_depth();
        if (!fatal_) match_style_sheet(xmlDocGetRootElement(doc));
        if (!fatal_) masking_.drop_recursive_links(xmlDocGetRootElement(doc));
        if (!fatal_) {
            if (const xmlNode* n = paint_servers_.overlong_href_chain(xmlDocGetRootElement(doc))) {
                set_fatal(n, "an href chain of more than " + std::to_string(detail::kMaxHrefChain) +
                                 " paint servers (limit)");
            }
        }
        if (!fatal_) paint_servers_.drop_recursive_patterns(xmlDocGetRootElement(doc));
    }

    Result<SvgDocument> build() {
        if (fatal_) return make_error(ErrorCode::kLimit, *fatal_);
        xmlNode* root = xmlDocGetRootElement(doc_);
        if (root == nullptr || !is_svg_element(root) || element_name(root) != "svg") {
            const SourcePos pos = root ? element_pos(root) : SourcePos{1, 1};
            return make_error(ErrorCode::kParse,
                              format_pos(pos) + ": the root element is not an SVG <svg>");
        }
        SvgDocument out;
        // A top-level document (not an SVG image's) starts and ends with no cached images
        // (image.h), so none outlive it.
        struct ImageStateGuard {
            bool top = detail::image_base_depth() == 0;
            ImageStateGuard() {
                if (top) detail::reset_image_state();
            }
            ~ImageStateGuard() {
                if (top) detail::reset_image_state();
            }
            ImageStateGuard(const ImageStateGuard&) = delete;
            ImageStateGuard& operator=(const ImageStateGuard&) = delete;
        } image_state;
        ComputedStyle style;
        compute_style(root, ComputedStyle{}, style);

        // The viewport: width/height with units; percentages and missing sizes come from the
        // viewBox (SVG 2 §8.2; resvg's behaviour for the outermost svg).
        const std::optional<ViewBox> view_box = parse_view_box(root);
        const LengthContext abs_context;
        auto dimension = [&](std::string_view name, LengthAxis axis) -> std::optional<double> {
            const std::optional<std::string> v = attribute(root, name);
            if (!v) return std::nullopt;
            const std::optional<Length> len = detail::parse_length(*v);
            if (!len) {
                warn(root, name, "invalid " + std::string(name) + " '" + *v + "'");
                return std::nullopt;
            }
            if (len->unit == LengthUnit::kPercent) {
                if (!view_box) return std::nullopt;
                const double base = axis == LengthAxis::kX ? view_box->width : view_box->height;
                return base * len->value / 100.0;
            }
            const double px = detail::resolve_length(*len, axis, abs_context);
            // Past float range the scene's size would be infinite (found by svg_fuzzer:
            // height="601e38"): an invalid value, ignored as SVG says.
            if (!(px <= static_cast<double>(std::numeric_limits<float>::max()))) {
                warn(root, name, "invalid " + std::string(name) + " '" + *v + "' (too large)");
                return std::nullopt;
            }
            if (!(px > 0.0)) {
                non_positive_size_ = true;
                warn(root, name,
                     "non-positive " + std::string(name) + ": the document is not rendered");
                return std::nullopt;
            }
            return px;
        };
        std::optional<double> width = dimension("width", LengthAxis::kX);
        std::optional<double> height = dimension("height", LengthAxis::kY);
        if (view_box) {
            const double aspect = view_box->width / view_box->height;
            if (!width && !height) {
                width = view_box->width;
                height = view_box->height;
            } else if (!width) {
                width = *height * aspect;
            } else if (!height) {
                height = *width / aspect;
            }
        }
        // Without a viewBox, percentages resolve against the size itself; with neither, the
        // content bounds decide it afterwards.
        context_.viewport_width = view_box ? view_box->width : width.value_or(kDefaultSize);
        context_.viewport_height = view_box ? view_box->height : height.value_or(kDefaultSize);
        context_.font_size = style.font_size;

        Group& root_group = out.scene.root;
        if (view_box) {
            root_group.transform = view_box_transform(*view_box, root, *width, *height);
        }
        if (const std::optional<std::string> t = attribute(root, "transform")) {
            root_group.transform = parse_transform_attr(root, *t) * root_group.transform;
        }
        root_group.opacity = style.opacity;
        if (conditions_pass(root)) build_children(root, style, root_group.children);
        // clip-path and mask on the root apply in its user space, where the children are.
        masking_.apply(root, style.clip_path, style.mask, Transform(), root_group.children, 0);
        if (fatal_) return make_error(ErrorCode::kLimit, *fatal_);

        if (!width || !height) {
            // No size and no viewBox: the content's bounds (strokes included) from the
            // origin, as resvg's structure/svg/no-size reference shows.
            const Rect bounds = node_bounds(root_group, Transform());
            if (!width) width = bounds.is_empty() ? kDefaultSize : double{bounds.right};
            if (!height) height = bounds.is_empty() ? kDefaultSize : double{bounds.bottom};
            if (!(*width > 0.0)) width = kDefaultSize;
            if (!(*height > 0.0)) height = kDefaultSize;
        }
        if (non_positive_size_) {
            // SVG 2 §8.2: a zero or negative viewport size disables rendering; the size
            // fallback above still gives the (empty) output its dimensions, as resvg does.
            root_group.children.clear();
        }
        // A size derived through an extreme viewBox aspect (width 1e-46) can still pass float
        // range (found by robustness_tests): an invalid size, so nothing is rendered, at the
        // default size.
        constexpr auto kMaxFloat = static_cast<double>(std::numeric_limits<float>::max());
        if (!(*width <= kMaxFloat) || !(*height <= kMaxFloat)) {
            warn(root, "viewBox",
                 "the document size is out of range: the document is not rendered");
            width = kDefaultSize;
            height = kDefaultSize;
            root_group.children.clear();
        }
        out.scene.source = element_pos(root);
        out.scene.width = static_cast<float>(*width);
        out.scene.height = static_cast<float>(*height);
        if (unlisted_diagnostics_ > 0) {
            diagnostics_.push_back(Diagnostic{
                {},
                std::to_string(unlisted_diagnostics_) + " more diagnostics not listed (limit)"});
        }
        out.diagnostics = std::move(diagnostics_);
        return out;
    }

  private:
    // ------------------------------------------------------------------ positions

    // The start tag of `n` (index_ids matched them), or null for an element that has none in
    // the text (one from an entity's replacement text).
    const detail::StartTag* tag_of(const xmlNode* n) const {
        const auto it = tag_of_.find(n);
        return it == tag_of_.end() ? nullptr : &tags_[it->second];
    }

    // The 1-based line and byte column of a text offset.
    SourcePos offset_pos(std::size_t offset) const {
        const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
        const auto line = static_cast<std::size_t>(it - line_starts_.begin());
        return {static_cast<int>(line), static_cast<int>(offset - line_starts_[line - 1]) + 1};
    }

    // The position of n's start tag; an element from an entity's text takes that of the
    // nearest element with one (the element holding the entity reference). Without tags (a
    // UTF-16 document) the line libxml2 recorded.
    SourcePos element_pos(const xmlNode* n) const {
        for (const xmlNode* p = n; p != nullptr && p->type == XML_ELEMENT_NODE; p = p->parent) {
            if (const detail::StartTag* tag = tag_of(p)) return offset_pos(tag->begin);
        }
        const long line = xmlGetLineNo(n);
        return line > 0 ? SourcePos{static_cast<int>(line), 1} : SourcePos{};
    }

    // Node::source for a node made from element `n`: its start tag, or unknown in an SVG
    // image's own document, whose lines are not the referencing file's (scene.h).
    SourcePos source_of(const xmlNode* n) const {
        return in_image_document_ ? SourcePos{} : element_pos(n);
    }

    // A scene node holding `item`, made from element `n`.
    template <typename Item>
    Node node_of(const xmlNode* n, Item item) const {
        return Node{std::move(item), source_of(n)};
    }

    // The position of attribute `name` of `n` within its start tag (the element's position
    // when the tag does not have it).
    SourcePos attribute_pos(const xmlNode* n, std::string_view name) const {
        const detail::StartTag* tag = tag_of(n);
        if (tag == nullptr) return element_pos(n);
        const std::optional<std::size_t> at =
            detail::attribute_offset(text_.substr(tag->begin, tag->end - tag->begin), name);
        return offset_pos(tag->begin + at.value_or(0));
    }

    std::string format_pos(SourcePos pos) const {
        return options_.filename + ":" + std::to_string(pos.line) + ":" +
               std::to_string(pos.column);
    }

    // A diagnostic at n (attribute `attr`, or the element). Each `use` instance of an element
    // warns again, so what is kept is bounded: kMaxDiagnostics of them, each cut to
    // kMaxDiagnosticBytes (messages quote the values, which may be megabytes long).
    void warn(const xmlNode* n, std::string_view attr, std::string message) {
        if (diagnostics_.size() >= kMaxDiagnostics) {
            ++unlisted_diagnostics_;
            return;
        }
        if (message.size() > kMaxDiagnosticBytes) {
            std::size_t cut = kMaxDiagnosticBytes;
            while (cut > 0 && (static_cast<unsigned char>(message[cut]) & 0xC0) == 0x80) --cut;
            message = message.substr(0, cut) + "...";  // not resize: that keeps the capacity
        }
        diagnostics_.push_back(
            Diagnostic{attr.empty() ? element_pos(n) : attribute_pos(n, attr), std::move(message)});
    }

    // ------------------------------------------------------------------ ids

    // Indexes ids, counts elements and reads <style> sheets. Recursion is bounded by
    // libxml2's own depth limit (256) and checked here too.
    void index_ids(xmlNode* n, int depth) {
        if (depth > kMaxNestingDepth) {
            set_fatal(n, "elements nested deeper than " + std::to_string(kMaxNestingDepth) +
                             " levels (limit)");
            return;
        }
        for (; n != nullptr && !fatal_; n = n->next) {
            if (n->type != XML_ELEMENT_NODE) continue;
            ++element_count_;
            match_tag(n);
            if (const std::optional<std::string> id = attribute(n, "id")) {
                ids_.emplace(*id, n);  // The first element with an id wins.
            }
            if (is_svg_element(n) && element_name(n) == "style") read_style_sheet(n);
            index_ids(n->children, depth + 1);
        }
    }

    // Pairs element `n` (met in document order) with the next start tag of the pre-scan when
    // that tag has n's name and ends on n's line (libxml2 records the line where the start tag
    // ends). Elements from an entity's text are in the tree but not in the tags: they do not
    // match, and the next element tries the same tag.
    void match_tag(const xmlNode* n) {
        if (next_tag_ >= tags_.size()) return;
        const detail::StartTag& tag = tags_[next_tag_];
        std::string_view name = tag.name;
        if (const std::size_t colon = name.find(':'); colon != std::string_view::npos) {
            name.remove_prefix(colon + 1);
        }
        if (name != element_name(n) ||
            offset_pos(tag.end - 1).line != static_cast<int>(xmlGetLineNo(n))) {
            return;
        }
        tag_of_.emplace(n, next_tag_++);
    }

    // A <style> element of type text/css (the default) adds its rules to the sheet.
    void read_style_sheet(const xmlNode* n) {
        const std::optional<std::string> type = attribute(n, "type");
        if (type && !type->empty() && trim(*type) != "text/css") {
            warn(n, "type", "style sheet of type '" + *type + "' ignored");
            return;
        }
        std::unique_ptr<xmlChar, xml::CharFree> text(xmlNodeGetContent(n));
        if (!text) return;
        detail::StyleSheetLimits limits;
        limits.max_rules = kMaxCssRules - css_rules_.size();
        limits.max_declarations = kMaxCssDeclarations - css_declarations_;
        bool truncated = false;
        std::vector<detail::CssRule> rules = detail::parse_style_sheet(
            reinterpret_cast<const char*>(text.get()), css_rules_.size(), limits, &truncated);
        for (detail::CssRule& r : rules) {
            css_declarations_ += r.declarations.size();
            css_rules_.push_back(std::move(r));
            css_rule_source_.push_back(n);
        }
        if (truncated) {
            warn(n, "",
                 "more than " + std::to_string(kMaxCssRules) + " style rules or " +
                     std::to_string(kMaxCssDeclarations) +
                     " declarations in them (limit); the rest are ignored");
        }
    }

    // Matches the sheet against every element once (css_match.h), before building: `use`
    // instances and resource content look their element's rules up (sheet_matches_).
    void match_style_sheet(const xmlNode* root) {
        if (css_rules_.empty() || root == nullptr) return;
        const std::vector<std::string> tested = detail::css_tested_attributes(css_rules_);
        const std::unordered_set<std::string_view> tested_set(tested.begin(), tested.end());
        std::vector<detail::CssElement> elements;
        std::vector<const xmlNode*> nodes;
        // Document order with an explicit stack (entity content may nest past any bound).
        struct Open {
            const xmlNode* n;
            std::size_t parent;
        };
        std::vector<Open> todo{{root, detail::CssElement::kNoParent}};
        while (!todo.empty()) {
            const Open open = todo.back();
            todo.pop_back();
            detail::CssElement e;
            e.parent = open.parent;
            e.name = element_name(open.n);
            e.first_child = true;
            for (const xmlNode* p = open.n->prev; p != nullptr && e.first_child; p = p->prev) {
                if (p->type == XML_ELEMENT_NODE) e.first_child = false;
            }
            for (const xmlAttr* a = open.n->properties; a != nullptr; a = a->next) {
                if (a->ns != nullptr) continue;
                const std::string_view name = reinterpret_cast<const char*>(a->name);
                if (tested_set.count(name) == 0) continue;
                if (std::optional<std::string> v = attribute(open.n, name)) {
                    e.attributes.emplace_back(std::string(name), std::move(*v));
                }
            }
            const std::size_t index = elements.size();
            elements.push_back(std::move(e));
            nodes.push_back(open.n);
            // Children pushed last to first, so they pop in document order.
            const xmlNode* last = open.n->last;
            for (const xmlNode* c = last; c != nullptr; c = c->prev) {
                if (c->type == XML_ELEMENT_NODE) todo.push_back({c, index});
            }
        }
        const detail::CssDocumentMatch m =
            detail::css_match_document(css_rules_, elements, kMaxStyleSheetWork);
        if (m.over_budget_rule) {
            set_fatal(css_rule_source_[*m.over_budget_rule],
                      "matching the style sheet takes more than " +
                          std::to_string(kMaxStyleSheetWork) + " steps (limit)");
            return;
        }
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            if (m.matched[i].empty()) continue;
            std::vector<const detail::CssRule*>& rules = sheet_matches_[nodes[i]];
            for (const std::size_t r : m.matched[i]) rules.push_back(&css_rules_[r]);
        }
    }

    // The rules matching `n`, in the order their declarations apply.
    const std::vector<const detail::CssRule*>& sheet_rules(const xmlNode* n) const {
        static const std::vector<const detail::CssRule*> kNone;
        const auto it = sheet_matches_.find(n);
        return it == sheet_matches_.end() ? kNone : it->second;
    }

    void set_fatal(const xmlNode* n, const std::string& message) {
        if (!fatal_) fatal_ = format_pos(element_pos(n)) + ": " + message;
    }

    // ------------------------------------------------------------------ use analysis

    struct UseInfo {
        std::size_t expanded = 0;  // Elements after expansion, saturating past the limit.
        int height = 0;            // The deepest nesting below, `use` expansions included.
        bool cyclic = false;       // A `use` reference cycle is reachable from here.
        bool done = false;         // False while the node is on the DFS stack.
    };

    // The `use` target of n when it is an SVG `use` with a local reference.
    const xmlNode* use_target(const xmlNode* n) const {
        if (!is_svg_element(n) || element_name(n) != "use") return nullptr;
        const std::optional<std::string> href = xml::href(n);
        if (!href) return nullptr;
        const std::string_view ref = trim(*href);
        if (ref.size() < 2 || ref.front() != '#') return nullptr;
        const auto it = ids_.find(std::string(ref.substr(1)));
        return it == ids_.end() ? nullptr : it->second;
    }

    // Counts every element after `use` expansion and finds reference cycles, before anything
    // is built, so exponential documents fail fast (memoised: linear in the document). The
    // recursion follows the same edges the builder does, so the depth check bounds both.
    const UseInfo& analyze(const xmlNode* n, int depth) {
        static const UseInfo kCycle{0, 0, true, true};
        const auto found = use_info_.find(n);
        if (found != use_info_.end()) return found->second.done ? found->second : kCycle;
        if (depth > kMaxNestingDepth) {
            set_fatal(n, "elements nested deeper than " + std::to_string(kMaxNestingDepth) +
                             " levels, counting use references (limit)");
            return kCycle;
        }
        use_info_.emplace(n, UseInfo{});
        UseInfo info;
        info.expanded = 1;
        auto add = [&](const UseInfo& child) {
            info.expanded = std::min(info.expanded + child.expanded, kMaxExpandedElements + 1);
            info.cyclic = info.cyclic || child.cyclic;
            info.height = std::max(info.height, child.height + 1);
        };
        if (const xmlNode* target = use_target(n)) {
            add(analyze(target, depth + 1));
        }
        for (const xmlNode* c = n->children; c != nullptr && !fatal_; c = c->next) {
            if (is_svg_element(c)) add(analyze(c, depth + 1));
        }
        info.done = true;
        if (info.height > kMaxNestingDepth && !fatal_) {
            set_fatal(n, "elements nested deeper than " + std::to_string(kMaxNestingDepth) +
                             " levels, counting use references (limit)");
        }
        if (depth == 0 && info.expanded > kMaxExpandedElements && !fatal_) {
            set_fatal(n, "the document expands to more than " +
                             std::to_string(kMaxExpandedElements) +
                             " elements through use references (limit)");
        }
        UseInfo& slot = use_info_[n];
        slot = info;
        return slot;
    }

    // ------------------------------------------------------------------ style

    std::optional<PaintValue> parse_paint(const xmlNode* n, std::string_view name,
                                          std::string_view text) {
        const std::string_view t = trim(text);
        if (t == "none") return PaintValue{};
        if (t == "currentColor") return PaintValue{PaintValue::Kind::kCurrentColor, {}};
        if (const std::optional<detail::PaintReference> ref = detail::parse_paint_reference(t)) {
            // SVG 2 §13.2: a missing element paints the fallback, else none; an element that
            // is not a paint server paints none; so does a pattern reference usvg's recursion
            // repair dropped (paint_server.h).
            std::optional<PaintValue> fb;
            if (!ref->fallback.empty()) fb = parse_paint(n, name, ref->fallback);
            const auto target = ids_.find(ref->id);
            if (target == ids_.end()) {
                warn(n, name, "paint server '#" + ref->id + "' is missing");
                return fb && fb->kind != PaintValue::Kind::kServer ? *fb : PaintValue{};
            }
            if (!detail::PaintServers::is_paint_server(target->second) ||
                paint_servers_.dropped(n, name)) {
                return PaintValue{};
            }
            PaintValue v{PaintValue::Kind::kServer, fb ? fb->color : Color{}, target->second};
            if (fb && fb->kind != PaintValue::Kind::kServer) v.fallback = fb->kind;
            return v;
        }
        if (const std::optional<Color> c = detail::parse_color(t)) {
            return PaintValue{PaintValue::Kind::kColor, *c};
        }
        return std::nullopt;
    }

    // Applies one declaration (presentation attribute or style property) to `style`. Invalid
    // values are ignored, so the value the element had (inherited or from a presentation
    // attribute) stays, as CSS drops invalid declarations.
    void apply(const xmlNode* n, const std::string& name, std::string_view raw,
               const ComputedStyle& parent, ComputedStyle& style) {
        // Values are copied, parsed and quoted in warnings per instance (about 25 ns a byte):
        // each byte past a real value's length counts as a declaration against kMaxStyleWork.
        style_work_ += raw.size() - std::min<std::size_t>(raw.size(), 64);
        const std::string_view value = trim(raw);
        const bool inherit = value == "inherit";
        auto invalid = [&] {
            warn(n, name, "invalid " + name + " '" + std::string(value) + "' ignored");
        };
        // The common shape of a property: "inherit" takes the parent's value, a value `parse`
        // accepts is set, anything else is dropped with a warning.
        auto set = [&](auto& field, const auto& from, auto parse) {
            if (inherit) {
                field = from;
            } else if (auto v = parse()) {
                field = std::move(*v);
            } else {
                invalid();
            }
        };
        auto length = [&] { return detail::parse_length(value); };
        if (name == "fill" || name == "stroke") {
            set(name == "fill" ? style.fill : style.stroke,
                name == "fill" ? parent.fill : parent.stroke,
                [&] { return parse_paint(n, name, value); });
        } else if (name == "color") {
            set(style.color, parent.color, [&]() -> std::optional<Color> {
                if (value == "currentColor") return parent.color;
                return detail::parse_color(value);
            });
        } else if (name == "fill-rule" || name == "clip-rule") {
            set(name == "fill-rule" ? style.fill_rule : style.clip_rule,
                name == "fill-rule" ? parent.fill_rule : parent.clip_rule, [&] {
                    return keyword<FillRule>(
                        value, {{"nonzero", FillRule::kNonZero}, {"evenodd", FillRule::kEvenOdd}});
                });
        } else if (name == "fill-opacity" || name == "stroke-opacity" || name == "opacity") {
            float& target = name == "fill-opacity"     ? style.fill_opacity
                            : name == "stroke-opacity" ? style.stroke_opacity
                                                       : style.opacity;
            const float& from = name == "fill-opacity"     ? parent.fill_opacity
                                : name == "stroke-opacity" ? parent.stroke_opacity
                                                           : parent.opacity;
            set(target, from, [&] { return parse_opacity(value); });
        } else if (name == "stroke-width") {
            set(style.stroke_width, parent.stroke_width, [&]() -> std::optional<Length> {
                const std::optional<Length> len = length();
                return len && len->value >= 0.0 ? len : std::nullopt;
            });
        } else if (name == "stroke-linecap") {
            set(style.cap, parent.cap, [&] {
                return keyword<LineCap>(value, {{"butt", LineCap::kButt},
                                                {"round", LineCap::kRound},
                                                {"square", LineCap::kSquare}});
            });
        } else if (name == "stroke-linejoin") {
            set(style.join, parent.join, [&]() -> std::optional<LineJoin> {
                if (value == "miter-clip" || value == "arcs") {
                    // SVG 2 joins the stroker lacks; miter is their fallback in SVG 2 §13.5.4
                    // for viewers without them.
                    warn(n, name,
                         "stroke-linejoin '" + std::string(value) +
                             "' is not supported; using miter");
                    return LineJoin::kMiter;
                }
                return keyword<LineJoin>(value, {{"miter", LineJoin::kMiter},
                                                 {"round", LineJoin::kRound},
                                                 {"bevel", LineJoin::kBevel}});
            });
        } else if (name == "stroke-miterlimit") {
            set(style.miter_limit, parent.miter_limit, [&]() -> std::optional<float> {
                detail::NumberScanner s(value);
                const std::optional<double> v = s.number();
                if (!v || !s.at_end() || !(*v >= 1.0) || !std::isfinite(*v)) return std::nullopt;
                return static_cast<float>(*v);
            });
        } else if (name == "stroke-dasharray") {
            set(style.dashes, parent.dashes, [&]() -> std::optional<std::vector<Length>> {
                if (value == "none") return std::vector<Length>{};
                return parse_dash_array(value);
            });
        } else if (name == "stroke-dashoffset") {
            set(style.dash_offset, parent.dash_offset, length);
        } else if (name == "font-size") {
            set(style.font_size, parent.font_size,
                [&] { return parse_font_size(value, parent.font_size); });
        } else if (name == "overflow") {
            style.overflow_visible = value == "visible" || value == "auto";
        } else if (name == "display") {
            style.display_none = value == "none";
        } else if (name == "visibility") {
            set(style.visible, parent.visible, [&] {
                return keyword<bool>(value,
                                     {{"visible", true}, {"hidden", false}, {"collapse", false}});
            });
        } else if (detail::is_text_property(name)) {
            if (!detail::apply_text_property(name, value, parent.text, style.text)) invalid();
        } else if (name == "clip-path" || name == "mask") {
            // References resolve when the element is built (masking.cpp).
            std::string& target = name == "clip-path" ? style.clip_path : style.mask;
            if (std::optional<std::string> id = detail::parse_func_iri(value)) {
                target = std::move(*id);
            } else if (!inherit) {
                invalid();
            }
        } else if (name == "image-rendering") {
            set(style.image_filter, parent.image_filter, [&] {
                return keyword<ImageFilter>(value, {{"optimizeSpeed", ImageFilter::kNearest},
                                                    {"pixelated", ImageFilter::kNearest},
                                                    {"crisp-edges", ImageFilter::kNearest},
                                                    {"optimizeQuality", ImageFilter::kSmooth},
                                                    {"smooth", ImageFilter::kSmooth},
                                                    {"high-quality", ImageFilter::kSmooth},
                                                    {"auto", ImageFilter::kBilinear}});
            });
        } else if (name == "filter" || name == "marker-start" || name == "marker-mid" ||
                   name == "marker-end" || name == "marker") {
            if (value != "none") warn(n, name, name + " is not supported yet");
        }
    }

    // A font-size value in user units: keywords, lengths, and em, ex and % of the parent's size.
    // Keywords follow resvg rather than CSS Fonts 3 §3.5 (medium = 16 px): medium = 12 px and
    // each step a factor of 1.2 (xx-small = 12 / 1.2³ … xx-large = 12 · 1.2³), as resvg's
    // references (text/font-size/named-value) are drawn; larger and smaller are × and ÷ 1.2.
    // xxx-large, which resvg lacks, is CSS's 3 × medium.
    std::optional<double> parse_font_size(std::string_view value, double parent_size) const {
        struct Keyword {
            std::string_view name;
            double px;
        };
        static constexpr Keyword kKeywords[] = {
            {"xx-small", 12.0 / 1.728}, {"x-small", 12.0 / 1.44}, {"small", 12.0 / 1.2},
            {"medium", 12.0},           {"large", 12.0 * 1.2},    {"x-large", 12.0 * 1.44},
            {"xx-large", 12.0 * 1.728}, {"xxx-large", 36.0},
        };
        for (const Keyword& k : kKeywords) {
            if (value == k.name) return k.px;
        }
        if (value == "larger") return parent_size * 1.2;
        if (value == "smaller") return parent_size / 1.2;
        const std::optional<Length> len = detail::parse_length(value);
        if (!len || len->value < 0.0) return std::nullopt;
        double px = 0.0;
        if (len->unit == LengthUnit::kPercent) {
            px = parent_size * len->value / 100.0;
        } else {
            LengthContext c = context_;
            c.font_size = parent_size;
            px = detail::resolve_length(*len, LengthAxis::kOther, c);
        }
        if (!std::isfinite(px) || px > kMaxCoordinate) return std::nullopt;
        return px;
    }

    static std::optional<std::vector<Length>> parse_dash_array(std::string_view text) {
        std::vector<Length> out;
        std::string_view rest = trim(text);
        while (!rest.empty()) {
            std::size_t end = 0;
            while (end < rest.size() && rest[end] != ',' && !detail::is_svg_space(rest[end])) {
                ++end;
            }
            const std::optional<Length> len = detail::parse_length(rest.substr(0, end));
            if (!len) return std::nullopt;
            out.push_back(*len);
            detail::NumberScanner s(rest.substr(end));
            s.skip_comma_ws();
            rest = s.rest();
        }
        return out;
    }

    // The element's computed style from its parent's: inherited properties carry over, then
    // presentation attributes apply, then `style` declarations (which win over presentation
    // attributes, SVG 2 §6.6), !important ones last.
    // Then the cascade (CSS Cascade 4 §6.1, SVG 2 §6.4): presentation attributes, the sheet's
    // normal declarations by specificity and order, the style attribute's normal ones, the
    // sheet's !important ones, the style attribute's !important ones.
    void compute_style(const xmlNode* n, const ComputedStyle& parent, ComputedStyle& style) {
        style = parent;
        style.opacity = 1.0f;
        style.display_none = false;
        style.overflow_visible = false;
        style.clip_path.clear();
        style.mask.clear();
        const std::vector<const detail::CssRule*>& matched = sheet_rules(n);
        // Every instance (`use`, resource content) is styled anew, so the declarations read
        // over all of them are bounded.
        std::size_t count = 1;
        for (const detail::CssRule* r : matched) count += r->declarations.size();
        for (const xmlAttr* a = n->properties; a != nullptr; a = a->next) ++count;
        const std::vector<detail::Declaration>& decls = style_declarations(n);
        count += decls.size();
        // Past a real element's 64, each costs more than its share: an attribute lengthens
        // every attribute lookup of the instance (about 30), a declaration is parsed anew.
        style_work_ += count + 8 * (count - std::min<std::size_t>(count, 64));
        if (style_work_ > kMaxStyleWork) {
            set_fatal(n, "styling the document's elements takes more than " +
                             std::to_string(kMaxStyleWork) + " declarations (limit)");
            return;
        }
        auto apply_sheet = [&](bool important) {
            for (const detail::CssRule* r : matched) {
                for (const detail::Declaration& d : r->declarations) {
                    if (d.important != important || !is_property(d.name)) continue;
                    apply(n, d.name, d.value, parent, style);
                }
            }
        };
        for (const xmlAttr* a = n->properties; a != nullptr; a = a->next) {
            if (a->ns != nullptr) continue;
            const std::string name = reinterpret_cast<const char*>(a->name);
            if (name == "style") continue;
            // font-kerning is a CSS property with no presentation attribute (resvg's
            // text/font-kerning/as-property): only style declarations set it.
            if (!is_property(name) || name == "font-kerning") continue;
            std::unique_ptr<xmlChar, xml::CharFree> v(xmlNodeListGetString(n->doc, a->children, 1));
            apply(n, name, v ? reinterpret_cast<const char*>(v.get()) : "", parent, style);
        }
        for (int pass = 0; pass < 2; ++pass) {
            apply_sheet(pass == 1);
            for (const detail::Declaration& d : decls) {
                if (d.important != (pass == 1) || !is_property(d.name)) continue;
                apply(n, d.name, d.value, parent, style);
            }
        }
    }

    // The declarations of n's `style` attribute, parsed once per element.
    const std::vector<detail::Declaration>& style_declarations(const xmlNode* n) const {
        const auto it = style_declarations_.find(n);
        if (it != style_declarations_.end()) return it->second;
        std::vector<detail::Declaration> decls;
        if (const std::optional<std::string> st = attribute(n, "style")) {
            decls = detail::parse_declarations(*st);
        }
        return style_declarations_.emplace(n, std::move(decls)).first->second;
    }

    static bool is_property(std::string_view name) {
        static constexpr std::string_view kProperties[] = {
            "fill",
            "stroke",
            "color",
            "fill-rule",
            "fill-opacity",
            "stroke-opacity",
            "opacity",
            "stroke-width",
            "stroke-linecap",
            "stroke-linejoin",
            "stroke-miterlimit",
            "stroke-dasharray",
            "stroke-dashoffset",
            "display",
            "visibility",
            "clip-path",
            "clip-rule",
            "image-rendering",
            "mask",
            "filter",
            "marker-start",
            "marker-mid",
            "marker-end",
            "marker",
            "font-size",
            "overflow",
        };
        return std::find(std::begin(kProperties), std::end(kProperties), name) !=
                   std::end(kProperties) ||
               detail::is_text_property(name);
    }

    // ------------------------------------------------------------------ geometry attributes

    Transform parse_transform_attr(const xmlNode* n, const std::string& text) {
        if (const std::optional<Transform> t = detail::parse_transform(text)) {
            const bool in_range =
                std::abs(t->a()) <= kMaxCoordinate && std::abs(t->b()) <= kMaxCoordinate &&
                std::abs(t->c()) <= kMaxCoordinate && std::abs(t->d()) <= kMaxCoordinate &&
                std::abs(t->e()) <= kMaxCoordinate && std::abs(t->f()) <= kMaxCoordinate;
            if (t->is_finite() && in_range) return *t;
        }
        // resvg's structure/transform and shapes/path/invalid-transform tests: an invalid
        // list is ignored and the element renders untransformed.
        warn(n, "transform", "invalid transform '" + text + "' ignored");
        return Transform();
    }

    // A length attribute in user units; `fallback` when absent or invalid.
    double length_attr(const xmlNode* n, std::string_view name, LengthAxis axis, double fallback) {
        const std::optional<std::string> v = attribute(n, name);
        if (!v) return fallback;
        const std::optional<Length> len = detail::parse_length(*v);
        if (!len) {
            warn(n, name, "invalid " + std::string(name) + " '" + *v + "' ignored");
            return fallback;
        }
        const double px = detail::resolve_length(*len, axis, context_);
        if (!std::isfinite(px) || std::abs(px) > kMaxCoordinate) {
            warn(n, name, std::string(name) + " '" + *v + "' is out of range; ignored");
            return fallback;
        }
        return px;
    }
    // A length attribute that may be absent ("auto" for rx/ry).
    std::optional<double> optional_length_attr(const xmlNode* n, std::string_view name,
                                               LengthAxis axis) {
        const std::optional<std::string> v = attribute(n, name);
        if (!v || trim(*v) == "auto") return std::nullopt;
        const std::optional<Length> len = detail::parse_length(*v);
        if (!len) {
            warn(n, name, "invalid " + std::string(name) + " '" + *v + "' ignored");
            return std::nullopt;
        }
        const double px = detail::resolve_length(*len, axis, context_);
        if (!std::isfinite(px) || std::abs(px) > kMaxCoordinate) {
            warn(n, name, std::string(name) + " '" + *v + "' is out of range; ignored");
            return std::nullopt;
        }
        return px;
    }

    std::optional<ViewBox> parse_view_box(const xmlNode* n) {
        const std::optional<std::string> v = attribute(n, "viewBox");
        if (!v) return std::nullopt;
        const auto [nums, complete] = detail::parse_number_list(*v);
        const bool in_range = std::all_of(
            nums.begin(), nums.end(), [](double num) { return std::abs(num) <= kMaxCoordinate; });
        if (!complete || nums.size() != 4 || !(nums[2] > 0.0) || !(nums[3] > 0.0) || !in_range) {
            warn(n, "viewBox", "invalid viewBox '" + *v + "' ignored");
            return std::nullopt;
        }
        return ViewBox{nums[0], nums[1], nums[2], nums[3]};
    }

    // The viewBox → viewport transform (SVG 2 §8.2, "equivalent transform").
    Transform view_box_transform(const ViewBox& vb, const xmlNode* n, double width, double height) {
        std::string par = "xMidYMid meet";
        if (const std::optional<std::string> v = attribute(n, "preserveAspectRatio")) par = *v;
        std::istringstream words(par);
        std::string align;
        std::string mode = "meet";
        words >> align;
        if (align == "defer") words >> align;
        words >> mode;
        static constexpr std::string_view kAligns[] = {
            "none",     "xMinYMin", "xMidYMin", "xMaxYMin", "xMinYMid",
            "xMidYMid", "xMaxYMid", "xMinYMax", "xMidYMax", "xMaxYMax"};
        if (std::find(std::begin(kAligns), std::end(kAligns), align) == std::end(kAligns) ||
            (mode != "meet" && mode != "slice")) {
            warn(n, "preserveAspectRatio", "invalid preserveAspectRatio '" + par + "' ignored");
            align = "xMidYMid";
            mode = "meet";
        }
        double sx = width / vb.width;
        double sy = height / vb.height;
        if (align != "none") {
            sx = sy = mode == "slice" ? std::max(sx, sy) : std::min(sx, sy);
        }
        double tx = -vb.x * sx;
        double ty = -vb.y * sy;
        const double free_x = width - vb.width * sx;
        const double free_y = height - vb.height * sy;
        if (align.find("xMid") != std::string::npos) tx += free_x / 2.0;
        if (align.find("xMax") != std::string::npos) tx += free_x;
        if (align.find("YMid") != std::string::npos) ty += free_y / 2.0;
        if (align.find("YMax") != std::string::npos) ty += free_y;
        return Transform(sx, 0, 0, sy, tx, ty);
    }

    // ------------------------------------------------------------------ elements

    void build_children(const xmlNode* parent, const ComputedStyle& parent_style,
                        std::vector<Node>& out) {
        for (const xmlNode* c = parent->children; c != nullptr; c = c->next) {
            if (c->type != XML_ELEMENT_NODE) continue;
            if (!is_svg_element(c)) {
                // Elements from other namespaces and everything inside them are not SVG.
                continue;
            }
            build_element(c, parent_style, out);
        }
    }

    void build_element(const xmlNode* n, const ComputedStyle& parent_style,
                       std::vector<Node>& out) {
        if (fatal_) return;
        // A safety net behind analyze(), which refuses such documents before building.
        if (++built_elements_ > kMaxExpandedElements || depth_ >= kMaxNestingDepth) {
            set_fatal(n, "too many or too deeply nested elements (limit)");
            return;
        }
        struct DepthGuard {
            int& depth;
            explicit DepthGuard(int& d) : depth(d) { ++depth; }
            ~DepthGuard() { --depth; }
            DepthGuard(const DepthGuard&) = delete;
            DepthGuard& operator=(const DepthGuard&) = delete;
        } guard(depth_);
        const std::string_view name = element_name(n);
        static constexpr std::string_view kSilent[] = {
            "defs",           "title",   "desc",     "metadata", "linearGradient",
            "radialGradient", "pattern", "clipPath", "mask",     "marker",
            "symbol",         "style",   "script",   "filter",   "hatch",
        };
        if (std::find(std::begin(kSilent), std::end(kSilent), name) != std::end(kSilent)) {
            // Not rendered directly (defs' children are templates, symbols render through
            // use; the rest are resources or metadata: paint servers are built where they
            // are referenced, paint_server.h).
            return;
        }
        if (!conditions_pass(n)) return;  // SVG 2 §5.8.2: not rendered, like display none.
        if (clip_mode_ && !is_clip_child(n)) return;  // CSS Masking 1 §6.1's content model.
        ComputedStyle style;
        compute_style(n, parent_style, style);
        if (style.display_none) return;
        if (clip_mode_) to_clip_style(style);
        // Lengths of this element resolve against its own font size.
        const double saved_font_size = context_.font_size;
        context_.font_size = style.font_size;
        const std::size_t first = out.size();
        build_styled_element(n, name, style, out);
        if (!style.clip_path.empty() || !style.mask.empty()) {
            Transform to_parent;
            if (const std::optional<std::string> t = attribute(n, "transform")) {
                to_parent = parse_transform_attr(n, *t);
            }
            masking_.apply(n, style.clip_path, style.mask, to_parent, out, first);
        }
        context_.font_size = saved_font_size;
    }

    void build_styled_element(const xmlNode* n, std::string_view name, const ComputedStyle& style,
                              std::vector<Node>& out) {
        Transform transform;
        if (const std::optional<std::string> t = attribute(n, "transform")) {
            transform = parse_transform_attr(n, *t);
        }

        if (name == "g" || name == "a" || name == "switch") {
            // A link renders as a group (SVG 2 §16.3); a switch as a group of its first child
            // whose conditions pass (SVG 2 §5.8.3).
            Group g;
            g.transform = transform;
            g.opacity = style.opacity;
            if (name == "switch") {
                for (const xmlNode* c = n->children; c != nullptr; c = c->next) {
                    // Unknown elements are skipped too (resvg's switch/non-SVG-child).
                    if (!is_svg_element(c) || !is_known_element(element_name(c)) ||
                        !conditions_pass(c)) {
                        continue;
                    }
                    build_element(c, style, g.children);
                    break;
                }
            } else {
                build_children(n, style, g.children);
            }
            out.push_back(node_of(n, std::move(g)));
            return;
        }
        if (name == "svg") {
            const double x = length_attr(n, "x", LengthAxis::kX, 0.0);
            const double y = length_attr(n, "y", LengthAxis::kY, 0.0);
            const double w = length_attr(n, "width", LengthAxis::kX, context_.viewport_width);
            const double h = length_attr(n, "height", LengthAxis::kY, context_.viewport_height);
            build_viewport(n, n, style, transform, x, y, w, h, out);
            return;
        }
        if (name == "use") {
            build_use(n, style, transform, out);
            return;
        }
        if (name == "text") {
            build_text(n, style, transform, out);
            return;
        }
        if (name == "image") {
            build_image(n, style, transform, out);
            return;
        }
        build_shape(n, name, style, transform, out);
    }

    // A basic shape or path. Kept out of build_styled_element, which recurses through groups
    // and use: its locals would otherwise sit in every level's stack frame.
    [[gnu::noinline]] void build_shape(const xmlNode* n, std::string_view name,
                                       const ComputedStyle& style, const Transform& transform,
                                       std::vector<Node>& out) {
        std::optional<Path> path;
        bool fill_allowed = true;
        if (name == "rect") {
            path = rect_path(n);
        } else if (name == "circle") {
            const double cx = length_attr(n, "cx", LengthAxis::kX, 0.0);
            const double cy = length_attr(n, "cy", LengthAxis::kY, 0.0);
            const double r = length_attr(n, "r", LengthAxis::kOther, 0.0);
            if (r > 0.0) path = ellipse_path(cx, cy, r, r);
        } else if (name == "ellipse") {
            path = ellipse_element_path(n);
        } else if (name == "line") {
            const auto x1 = static_cast<float>(length_attr(n, "x1", LengthAxis::kX, 0.0));
            const auto y1 = static_cast<float>(length_attr(n, "y1", LengthAxis::kY, 0.0));
            const auto x2 = static_cast<float>(length_attr(n, "x2", LengthAxis::kX, 0.0));
            const auto y2 = static_cast<float>(length_attr(n, "y2", LengthAxis::kY, 0.0));
            path = PathBuilder().move_to({x1, y1}).line_to({x2, y2}).finish();
            fill_allowed = false;  // A line has no interior.
        } else if (name == "polyline" || name == "polygon") {
            path = poly_path(n, name == "polygon");
        } else if (name == "path") {
            const std::optional<std::string> d = attribute(n, "d");
            if (d && d->size() > kMaxPathDataBytes) {
                warn(n, "d",
                     "path data longer than " + std::to_string(kMaxPathDataBytes) +
                         " bytes (limit); path skipped");
            } else if (d) {
                // Path data means the same wherever the element is used (no lengths, no
                // context): parsed once per element, however many `use`s instance it, and
                // its error reported once.
                auto [it, fresh] = parsed_paths_.try_emplace(n);
                if (fresh) {
                    PathDataResult r = parse_path_data(*d);
                    if (r.error_offset) {
                        warn(n, "d",
                             "path data error at offset " + std::to_string(*r.error_offset) + ": " +
                                 r.error + " (rendering up to it)");
                    }
                    it->second = std::move(r.path);
                }
                path = it->second;
            }
        } else {
            warn(n, "", "<" + std::string(name) + "> is not supported; skipped");
            return;
        }
        if (!path || !style.visible) return;
        std::optional<Shape> shape = make_shape(std::move(*path), style, fill_allowed);
        if (!shape) return;
        if (transform.is_identity() && style.opacity >= 1.0f) {
            out.push_back(node_of(n, std::move(*shape)));
            return;
        }
        // Shapes carry no transform or opacity: a group holds them (opacity on a shape
        // composites fill and stroke together, so it is a layer like a group's).
        Group g;
        g.transform = transform;
        g.opacity = style.opacity;
        g.children.push_back(node_of(n, std::move(*shape)));
        out.push_back(node_of(n, std::move(g)));
    }

    // <text> (issue #5): text.cpp lays it out; each run becomes a Shape styled like any
    // other shape, in a group carrying the element's transform and opacity.
    [[gnu::noinline]] void build_text(const xmlNode* n, const ComputedStyle& style,
                                      const Transform& transform, std::vector<Node>& out) {
        if (options_.fonts == nullptr) {
            warn(n, "", "text is not rendered: no font database was given");
            return;
        }
        struct Host final : detail::TextHost {
            Builder& b;
            std::vector<ComputedStyle> styles;
            // The element each style is of (the text, then its tspans), for the runs' source.
            std::vector<const xmlNode*> elements;
            Host(Builder& builder, const xmlNode* text, const ComputedStyle& root)
                : b(builder), styles{root}, elements{text} {}
            std::optional<std::size_t> child_style(const xmlNode* c, std::size_t parent) override {
                if (!conditions_pass(c)) return std::nullopt;
                ComputedStyle s;
                const ComputedStyle parent_style = styles[parent];
                b.compute_style(c, parent_style, s);
                if (s.display_none) return std::nullopt;
                styles.push_back(std::move(s));
                elements.push_back(c);
                return styles.size() - 1;
            }
            detail::ResolvedTextStyle resolved(std::size_t i) override {
                detail::ResolvedTextStyle r = detail::resolve_text_style(
                    styles[i].text, styles[i].font_size, length_context(i));
                r.visible = styles[i].visible;
                return r;
            }
            LengthContext length_context(std::size_t i) override {
                LengthContext c = b.context_;
                c.font_size = styles[i].font_size;
                return c;
            }
            void warn(const xmlNode* e, std::string_view attr, std::string message) override {
                b.warn(e, attr, std::move(message));
            }
        } host(*this, n, style);
        std::vector<detail::LaidOutText> runs =
            detail::layout_text_element(n, 0, host, *options_.fonts);
        Group g;
        g.transform = transform;
        g.opacity = style.opacity;
        const double saved_font_size = context_.font_size;
        // objectBoundingBox paints on text use the whole element's glyph box (paint_box_).
        const std::optional<Rect> saved_box = paint_box_;
        paint_box_ = Rect::empty();
        for (const detail::LaidOutText& laid : runs) {
            paint_box_ = paint_box_->joined(laid.box);  // the line boxes (text.h)
        }
        for (detail::LaidOutText& laid : runs) {
            const ComputedStyle& s = host.styles[laid.style];
            context_.font_size = s.font_size;  // For em stroke widths and dashes.
            // Fill and stroke as for a shape of the outline (its bbox for objectBoundingBox).
            std::optional<Shape> shape = make_shape(*laid.run.outline, s, true);
            if (!shape) continue;
            // A tspan's own opacity (SVG 2) is ignored, as resvg's text/tspan/with-opacity
            // reference shows; the text element's opacity is on the group.
            laid.run.outline = shape->path;
            laid.run.fill = std::move(shape->fill);
            laid.run.stroke = std::move(shape->stroke);
            g.children.push_back(node_of(host.elements[laid.style], std::move(laid.run)));
        }
        context_.font_size = saved_font_size;
        paint_box_ = saved_box;
        if (!g.children.empty()) out.push_back(node_of(n, std::move(g)));
    }

    // <image> (image.cpp): the data or file placed in a group with the element's transform
    // and opacity. Anything that cannot be loaded draws nothing, with a diagnostic.
    [[gnu::noinline]] void build_image(const xmlNode* n, const ComputedStyle& style,
                                       const Transform& transform, std::vector<Node>& out) {
        if (!style.visible) return;
        const std::optional<std::string> href = xml::href(n);
        if (!href) return;
        SvgOptions nested = options_;
        nested.filename = format_pos(element_pos(n)) + ": image";
        const int saved_base = detail::image_base_depth();
        detail::image_base_depth() = depth_;
        Result<detail::ImageContent> content = detail::load_image(*href, nested);
        detail::image_base_depth() = saved_base;
        if (!content) {
            warn(n, "href", "image not rendered: " + content.error().message);
            return;
        }
        detail::ImagePlacement place;
        place.x = length_attr(n, "x", LengthAxis::kX, 0.0);
        place.y = length_attr(n, "y", LengthAxis::kY, 0.0);
        place.width = optional_length_attr(n, "width", LengthAxis::kX);
        place.height = optional_length_attr(n, "height", LengthAxis::kY);
        if (const std::optional<std::string> par = attribute(n, "preserveAspectRatio")) {
            place.preserve_aspect_ratio = *par;
        }
        place.filter = style.image_filter;
        place.source = source_of(n);
        std::optional<Node> node = detail::place_image(
            *content, place, [&](std::string message) { warn(n, "preserveAspectRatio", message); });
        if (!node) return;
        Group g;
        g.transform = transform;
        g.opacity = style.opacity;
        g.children.push_back(std::move(*node));
        out.push_back(node_of(n, std::move(g)));
    }

    // A viewport (nested svg, or a symbol or svg instanced by use): `content` holds the
    // children and the viewBox, `sized` is where x/y/width/height came from. SVG 2 §8.2.
    void build_viewport([[maybe_unused]] const xmlNode* sized, const xmlNode* content,
                        const ComputedStyle& style, const Transform& transform, double x, double y,
                        double w, double h, std::vector<Node>& out) {
        // SVG 2 §8.2: a zero width or height disables rendering (negative is an error).
        if (!(w > 0.0) || !(h > 0.0)) return;
        const std::optional<ViewBox> vb = parse_view_box(content);
        Group g;
        g.transform = transform * Transform::translate(x, y);
        if (vb) g.transform = g.transform * view_box_transform(*vb, content, w, h);
        g.opacity = style.opacity;
        if (!style.overflow_visible) {
            // The viewport clips (SVG 2 §8.2, overflow hidden): its rectangle, given in the
            // coordinates outside the viewBox transform.
            const Transform outside = transform * Transform::translate(x, y);
            if (const std::optional<Transform> back = g.transform.inverted()) {
                g.clip = detail::Masking::rect_clip(
                    Rect::from_xywh(0.0f, 0.0f, static_cast<float>(w), static_cast<float>(h)),
                    *back * outside);
            }
        }
        const LengthContext saved = context_;
        context_.viewport_width = vb ? vb->width : w;
        context_.viewport_height = vb ? vb->height : h;
        build_children(content, style, g.children);
        context_ = saved;
        out.push_back(node_of(content, std::move(g)));
    }

    // `use` (SVG 2 §5.6): a group translated by x/y holding an instance of the target, which
    // inherits from the use element, not from its own parent.
    void build_use(const xmlNode* n, const ComputedStyle& style, const Transform& transform,
                   std::vector<Node>& out) {
        const std::optional<std::string> href = xml::href(n);
        if (!href) return;
        const xmlNode* target = use_target(n);
        if (target == nullptr) {
            const std::string_view ref = trim(*href);
            warn(n, "href",
                 ref.empty() || ref.front() == '#'
                     ? "use references a missing element '" + std::string(ref) + "'"
                     : "external use reference '" + std::string(ref) + "' is not supported");
            return;
        }
        const auto info = use_info_.find(n);
        if (info == use_info_.end() || info->second.cyclic) {
            warn(n, "href",
                 "use reference '" + std::string(trim(*href)) + "' is recursive; not rendered");
            return;
        }
        if (!is_svg_element(target)) return;
        // An element inside a non-SVG element is not rendered, so neither is its instance
        // (resvg's xlink-to-a-child-of-a-non-SVG-element).
        for (const xmlNode* p = target->parent; p != nullptr && p->type == XML_ELEMENT_NODE;
             p = p->parent) {
            if (!is_svg_element(p)) return;
        }
        const double x = length_attr(n, "x", LengthAxis::kX, 0.0);
        const double y = length_attr(n, "y", LengthAxis::kY, 0.0);
        const std::string_view target_name = element_name(target);
        if (target_name == "symbol" || target_name == "svg") {
            if (!conditions_pass(target)) return;
            ComputedStyle target_style;
            compute_style(target, style, target_style);
            if (target_style.display_none) return;
            // width/height on the use override the target's; both default to 100%.
            auto size = [&](std::string_view attr, LengthAxis axis, double fallback) {
                if (attribute(n, attr)) return length_attr(n, attr, axis, fallback);
                return length_attr(target, attr, axis, fallback);
            };
            const double w = size("width", LengthAxis::kX, context_.viewport_width);
            const double h = size("height", LengthAxis::kY, context_.viewport_height);
            Transform t = transform * Transform::translate(x, y);
            if (target_name == "svg") {
                // As a nested svg: its transform, then its x/y.
                if (const std::optional<std::string> st = attribute(target, "transform")) {
                    t = t * parse_transform_attr(target, *st);
                }
                t = t * Transform::translate(length_attr(target, "x", LengthAxis::kX, 0.0),
                                             length_attr(target, "y", LengthAxis::kY, 0.0));
            } else if (attribute(target, "transform")) {
                // SVG 1.1 has no transform on symbol and Chromium and resvg ignore it (resvg's
                // symbol/with-transform); SVG 2 would apply it.
                warn(target, "transform", "transform on <symbol> is ignored");
            }
            Group g;
            g.transform = t;
            g.opacity = style.opacity;
            build_viewport(n, target, target_style, Transform(), 0.0, 0.0, w, h, g.children);
            out.push_back(node_of(n, std::move(g)));
            return;
        }
        Group g;
        g.transform = transform * Transform::translate(x, y);
        g.opacity = style.opacity;
        build_element(target, style, g.children);
        out.push_back(node_of(n, std::move(g)));
    }

    std::optional<Path> rect_path(const xmlNode* n) {
        const double x = length_attr(n, "x", LengthAxis::kX, 0.0);
        const double y = length_attr(n, "y", LengthAxis::kY, 0.0);
        const double w = length_attr(n, "width", LengthAxis::kX, 0.0);
        const double h = length_attr(n, "height", LengthAxis::kY, 0.0);
        // SVG 2 §10.2: a zero or negative size disables rendering (negative is an error).
        if (!(w > 0.0) || !(h > 0.0)) return std::nullopt;
        std::optional<double> rx = optional_length_attr(n, "rx", LengthAxis::kX);
        std::optional<double> ry = optional_length_attr(n, "ry", LengthAxis::kY);
        // Negative radii are errors, treated as auto (SVG 1.1 §9.2 and resvg's tests).
        if (rx && *rx < 0.0) rx.reset();
        if (ry && *ry < 0.0) ry.reset();
        // auto: one given → the other equals it (SVG 2 §10.2), then clamp to half the size.
        if (!rx) rx = ry;
        if (!ry) ry = rx;
        const double rxc = std::min(rx.value_or(0.0), w / 2.0);
        const double ryc = std::min(ry.value_or(0.0), h / 2.0);
        const Rect r = Rect::from_xywh(static_cast<float>(x), static_cast<float>(y),
                                       static_cast<float>(w), static_cast<float>(h));
        if (rxc > 0.0 && ryc > 0.0) {
            return PathBuilder()
                .add_round_rect(r, {static_cast<float>(rxc), static_cast<float>(ryc)})
                .finish();
        }
        return PathBuilder().add_rect(r).finish();
    }

    static std::optional<Path> ellipse_path(double cx, double cy, double rx, double ry) {
        return PathBuilder()
            .add_ellipse({static_cast<float>(cx), static_cast<float>(cy)},
                         {static_cast<float>(rx), static_cast<float>(ry)})
            .finish();
    }

    std::optional<Path> ellipse_element_path(const xmlNode* n) {
        const double cx = length_attr(n, "cx", LengthAxis::kX, 0.0);
        const double cy = length_attr(n, "cy", LengthAxis::kY, 0.0);
        std::optional<double> rx = optional_length_attr(n, "rx", LengthAxis::kX);
        std::optional<double> ry = optional_length_attr(n, "ry", LengthAxis::kY);
        if (rx && *rx < 0.0) rx.reset();
        if (ry && *ry < 0.0) ry.reset();
        // SVG 2 §10.4: auto radii take the other's value.
        if (!rx) rx = ry;
        if (!ry) ry = rx;
        if (!rx || !(*rx > 0.0) || !(*ry > 0.0)) return std::nullopt;
        return ellipse_path(cx, cy, *rx, *ry);
    }

    std::optional<Path> poly_path(const xmlNode* n, bool close) {
        const std::optional<std::string> v = attribute(n, "points");
        if (!v) return std::nullopt;
        auto [nums, complete] = detail::parse_number_list(*v);
        if (!complete) {
            // SVG 1.1 §9.7.1 error rule: render the points up to the error.
            warn(n, "points", "invalid points list; rendering up to the error");
        }
        if (nums.size() % 2 != 0) nums.pop_back();  // An odd coordinate is dropped.
        if (nums.size() < 4) return std::nullopt;   // One point draws nothing.
        PathBuilder b;
        for (std::size_t i = 0; i + 1 < nums.size(); i += 2) {
            const Point p{static_cast<float>(nums[i]), static_cast<float>(nums[i + 1])};
            if (i == 0) {
                b.move_to(p);
            } else {
                b.line_to(p);
            }
        }
        if (close) b.close();
        return b.finish();
    }

    // `bbox`: the painted element's fill bounds, for objectBoundingBox paint servers.
    std::optional<Paint> resolve_paint(const PaintValue& v, const ComputedStyle& style,
                                       const Rect& bbox) {
        switch (v.kind) {
            case PaintValue::Kind::kServer: {
                std::optional<Paint> fallback;
                if (v.fallback == PaintValue::Kind::kColor) {
                    fallback = SolidPaint{v.color};
                } else if (v.fallback == PaintValue::Kind::kCurrentColor) {
                    fallback = SolidPaint{style.color};
                }
                return paint_servers_.resolve(v.server, bbox, fallback);
            }
            case PaintValue::Kind::kNone:
                return std::nullopt;
            case PaintValue::Kind::kColor:
                return Paint{SolidPaint{v.color}};
            case PaintValue::Kind::kCurrentColor:
                return Paint{SolidPaint{style.color}};
        }
        return std::nullopt;
    }

    std::optional<Shape> make_shape(Path path, const ComputedStyle& style, bool fill_allowed) {
        Shape shape;
        // SVG's bounding box: the fill geometry; a text element's whole box (paint_box_). Only
        // paint servers read it, and a tight bound walks every curve of every instance.
        const bool servers = style.fill.kind == PaintValue::Kind::kServer ||
                             style.stroke.kind == PaintValue::Kind::kServer;
        const Rect bbox = paint_box_ ? *paint_box_ : (servers ? path.tight_bounds() : Rect{});
        if (fill_allowed) {
            if (std::optional<Paint> p = resolve_paint(style.fill, style, bbox)) {
                shape.fill = FillStyle{std::move(*p), style.fill_rule, style.fill_opacity};
            }
        }
        const double width =
            detail::resolve_length(style.stroke_width, LengthAxis::kOther, context_);
        if (std::optional<Paint> p = resolve_paint(style.stroke, style, bbox); p && width > 0.0) {
            StrokeFill stroke;
            stroke.paint = std::move(*p);
            stroke.opacity = style.stroke_opacity;
            stroke.style.width = static_cast<float>(width);
            stroke.style.cap = style.cap;
            stroke.style.join = style.join;
            stroke.style.miter_limit = style.miter_limit;
            std::vector<float> dashes;
            for (const Length& d : style.dashes) {
                dashes.push_back(
                    static_cast<float>(detail::resolve_length(d, LengthAxis::kOther, context_)));
            }
            // Normalised here so every backend sees an even, non-negative pattern or none.
            stroke.style.dashes = normalize_dashes(dashes);
            if (!stroke.style.dashes.empty()) {
                stroke.style.dash_offset = static_cast<float>(
                    detail::resolve_length(style.dash_offset, LengthAxis::kOther, context_));
            }
            shape.stroke = std::move(stroke);
        }
        if (!shape.fill && !shape.stroke) return std::nullopt;
        shape.path = std::make_shared<const Path>(std::move(path));
        return shape;
    }

    // The bounds of a group's content in the coordinates `to_root` maps to, strokes included
    // (half the width on every side, an over-estimate at miters that only matters here).
    static Rect node_bounds(const Group& g, const Transform& to_parent) {
        const Transform t = to_parent * g.transform;
        Rect r = Rect::empty();
        for (const Node& child : g.children) {
            if (const Group* cg = std::get_if<Group>(&child.item)) {
                r = r.joined(node_bounds(*cg, t));
            } else if (const Shape* s = std::get_if<Shape>(&child.item)) {
                Rect b = s->path->tight_bounds();
                if (s->stroke) b = b.outset(s->stroke->style.width / 2.0f);
                r = r.joined(t.map_rect(b));
            } else if (const TextRun* run = std::get_if<TextRun>(&child.item)) {
                if (run->outline == nullptr) continue;
                Rect b = run->outline->tight_bounds();
                if (run->stroke) b = b.outset(run->stroke->style.width / 2.0f);
                r = r.joined(t.map_rect(b));
            }
        }
        return r;
    }

    std::string_view text_;
    const SvgOptions& options_;
    xmlDoc* doc_;
    std::vector<std::size_t> line_starts_;
    // The pre-scan's start tags (markup_scan.h), which elements have which, and the next one
    // to match.
    std::vector<detail::StartTag> tags_;
    std::unordered_map<const xmlNode*, std::size_t> tag_of_;
    std::size_t next_tag_ = 0;
    // Set while building an SVG image's document (image.h's image_base_depth): its nodes get
    // no source (source_of).
    bool in_image_document_ = detail::image_base_depth() != 0;
    std::unordered_map<std::string, const xmlNode*> ids_;
    // Each <path> element's parsed data (nullopt: nothing drew), by element (build_shape).
    std::unordered_map<const xmlNode*, std::optional<Path>> parsed_paths_;
    std::vector<Diagnostic> diagnostics_;
    std::size_t unlisted_diagnostics_ = 0;
    LengthContext context_;
    std::vector<detail::CssRule> css_rules_;
    // The <style> element each rule came from, and the rules matching each element (those
    // with any), in cascade order (match_style_sheet).
    std::vector<const xmlNode*> css_rule_source_;
    std::size_t css_declarations_ = 0;
    std::unordered_map<const xmlNode*, std::vector<const detail::CssRule*>> sheet_matches_;
    // Parsed `style` attributes by element, and the declarations and attributes compute_style
    // has read so far (bounded by kMaxStyleWork).
    mutable std::unordered_map<const xmlNode*, std::vector<detail::Declaration>>
        style_declarations_;
    std::size_t style_work_ = 0;
    std::unordered_map<const xmlNode*, UseInfo> use_info_;
    std::optional<std::string> fatal_;  // A limit error: the document is refused.
    std::size_t element_count_ = 0;
    std::size_t built_elements_ = 0;
    int depth_ = 0;
    bool non_positive_size_ = false;

    // ------------------------------------------------------------------ clipping and masking

    // Shapes, text, and use of them: what a clipPath may hold (CSS Masking 1 §6.1).
    static bool is_clip_shape(std::string_view name) {
        static constexpr std::string_view kAllowed[] = {"rect",     "circle",  "ellipse", "line",
                                                        "polyline", "polygon", "path",    "text"};
        return std::find(std::begin(kAllowed), std::end(kAllowed), name) != std::end(kAllowed);
    }
    bool is_clip_child(const xmlNode* n) const {
        const std::string_view name = element_name(n);
        if (name != "use") return is_clip_shape(name);
        const xmlNode* target = use_target(n);
        return target != nullptr && is_clip_shape(element_name(target));
    }
    // Clip content is opaque black with clip-rule, without strokes or opacity (clip mode);
    // masks inside it do nothing (resvg's clipPath/mask-has-no-effect).
    static void to_clip_style(ComputedStyle& s) {
        s.fill = PaintValue{PaintValue::Kind::kColor, Color::black()};
        s.fill_opacity = 1.0f;
        s.fill_rule = s.clip_rule;
        s.stroke = PaintValue{};
        s.opacity = 1.0f;
        s.mask.clear();
    }
    // The computed style of `n` from the root down (for resource content, which inherits from
    // the resource's ancestors, not from the referencing element).
    ComputedStyle style_chain(const xmlNode* n) {
        std::vector<const xmlNode*> chain;
        for (const xmlNode* p = n; p != nullptr && p->type == XML_ELEMENT_NODE; p = p->parent) {
            chain.push_back(p);
        }
        ComputedStyle style;
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            ComputedStyle child;
            compute_style(*it, style, child);
            style = std::move(child);
        }
        return style;
    }
    // A property as written on `n`: the presentation attribute, then its `style` declaration.
    std::optional<std::string> declared(const xmlNode* n, std::string_view name) const {
        std::optional<std::string> value = attribute(n, name);
        for (const detail::Declaration& d : style_declarations(n)) {
            if (d.name == name) value = d.value;
        }
        return value;
    }

    struct MaskingHostImpl final : detail::MaskingHost {
        Builder& b;
        explicit MaskingHostImpl(Builder& builder) : b(builder) {}
        const xmlNode* element_by_id(std::string_view id) override {
            const auto it = b.ids_.find(std::string(id));
            return it == b.ids_.end() ? nullptr : it->second;
        }
        std::string declared_link(const xmlNode* n, detail::MaskLink link) override {
            const std::optional<std::string> v =
                b.declared(n, link == detail::MaskLink::kClipPath ? "clip-path" : "mask");
            if (!v) return {};
            return detail::parse_func_iri(*v).value_or(std::string());
        }
        void build_resource_children(const xmlNode* resource, bool clip,
                                     std::vector<Node>& out) override {
            const ComputedStyle style = b.style_chain(resource);
            const bool saved = b.clip_mode_;
            b.clip_mode_ = clip;
            b.build_children(resource, style, out);
            b.clip_mode_ = saved;
        }
        Transform transform_attr(const xmlNode* n) override {
            const std::optional<std::string> t = attribute(n, "transform");
            return t ? b.parse_transform_attr(n, *t) : Transform();
        }
        double user_length(const xmlNode* n, std::string_view name, LengthAxis axis,
                           double fallback) override {
            return b.length_attr(n, name, axis, fallback);
        }
        std::pair<double, double> viewport_size() override {
            return {b.context_.viewport_width, b.context_.viewport_height};
        }
        std::optional<std::string> property(const xmlNode* n, std::string_view name) override {
            return b.declared(n, name);
        }
        SourcePos source_of(const xmlNode* n) override { return b.source_of(n); }
        void warn(const xmlNode* n, std::string_view attr, std::string message) override {
            b.warn(n, attr, std::move(message));
        }
    };
    MaskingHostImpl masking_host_{*this};
    detail::Masking masking_{masking_host_};
    // Building clipPath content (to_clip_style, is_clip_child).
    bool clip_mode_ = false;
    // ------------------------------------------------------------------ paint servers

    // The cascaded value of a property ComputedStyle does not carry (stop-color,
    // stop-opacity): presentation attribute, sheet and `style` declarations, !important last.
    std::optional<std::string> cascaded(const xmlNode* n, std::string_view name) const {
        std::optional<std::string> normal = attribute(n, name);
        std::optional<std::string> important;
        for (const detail::CssRule* r : sheet_rules(n)) {
            for (const detail::Declaration& d : r->declarations) {
                if (d.name == name) (d.important ? important : normal) = d.value;
            }
        }
        for (const detail::Declaration& d : style_declarations(n)) {
            if (d.name == name) (d.important ? important : normal) = d.value;
        }
        return important ? important : normal;
    }

    struct PaintHostImpl final : detail::PaintServerHost {
        Builder& b;
        explicit PaintHostImpl(Builder& builder) : b(builder) {}
        const xmlNode* element_by_id(std::string_view id) override {
            const auto it = b.ids_.find(std::string(id));
            return it == b.ids_.end() ? nullptr : it->second;
        }
        std::optional<std::string> property(const xmlNode* n, std::string_view name) override {
            return b.cascaded(n, name);
        }
        Color current_color(const xmlNode* n) override { return b.style_chain(n).color; }
        std::optional<Transform> transform_attr(const xmlNode* n, std::string_view name) override {
            const std::optional<std::string> t = attribute(n, name);
            if (!t) return std::nullopt;
            return b.parse_transform_attr(n, *t);
        }
        LengthContext length_context() override { return b.context_; }
        std::optional<Transform> view_box(const xmlNode* n, const xmlNode* aspect, double width,
                                          double height) override {
            const std::optional<ViewBox> vb = b.parse_view_box(n);
            if (!vb) return std::nullopt;
            return b.view_box_transform(*vb, aspect, width, height);
        }
        void build_pattern_children(const xmlNode* pattern, std::vector<Node>& out) override {
            // Pattern content has its own boxes and is never clip content.
            const ComputedStyle style = b.style_chain(pattern);
            const bool saved_clip = b.clip_mode_;
            const std::optional<Rect> saved_box = b.paint_box_;
            b.clip_mode_ = false;
            b.paint_box_.reset();
            b.build_children(pattern, style, out);
            b.clip_mode_ = saved_clip;
            b.paint_box_ = saved_box;
        }
        SourcePos source_of(const xmlNode* n) override { return b.source_of(n); }
        void warn(const xmlNode* n, std::string_view attr, std::string message) override {
            b.warn(n, attr, std::move(message));
        }
    };
    PaintHostImpl paint_host_{*this};
    detail::PaintServers paint_servers_{paint_host_};
    // A text element's bounding box while its runs are made (objectBoundingBox paint units
    // refer to the whole element, SVG 2 §8.10).
    std::optional<Rect> paint_box_;
};

}  // namespace

Result<SvgDocument> parse_svg(std::string_view text, const SvgOptions& options) {
    if (text.size() > kMaxDocumentBytes) {
        return make_error(ErrorCode::kLimit,
                          options.filename + ":1:1: document is larger than the 64 MiB limit");
    }
    if (text.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        return make_error(ErrorCode::kLimit, options.filename + ":1:1: document too large");
    }
    // The markup pre-scan bounds what libxml2 would spend super-linear time on (attributes
    // and namespaces per element, DTD defaults), before it reads a byte, and gives the start
    // tags' offsets for positions. libxml2 reads only as far as the markup is well-formed.
    detail::MarkupScan scan = detail::scan_markup(text);
    if (scan.refusal) {
        std::size_t line = 1;
        std::size_t line_start = 0;
        for (std::size_t i = 0; i < scan.refusal->offset; ++i) {
            if (text[i] == '\n') {
                ++line;
                line_start = i + 1;
            }
        }
        return make_error(ErrorCode::kLimit,
                          options.filename + ":" + std::to_string(line) + ":" +
                              std::to_string(scan.refusal->offset - line_start + 1) + ": " +
                              scan.refusal->message);
    }
    const std::string_view parsed = text.substr(0, scan.parse_bytes);
    std::unique_ptr<xmlParserCtxt, ParserCtxtFree> ctxt(xmlNewParserCtxt());
    if (!ctxt) return make_error(ErrorCode::kLimit, options.filename + ":1:1: out of memory");
    XmlErrorCapture capture;
    // Errors go to our handler only (not stderr); restored below. libxml2 keeps the error
    // handler per thread, but the entity loader is process-wide: parse_svg is not meant to be
    // called from several threads at once.
    void* const previous_error_context = xmlStructuredErrorContext;
    const xmlStructuredErrorFunc previous_error_handler = xmlStructuredError;
    xmlSetStructuredErrorFunc(&capture, capture_xml_error);
    const xmlExternalEntityLoader previous_loader = xmlGetExternalEntityLoader();
    xmlSetExternalEntityLoader(refuse_external_entity);
    // NOENT expands internal entities (the resvg corpus uses them); NONET forbids fetching.
    // XML_PARSE_HUGE stays off so libxml2's entity-amplification limits apply. BIG_LINES keeps
    // element line numbers past 65535 (diagnostic positions).
    std::unique_ptr<xmlDoc, XmlDocFree> doc(xmlCtxtReadMemory(
        ctxt.get(), parsed.data(), static_cast<int>(parsed.size()), options.filename.c_str(),
        nullptr, XML_PARSE_NONET | XML_PARSE_NOENT | XML_PARSE_BIG_LINES));
    const bool well_formed = ctxt->wellFormed != 0;
    xmlSetExternalEntityLoader(previous_loader);
    xmlSetStructuredErrorFunc(previous_error_context, previous_error_handler);
    // A prefix that libxml2 found well-formed cannot be the document (the scan stopped at
    // markup that is not): still an error.
    if (!doc || !well_formed || capture.has_error || parsed.size() != text.size()) {
        if (!capture.has_error) capture.message = "malformed XML";
        return make_error(ErrorCode::kParse,
                          options.filename + ":" + std::to_string(std::max(capture.line, 1)) + ":" +
                              std::to_string(std::max(capture.column, 1)) + ": " + capture.message);
    }
    return Builder(text, options, doc.get(), std::move(scan.tags)).build();
}

Result<SvgDocument> load_svg(const std::string& path, SvgOptions options) {
    const bool from_stdin = path == "-";
    if (!from_stdin) {
        if (options.filename == SvgOptions{}.filename) options.filename = path;
        if (options.base_dir.empty()) {
            const std::filesystem::path folder = std::filesystem::path(path).parent_path();
            options.base_dir = folder.empty() ? "." : folder.string();
        }
    }
    // One bounded reader for files, FIFOs and stdin alike (bounded_read.h): it stops one byte
    // past the limit, whatever size the file claims (a device says 0, a pipe nothing).
    ReadOptions read;
    read.limit_bytes = kMaxDocumentBytes;
    read.allow_streams = true;  // Users pipe documents in: /dev/stdin, a named pipe.
    Result<std::vector<std::uint8_t>> bytes =
        from_stdin ? read_fd_bounded(STDIN_FILENO, kMaxDocumentBytes, options.filename)
                   : read_file_bounded(path, read);
    if (!bytes) {
        if (bytes.error().code != ErrorCode::kLimit) return bytes.error();
        // The document's errors all read FILE:LINE:COL (parse_svg's own size check says the same).
        return make_error(ErrorCode::kLimit, options.filename +
                                                 ":1:1: document is larger than the " +
                                                 format_byte_limit(kMaxDocumentBytes) + " limit");
    }
    return parse_svg(std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()),
                     options);
}

std::optional<Color> parse_svg_color(std::string_view text) { return detail::parse_color(text); }

}  // namespace vellum
