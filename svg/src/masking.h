#pragma once

// SVG clipping and masking (issue #6; SVG 2 §14, CSS Masking 1): `clip-path` and `mask`
// references on elements become scene.h Masks on a group wrapping the element's nodes;
// clipPath content is opaque black fills (the builder renders it in "clip mode"), mask content
// renders as usual. Private to svg/; svg.cpp reaches the builder's cascade through MaskingHost.

#include <libxml/tree.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "style.h"
#include "vellum/scene/scene.h"
#include "vellum/vector/rect.h"
#include "vellum/vector/transform.h"

namespace vellum::detail {

/// The id of a `url(#id)` FuncIRI (quotes and surrounding space allowed), "" for `none`;
/// nullopt for anything else (an external or malformed reference).
std::optional<std::string> parse_func_iri(std::string_view value);

/// Which reference property.
enum class MaskLink : std::uint8_t { kClipPath, kMask };

/// What the masking code needs from the document builder.
class MaskingHost {
  public:
    virtual ~MaskingHost() = default;
    /// The element with this id, or null.
    virtual const xmlNode* element_by_id(std::string_view id) = 0;
    /// The id `n` references through `link` as written on it (presentation attribute or
    /// `style`; style sheets are not consulted), "" when none. Used by the recursion pre-pass.
    virtual std::string declared_link(const xmlNode* n, MaskLink link) = 0;
    /// Renders the children of clipPath or mask element `resource` into `out` as the document
    /// would, styled from the resource's own ancestors; `clip`: in clip mode (shapes, text and
    /// use of them only, as opaque black fills with clip-rule, no strokes). `content_transform`
    /// maps the content into the referencing element's parent (the scale images are drawn
    /// at, image.h).
    virtual void build_resource_children(const xmlNode* resource, bool clip,
                                         const Transform& content_transform,
                                         std::vector<Node>& out) = 0;
    /// The `transform` attribute of `n` (identity when absent or invalid).
    virtual Transform transform_attr(const xmlNode* n) = 0;
    /// A length attribute of `n` in user units, percentages of the current viewport; `fallback`
    /// when absent or invalid.
    virtual double user_length(const xmlNode* n, std::string_view name, LengthAxis axis,
                               double fallback) = 0;
    /// The current viewport's width and height in user units.
    virtual std::pair<double, double> viewport_size() = 0;
    /// The value of a non-inherited property of `n` (presentation attribute, style sheet and
    /// `style`, as the cascade gives it), nullopt when not set. For mask-type.
    virtual std::optional<std::string> property(const xmlNode* n, std::string_view name) = 0;
    /// The Node::source of a node made from `n` (its start tag; unknown in an SVG image's
    /// own document).
    virtual SourcePos source_of(const xmlNode* n) = 0;
    /// Adds a diagnostic at `n` (attribute `attr`, or the element when empty).
    virtual void warn(const xmlNode* n, std::string_view attr, std::string message) = 0;
};

/// Clip and mask references of one document.
class Masking {
  public:
    explicit Masking(MaskingHost& host) : host_(host) {}

    /// resvg's repair of recursive links (idea from usvg's fix_recursive_links), run once over
    /// the document before building: for each clipPath (mask) in document order, a clip-path
    /// (mask) reference to it from inside it is dropped, and so is one from inside an element
    /// it references back to it. Cycles that remain are caught while building (the element
    /// that closes one is not rendered).
    void drop_recursive_links(const xmlNode* root);

    /// Whether the pre-pass dropped `n`'s `link`.
    bool dropped(const xmlNode* n, MaskLink link) const { return dropped_.count({n, link}) != 0; }

    /// Applies element `n`'s clip-path and mask references (ids as parse_func_iri gives them,
    /// "" for none) to the nodes it rendered, nodes[first..]: they move into one group with
    /// the clip and the mask (its source `n`'s), or are removed when the element is not
    /// rendered (a reference to a clipPath with no content, an objectBoundingBox resource on an
    /// empty box, a recursive reference). `to_parent` maps the element's user space (after its
    /// transform) to the space the nodes live in. A reference to a missing element, or to one of
    /// the wrong kind, is ignored with a diagnostic, as resvg and browsers do.
    void apply(const xmlNode* n, const std::string& clip_id, const std::string& mask_id,
               const Transform& to_parent, std::vector<Node>& nodes, std::size_t first);

    /// A clip to rectangle `r` given in the coordinates that `to_group` maps into the clipped
    /// group's (for nested viewports: the viewport rectangle).
    static std::shared_ptr<const Mask> rect_clip(const Rect& r, const Transform& to_group);

  private:
    // Where a resource sits: the referencing element's user space and bounding box.
    struct Target {
        Transform to_parent;
        std::optional<Rect> bbox;  // nullopt: no geometry (nothing to measure).
    };
    // The kind of failure when building a resource: not rendered at all, or ignored.
    enum class Outcome : std::uint8_t { kOk, kIgnore, kHide };

    const xmlNode* resolve(const xmlNode* n, const std::string& id, std::string_view property,
                           std::string_view element);
    Outcome clip_mask(const xmlNode* clip, const Target& target, std::shared_ptr<const Mask>& out);
    Outcome mask_mask(const xmlNode* mask, const Target& target, std::shared_ptr<const Mask>& out);
    bool on_stack(const xmlNode* n) const;

    MaskingHost& host_;
    std::set<std::pair<const xmlNode*, MaskLink>> dropped_;
    // Resources being built, for cycles the pre-pass left.
    std::vector<const xmlNode*> stack_;
};

/// The bounding box of the fills' geometry (no strokes) of `nodes`, mapped by `xf`;
/// Rect::empty() when there is none. TextRuns count by their outline.
Rect fill_bounds(const std::vector<Node>& nodes, std::size_t first, const Transform& xf);

}  // namespace vellum::detail
