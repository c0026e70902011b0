// Document-wide selector matching (css_match.h, issue #12): the indexed matcher gives every
// element exactly the rules selector_matches gives it, rule by rule, in cascade order, over
// seeded random documents and sheets; and its work stays near the matches on a sheet that
// used to cost rules × elements × depth.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

#include "css.h"
#include "css_match.h"

namespace vellum::detail {
namespace {

// A random tree in document order: each element's parent is an earlier element still open.
struct RandomDocument {
    std::vector<CssElement> elements;
    std::vector<std::string> names;  // owns what CssElement::name views
};

const char* const kNames[] = {"svg", "g", "rect", "path", "circle", "text", "use"};
const char* const kWords[] = {"a", "b", "c", "d", "e"};

RandomDocument random_document(std::mt19937& rng, std::size_t count) {
    RandomDocument d;
    d.names.reserve(count);
    std::vector<std::size_t> open;  // the path from the root to the last element
    std::vector<std::size_t> last_child(count, CssElement::kNoParent);
    for (std::size_t i = 0; i < count; ++i) {
        CssElement e;
        if (i > 0) {
            // Close a random number of open elements (never the root), then nest here.
            std::size_t close = std::uniform_int_distribution<std::size_t>(0, open.size() - 1)(rng);
            while (close-- > 0 && open.size() > 1) open.pop_back();
            e.parent = open.back();
        }
        d.names.emplace_back(kNames[rng() % std::size(kNames)]);
        e.name = d.names.back();
        const std::size_t p = e.parent == CssElement::kNoParent ? count : e.parent;
        e.first_child = p == count || last_child[p] == CssElement::kNoParent;
        if (p != count) last_child[p] = i;
        if (rng() % 3 == 0) e.attributes.emplace_back("id", kWords[rng() % std::size(kWords)]);
        if (rng() % 2 == 0) {
            std::string cls;
            for (int k = static_cast<int>(rng() % 3); k >= 0; --k) {
                cls += std::string(kWords[rng() % std::size(kWords)]) + (rng() % 2 ? " " : "\t");
            }
            e.attributes.emplace_back("class", cls);
        }
        if (rng() % 4 == 0) e.attributes.emplace_back("fill", rng() % 2 ? "red" : "red-ish");
        d.elements.push_back(std::move(e));
        open.push_back(i);
    }
    return d;
}

// A random compound from the forms the parser accepts.
std::string random_compound(std::mt19937& rng) {
    std::string c;
    switch (rng() % 4) {
        case 0:
            c = "*";
            break;
        case 1:
            c = kNames[rng() % std::size(kNames)];
            break;
        default:
            break;
    }
    for (int k = static_cast<int>(rng() % 3); k > 0; --k) {
        switch (rng() % 6) {
            case 0:
                c += std::string("#") + kWords[rng() % std::size(kWords)];
                break;
            case 1:
                c += std::string(".") + kWords[rng() % std::size(kWords)];
                break;
            case 2:
                c += "[fill]";
                break;
            case 3:
                c += "[fill|=red]";
                break;
            case 4:
                c += std::string("[id=") + kWords[rng() % std::size(kWords)] + "]";
                break;
            default:
                c += ":first-child";
                break;
        }
    }
    return c.empty() ? "*" : c;
}

std::string random_sheet(std::mt19937& rng, std::size_t rules) {
    std::string sheet;
    for (std::size_t r = 0; r < rules; ++r) {
        std::string selector = random_compound(rng);
        for (int k = static_cast<int>(rng() % 4); k > 0; --k) {
            selector = random_compound(rng) + (rng() % 3 == 0 ? " > " : " ") + selector;
        }
        sheet += selector + " { fill: red }\n";
    }
    return sheet;
}

// The twin: every rule tried on every element with selector_matches, then css.h's cascade
// order (specificity, then sheet order).
std::vector<std::vector<std::size_t>> brute_force(const std::vector<CssRule>& rules,
                                                  const std::vector<CssElement>& elements) {
    std::vector<std::vector<std::size_t>> out(elements.size());
    for (std::size_t i = 0; i < elements.size(); ++i) {
        for (std::size_t r = 0; r < rules.size(); ++r) {
            if (selector_matches(rules[r].selector, CssElementRef(elements, i))) {
                out[i].push_back(r);
            }
        }
        std::stable_sort(out[i].begin(), out[i].end(), [&](std::size_t a, std::size_t b) {
            return rules[a].selector.specificity < rules[b].selector.specificity;
        });
    }
    return out;
}

TEST(SvgCssMatch, IndexedMatchingEqualsRuleByRuleMatching) {
    std::mt19937 rng(12);
    std::size_t total_matches = 0;
    for (int round = 0; round < 200; ++round) {
        const RandomDocument d = random_document(rng, 1 + rng() % 60);
        const std::vector<CssRule> rules = parse_style_sheet(random_sheet(rng, 1 + rng() % 30));
        const CssDocumentMatch m = css_match_document(rules, d.elements, 1u << 30);
        ASSERT_FALSE(m.over_budget_rule);
        const std::vector<std::vector<std::size_t>> expected = brute_force(rules, d.elements);
        ASSERT_EQ(m.matched, expected) << "round " << round;
        for (const auto& v : expected) total_matches += v.size();
    }
    // The documents and sheets are varied enough that matching is neither all nor nothing.
    EXPECT_GT(total_matches, 2000u);
}

TEST(SvgCssMatch, TestedAttributesCoverEverySelector) {
    const std::vector<CssRule> rules = parse_style_sheet("#a .b [fill] { fill: red } [x|=y] {}");
    std::vector<std::string> names = css_tested_attributes(rules);
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"class", "fill", "id", "x"}));
}

