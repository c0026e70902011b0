#pragma once

// A small CSS style-sheet parser and selector matcher for SVG's <style> element (CSS Syntax 3
// and Selectors 3, the subset SVG documents use). Private to svg/; tests reach it through
// svg_internal.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "style.h"

namespace vellum::detail {

/// How an attribute selector compares the attribute's value.
enum class AttributeMatch {
    kExists,     ///< [a]
    kEquals,     ///< [a=v]
    kIncludes,   ///< [a~=v]: v is one of the white-space separated words.
    kDashMatch,  ///< [a|=v]: v, or v followed by "-".
    kPrefix,     ///< [a^=v]
    kSuffix,     ///< [a$=v]
    kSubstring,  ///< [a*=v]
};

/// One attribute test of a compound selector (classes and ids are attribute tests too).
struct AttributeTest {
    std::string name;
    AttributeMatch match = AttributeMatch::kExists;
    std::string value;
};

/// A compound selector: an optional type and tests that must all hold.
struct CompoundSelector {
    /// The element's local name; empty for the universal selector.
    std::string type;
    std::vector<AttributeTest> tests;
    bool first_child = false;
    /// How this compound relates to the previous one in the selector (ignored on the first).
    enum class Combinator { kDescendant, kChild } combinator = Combinator::kDescendant;
};

/// A complex selector, left to right as written ("g > rect.a" is {g}, {> rect .a}).
struct Selector {
    std::vector<CompoundSelector> compounds;
    /// CSS specificity packed as a·2^20 + b·2^10 + c (ids, classes/attributes, types).
    std::uint32_t specificity = 0;
};

/// A style rule: one selector (selector lists are split into one rule each) and its
/// declarations, with its position in the sheet for the cascade's order.
struct CssRule {
    Selector selector;
    std::vector<Declaration> declarations;
    std::size_t order = 0;
};

/// Bounds on what parse_style_sheet returns: a selector list copies its declarations into
/// each of its rules, so a small sheet could otherwise make rules × declarations copies.
struct StyleSheetLimits {
    /// Rules returned at most. Default: no limit.
    std::size_t max_rules = static_cast<std::size_t>(-1);
    /// Declarations over all returned rules at most. Default: no limit.
    std::size_t max_declarations = static_cast<std::size_t>(-1);
};

/// Parses a style sheet. Comments, @-rules (with or without a block) and rules whose selector
/// uses something unsupported (pseudo-elements, sibling combinators, pseudo-classes other than
/// :first-child) are skipped, as CSS drops what it cannot parse. `first_order` numbers the
/// rules from there, so several <style> elements keep document order. Parsing stops before a
/// rule past `limits`; `truncated` (when given) says whether it did.
std::vector<CssRule> parse_style_sheet(std::string_view text, std::size_t first_order = 0,
                                       const StyleSheetLimits& limits = {},
                                       bool* truncated = nullptr);

/// Parses one selector (no list). nullopt when unsupported or malformed.
std::optional<Selector> parse_selector(std::string_view text);

/// Whether `element` matches `selector`. `Element` is a cheap handle with:
///   std::string_view name() const;
///   std::optional<std::string> attribute(std::string_view name) const;
///   std::optional<Element> parent() const;             // The parent element, if any.
///   bool is_first_child() const;                       // No element sibling before it.
template <class Element>
bool selector_matches(const Selector& selector, const Element& element);

// ----------------------------------------------------------------------------- implementation

/// Whether `value` passes one attribute test.
bool attribute_test_passes(const AttributeTest& test, std::string_view value);

template <class Element>
bool compound_matches(const CompoundSelector& c, const Element& e) {
    if (!c.type.empty() && e.name() != c.type) return false;
    if (c.first_child && !e.is_first_child()) return false;
    for (const AttributeTest& t : c.tests) {
        const std::optional<std::string> v = e.attribute(t.name);
        if (!v || !attribute_test_passes(t, *v)) return false;
    }
    return true;
}

template <class Element>
bool selector_matches(const Selector& selector, const Element& element) {
    const std::vector<CompoundSelector>& cs = selector.compounds;
    if (cs.empty() || !compound_matches(cs.back(), element)) return false;
    // Right to left; a descendant combinator tries each ancestor in turn, greedily (enough for
    // the short selectors of SVG files, and linear in the depth for each compound).
    std::optional<Element> current = element;
    for (std::size_t i = cs.size() - 1; i > 0; --i) {
        const CompoundSelector& left = cs[i - 1];
        const bool child = cs[i].combinator == CompoundSelector::Combinator::kChild;
        std::optional<Element> p = current->parent();
        if (child) {
            if (!p || !compound_matches(left, *p)) return false;
            current = p;
            continue;
        }
        while (p && !compound_matches(left, *p)) p = p->parent();
        if (!p) return false;
        current = p;
    }
    return true;
}

}  // namespace vellum::detail
