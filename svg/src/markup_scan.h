#pragma once

// A linear pre-scan of an XML document's markup, run before libxml2 sees the text (issue #12).
// libxml2 2.9 spends quadratic time on some inputs that are small in bytes: its duplicate
// attribute check compares each attribute of a start tag with all before it (and each DTD
// default with all present), appending an attribute walks the element's attribute list, and
// each namespace declaration is checked against those of its element. The scan counts what
// each start tag will carry and refuses a document past MarkupLimits before any of that work.
//
// It reads the markup as the XML grammar does (comments, CDATA sections, processing
// instructions, the DOCTYPE and its internal subset, quoted values holding '<', '>' or '/>',
// entity values with character references), and it is strict where libxml2 is: at the first
// byte that is not well-formed markup it stops, and parse_bytes tells the caller to hand
// libxml2 the text only up to there, so libxml2 reports that error itself and reads nothing
// the scan has not counted. Text in encodings whose bytes below 0x80 are not ASCII (UTF-7,
// ISO-2022, EBCDIC, UTF-32) is refused; UTF-16 is scanned through a UTF-8 copy. Private to
// svg/.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vellum::detail {

/// The bounds scan_markup enforces. The defaults are far above real documents (see each).
struct MarkupLimits {
    /// Attributes on one element, namespace declarations and DTD defaults included. Inkscape
    /// and Illustrator write at most about 30; libxml2's checks cost this squared (1,000²
    /// is a millisecond). Default: 1000.
    std::size_t max_attributes_per_element = 1000;
    /// Namespace declarations in scope at one element (each prefixed name is looked up
    /// through them all). Editors declare about 10 on the root. Default: 512.
    std::size_t max_namespaces_in_scope = 512;
    /// Start tags in the document text (each is a libxml2 node of ~120 bytes). Default:
    /// 1,000,000, the reader's element limit.
    std::size_t max_elements = 1'000'000;
    /// Attributes over all start tags, DTD defaults included (each ~240 bytes in libxml2's
    /// tree, so the default bounds it to about 500 MB). A 64 MiB map of 500,000 paths with
    /// four attributes each stays under it. Default: 2,000,000.
    std::size_t max_attributes = 2'000'000;
    /// References to declared entities in character data, each counted with the references
    /// its replacement text makes in turn. libxml2 2.9 appends an entity's text to the text
    /// before it by copying the whole text node, so a run of references is quadratic (400,000
    /// take 1.5 s); real documents use a handful. Default: 100,000.
    std::size_t max_text_references = 100'000;
};

/// A start tag of the document text: the offsets of its '<' and just past its '>'.
struct StartTag {
    std::size_t begin = 0;
    std::size_t end = 0;
    /// The qualified name as written ("rect", "svg:rect"), a view into the scanned text.
    std::string_view name;
};

/// What scan_markup found.
struct MarkupScan {
    /// The start tags of the document text in document order (none from entity values). Empty
    /// for UTF-16 documents, whose offsets would be those of the UTF-8 copy.
    std::vector<StartTag> tags;
    /// How many bytes of the text libxml2 may parse: all of them, or up to just past the
    /// first byte that is not well-formed markup (libxml2 then reports the error there).
    std::size_t parse_bytes = 0;
    /// A limit the document breaks: the offset in the text it is reported at and the message
    /// (ending in "(limit)"); nullopt when none.
    struct Refusal {
        std::size_t offset = 0;
        std::string message;
    };
    std::optional<Refusal> refusal;
};

/// Scans `text` in one pass (time and memory linear in its size).
MarkupScan scan_markup(std::string_view text, const MarkupLimits& limits = {});

/// The offset, within `tag` (a start tag's text as StartTag gives it), of the attribute whose
/// qualified name is `name` or, failing that, whose local name is; nullopt when it has none.
std::optional<std::size_t> attribute_offset(std::string_view tag, std::string_view name);

}  // namespace vellum::detail
