#pragma once

// What parsing a document will hold in memory, estimated from its text before libxml2 builds
// anything (issue #12: a 57 MB file of 950,000 rects took 1.36 GB as a libxml2 tree alone and
// 2.9 GB with its scene, before any limit looked). One pass over the text counts start tags
// and attributes; the tree and the scene cost about the same per element and per attribute
// whatever their content, so their count bounds the memory. Private to svg/.

#include <cstddef>
#include <string_view>

#include "vellum/scene/scene.h"

namespace vellum::detail {

/// Bytes per element and per attribute the estimate charges: a libxml2 element node and the
/// white-space text node beside it (~120 B each plus allocator overhead) and the scene node
/// made of it (a Node is ~620 B, with its path); an attribute node, its value's text node and
/// string. Measured with heaptrack on flat documents of rects (2.3 KB per 5-attribute rect).
inline constexpr double kBytesPerElement = 1000.0;
inline constexpr double kBytesPerAttribute = 250.0;

/// The estimate for a document's text.
struct ParseCost {
    /// Start tags (and empty-element tags) outside comments, CDATA, processing instructions and
    /// the DOCTYPE.
    std::size_t elements = 0;
    /// Attributes of those tags.
    std::size_t attributes = 0;
    /// The text itself plus kBytesPerElement and kBytesPerAttribute for each.
    double bytes = 0.0;
    /// Where the running estimate first passed the limit given to estimate_parse_cost (the
    /// start tag's line and column); unknown when it did not.
    SourcePos first_over;
};

/// Scans `text` once (linear, no allocation). With `limit` > 0, records where the estimate
/// passes it and stops there (the rest is not counted).
ParseCost estimate_parse_cost(std::string_view text, double limit = 0.0);

}  // namespace vellum::detail
