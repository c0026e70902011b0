#pragma once

// The libxml2 accessors every part of the SVG reader uses (svg.cpp, paint servers, masking,
// text, hatches): element names, attribute values, href.

#include <libxml/tree.h>

#include <optional>
#include <string>
#include <string_view>

namespace vellum::xml {

/// Frees a libxml2 string (for std::unique_ptr<xmlChar, CharFree>).
struct CharFree {
    void operator()(xmlChar* s) const { xmlFree(s); }
};

/// The element's local name ("rect", "linearGradient").
std::string_view name(const xmlNode* n);

/// The value of the attribute `name` in no namespace (entities expanded), or nullopt when
/// the element has none.
std::optional<std::string> attribute(const xmlNode* n, std::string_view name);

/// Appends code point `c` (at most U+10FFFF) to `out` in UTF-8, the encoding libxml2 keeps
/// text in.
void append_utf8(std::string& out, char32_t c);

/// The link target of `use`, paint servers, images: SVG 2's plain href wins over xlink:href
/// (resvg's href-precedence-over-xlink). nullopt when neither is present.
std::optional<std::string> href(const xmlNode* n);

}  // namespace vellum::xml
