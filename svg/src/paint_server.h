#pragma once

// SVG paint servers (issue #4; SVG 1.1 §13, SVG 2 §13–14): linearGradient, radialGradient and
// pattern elements, with href inheritance, become fill/paint.h paints with their units already
// resolved against the painted element's bounding box. Private to svg/; svg.cpp reaches the
// builder (the cascade, lengths, pattern content) through PaintServerHost.

#include <libxml/tree.h>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "href_chain.h"
#include "style.h"
#include "vellum/scene/scene.h"

namespace vellum::detail {

/// A `url(#id) fallback` paint value, split: `id` without the '#', `fallback` the trimmed
/// text after the closing parenthesis ("" when none).
struct PaintReference {
    std::string id;
    std::string fallback;
};

/// Parses `url(#id)`, `url('#id')` or `url("#id")`, optionally followed by a fallback paint.
/// nullopt when the text is not a url() value; a url() that is not a local reference ("#"
/// followed by at least one character) gives an empty id.
std::optional<PaintReference> parse_paint_reference(std::string_view text);

/// What the paint-server code needs from the document builder.
class PaintServerHost {
  public:
    virtual ~PaintServerHost() = default;
    /// The element with this id, or null.
    virtual const xmlNode* element_by_id(std::string_view id) = 0;
    /// The cascaded value of property `name` on `n` (presentation attribute, style sheet and
    /// `style`), nullopt when not set. For stop-color, stop-opacity, fill and stroke.
    virtual std::optional<std::string> property(const xmlNode* n, std::string_view name) = 0;
    /// The computed `color` of `n` (inherited through its ancestors), for currentColor.
    virtual Color current_color(const xmlNode* n) = 0;
    /// The transform list in attribute `name` of `n`; nullopt when absent. An invalid list
    /// gives the identity (with a diagnostic), as for `transform`.
    virtual std::optional<Transform> transform_attr(const xmlNode* n, std::string_view name) = 0;
    /// The lengths context of the element being painted (its viewport and font size).
    virtual LengthContext length_context() = 0;
    /// The viewBox of `n` mapped onto a width × height viewport with the preserveAspectRatio
    /// of `aspect`; nullopt when `n` has no valid viewBox.
    virtual std::optional<Transform> view_box(const xmlNode* n, const xmlNode* aspect, double width,
                                              double height) = 0;
    /// Renders the children of `pattern` into `out` as the document would, styled from the
    /// pattern's own ancestors (not from the painted element).
    virtual void build_pattern_children(const xmlNode* pattern, std::vector<Node>& out) = 0;
    /// The Node::source of a node made from `n` (its start tag; unknown in an SVG image's
    /// own document).
    virtual SourcePos source_of(const xmlNode* n) = 0;
    /// Adds a diagnostic at `n` (attribute `attr`, or the element when empty).
    virtual void warn(const xmlNode* n, std::string_view attr, std::string message) = 0;
};

/// The paint servers of one document.
class PaintServers {
  public:
    explicit PaintServers(PaintServerHost& host) : host_(host), chains_(host) {}

    /// True for linearGradient, radialGradient, pattern and hatch elements.
    static bool is_paint_server(const xmlNode* n);

    /// usvg's repair of recursive patterns (idea from its fix_recursive_patterns), run once
    /// before building: for each pattern in document order, a fill (stroke) inside it that
    /// references the pattern itself, or that references an element which has a descendant
    /// referencing the pattern, has that descendant's reference dropped (painted none).
    void drop_recursive_patterns(const xmlNode* root);

    /// The pre-pass bounding href chains (href_chain.h): the first paint server under `root`
    /// whose chain is longer than kMaxHrefChain, or null.
    const xmlNode* overlong_href_chain(const xmlNode* root) { return chains_.check(root); }

    /// Whether the pre-pass dropped `n`'s `property` ("fill" or "stroke").
    bool dropped(const xmlNode* n, std::string_view property) const {
        return dropped_.count({n, std::string(property)}) != 0;
    }

    /// The paint of paint server `server` for an element whose bounding box (fill geometry,
    /// user space) is `bbox`, units resolved (resolve_paint_units). `fallback`: what the
    /// `url()` value names to use when the server cannot paint (no stops, objectBoundingBox
    /// units on a box without width or height, a pattern without width or height); nullopt
    /// for none. nullopt: paint nothing.
    std::optional<Paint> resolve(const xmlNode* server, const Rect& bbox,
                                 const std::optional<Paint>& fallback);

  private:
    // A paint that is unusable (use the fallback) rather than one that paints nothing.
    struct Resolved {
        std::optional<Paint> paint;
        bool use_fallback = false;
    };
    Resolved gradient(const xmlNode* server, const Rect& bbox);
    Resolved pattern(const xmlNode* server, const Rect& bbox);
    // The stops of `gradient`'s own <stop> children, computed once per gradient.
    const std::vector<ColorStop>& stops_of(const xmlNode* gradient);
    Transform server_transform(const xmlNode* server, const char* name);

    PaintServerHost& host_;
    HrefChains chains_;
    std::map<const xmlNode*, std::vector<ColorStop>> stops_;
    std::set<std::pair<const xmlNode*, std::string>> dropped_;
    // Patterns whose content is being built, for cycles the pre-pass left (through `use`).
    std::vector<const xmlNode*> stack_;
    // Built pattern children by source element and the length context they were built in
    // (Nodes share their paths and nested pattern contents, so copies are shallow).
    using ContentKey = std::tuple<const xmlNode*, double, double, double>;
    std::map<ContentKey, std::vector<Node>> content_cache_;
};

}  // namespace vellum::detail
