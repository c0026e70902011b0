#pragma once

// Matching a style sheet against a whole document at once (issue #12): every element gets the
// rules whose selectors match it, in cascade order, with the same answers as selector_matches
// (css.h) for each pair, but without trying every rule on every element. Rules are indexed by
// a key each compound needs (an id, a class, the type, an attribute's presence): an element
// tries the rules keyed by its own keys, those whose only keys are on left-hand compounds when
// an ancestor has such a key (tracked along the document-order walk), and the few without any.
// A rule is tried only when every key it needs is present where it is needed. The work left
// (candidates, key checks, compound tests, ancestor steps) is counted against a budget. Idea
// from browsers' rule hashes and ancestor filters (WebKit's SelectorFilter), reimplemented.
// Private to svg/.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "css.h"

namespace vellum::detail {

/// One element of a document flattened for matching, in document order (a parent before its
/// children).
struct CssElement {
    static constexpr std::size_t kNoParent = std::numeric_limits<std::size_t>::max();
    /// The index of the parent element, or kNoParent for the root.
    std::size_t parent = kNoParent;
    /// The local name.
    std::string_view name;
    /// No element sibling before it.
    bool first_child = false;
    /// The attributes the sheet's tests name (css_tested_attributes); others may be left out.
    std::vector<std::pair<std::string, std::string>> attributes;
};

/// The attribute names the rules' selectors test (id and class included when used).
std::vector<std::string> css_tested_attributes(const std::vector<CssRule>& rules);

/// What css_match_document found.
struct CssDocumentMatch {
    /// Per element, the indices into the rules of those that match it, by ascending
    /// specificity then sheet order (the order their declarations apply in).
    std::vector<std::vector<std::size_t>> matched;
    /// The work done (one step per candidate rule, key check, compound test, ancestor step).
    std::size_t work = 0;
    /// When the work passed the budget: the index of the rule being tried (matched is then
    /// incomplete).
    std::optional<std::size_t> over_budget_rule;
};

/// Matches `rules` against every element of `elements`; stops once `work_budget` steps are
/// spent.
CssDocumentMatch css_match_document(const std::vector<CssRule>& rules,
                                    const std::vector<CssElement>& elements,
                                    std::size_t work_budget);

/// An element of a CssElement table as css.h's Element concept, for selector_matches (the
/// rule-by-rule twin that css_match_document must agree with).
class CssElementRef {
  public:
    CssElementRef(const std::vector<CssElement>& elements, std::size_t index)
        : elements_(&elements), index_(index) {}
    std::string_view name() const { return (*elements_)[index_].name; }
    std::optional<std::string> attribute(std::string_view name) const {
        for (const auto& [n, v] : (*elements_)[index_].attributes) {
            if (n == name) return v;
        }
        return std::nullopt;
    }
    std::optional<CssElementRef> parent() const {
        const std::size_t p = (*elements_)[index_].parent;
        if (p == CssElement::kNoParent) return std::nullopt;
        return CssElementRef(*elements_, p);
    }
    bool is_first_child() const { return (*elements_)[index_].first_child; }

  private:
    const std::vector<CssElement>* elements_;
    std::size_t index_;
};

}  // namespace vellum::detail