// issue #12's attack: 10^4 rules `[id=xN] *` over 250-deep groups. Rule by rule that is
// rules × elements × depth; indexed, no element has an ancestor with such an id, so no rule
// is even tried.
TEST(SvgCssMatch, AncestorKeysSkipRulesThatCannotMatch) {
    std::string sheet;
    for (int i = 0; i < 10'000; ++i) sheet += "[id=x" + std::to_string(i) + "] * { fill: red }\n";
    sheet += "[id=x7] rect { fill: blue }\n";
    const std::vector<CssRule> rules = parse_style_sheet(sheet);
    std::vector<CssElement> elements(1000);
    for (std::size_t i = 1; i < elements.size(); ++i) {
        elements[i].parent = i - 1;
        elements[i].name = i + 1 == elements.size() ? "rect" : "g";
    }
    elements[0].name = "svg";
    elements[500].attributes.emplace_back("id", "x7");
    const CssDocumentMatch m = css_match_document(rules, elements, 1u << 30);
    // Elements below #x7 match its two rules; the work is about those matches (each walks to
    // #x7 at most 500 levels up), not 10^4 × 1000 × 1000.
    EXPECT_EQ(m.matched[499].size(), 0u);
    EXPECT_EQ(m.matched[501], (std::vector<std::size_t>{7}));
    EXPECT_EQ(m.matched[999], (std::vector<std::size_t>{7, 10'000}));
    EXPECT_LT(m.work, 1'000'000u);
}

TEST(SvgCssMatch, StopsAtTheBudgetNamingTheRule) {
    const std::vector<CssRule> rules = parse_style_sheet("* * * { fill: red } * { fill: blue }");
    std::vector<CssElement> elements(100);
    for (std::size_t i = 1; i < elements.size(); ++i) elements[i].parent = i - 1;
    const CssDocumentMatch m = css_match_document(rules, elements, 50);
    ASSERT_TRUE(m.over_budget_rule);
    EXPECT_LT(*m.over_budget_rule, rules.size());
    EXPECT_GT(m.work, 50u);
}

}  // namespace
}  // namespace vellum::detail
