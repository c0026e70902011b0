// Document-wide selector matching (css_match.h).

#include "css_match.h"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace vellum::detail {
namespace {

constexpr std::uint32_t kNoKey = std::numeric_limits<std::uint32_t>::max();

bool is_css_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

// The key a compound needs on its element, the most selective first: an id, a class, the
// type, an attribute's presence; empty when it needs none (`*`, `:first-child`).
std::string compound_key(const CompoundSelector& c) {
    for (const AttributeTest& t : c.tests) {
        if (t.name == "id" && t.match == AttributeMatch::kEquals) return "#" + t.value;
    }
    for (const AttributeTest& t : c.tests) {
        if (t.name == "class" && t.match == AttributeMatch::kIncludes) return "." + t.value;
    }
    if (!c.type.empty()) return "t:" + c.type;
    if (!c.tests.empty()) return "@" + c.tests.front().name;
    return {};
}

const std::string* find_attribute(const CssElement& e, std::string_view name) {
    for (const auto& [n, v] : e.attributes) {
        if (n == name) return &v;
    }
    return nullptr;
}

// compound_matches (css.h) on a table element. An attribute test reads the value (a class
// list of 10,000 words is 10,000 comparisons), so it counts a step per 8 bytes in `work`.
bool compound_passes(const CompoundSelector& c, const CssElement& e, std::size_t& work) {
    if (!c.type.empty() && e.name != c.type) return false;
    if (c.first_child && !e.first_child) return false;
    for (const AttributeTest& t : c.tests) {
        const std::string* v = find_attribute(e, t.name);
        if (v == nullptr) return false;
        work += v->size() / 8;
        if (!attribute_test_passes(t, *v)) return false;
    }
    return true;
}

class Matcher {
  public:
    Matcher(const std::vector<CssRule>& rules, const std::vector<CssElement>& elements,
            std::size_t budget)
        : rules_(rules), elements_(elements), budget_(budget) {
        info_.resize(rules.size());
        for (std::size_t r = 0; r < rules.size(); ++r) {
            const std::vector<CompoundSelector>& cs = rules[r].selector.compounds;
            if (cs.empty()) continue;
            RuleInfo& info = info_[r];
            if (const std::string k = compound_key(cs.back()); !k.empty()) {
                info.self = intern(k);
            }
            for (std::size_t i = cs.size() - 1; i-- > 0;) {  // right to left
                const std::string k = compound_key(cs[i]);
                if (k.empty()) continue;
                const std::uint32_t id = intern(k);
                if (std::find(info.ancestors.begin(), info.ancestors.end(), id) ==
                    info.ancestors.end()) {
                    info.ancestors.push_back(id);
                }
            }
            if (info.self != kNoKey) {
                by_self_[info.self].push_back(r);
            } else if (!info.ancestors.empty()) {
                by_ancestor_[info.ancestors.front()].push_back(r);
            } else {
                universal_.push_back(r);
            }
        }
        ancestor_count_.assign(keys_.size(), 0);
    }

    CssDocumentMatch run() {
        out_.matched.resize(elements_.size());
        std::vector<std::uint32_t> keys;
        std::vector<std::size_t> candidates;
        for (std::size_t i = 0; i < elements_.size() && !out_.over_budget_rule; ++i) {
            const std::size_t parent = elements_[i].parent;
            while (!stack_.empty() && stack_.back().element != parent) pop();
            element_keys(elements_[i], keys);
            candidates.clear();
            candidates.insert(candidates.end(), universal_.begin(), universal_.end());
            for (const std::uint32_t k : keys) {
                if (const auto it = by_self_.find(k); it != by_self_.end()) {
                    candidates.insert(candidates.end(), it->second.begin(), it->second.end());
                }
            }
            for (const std::uint32_t k : active_) {
                const std::vector<std::size_t>& rules = by_ancestor_.at(k);
                candidates.insert(candidates.end(), rules.begin(), rules.end());
            }
            std::vector<std::size_t>& matched = out_.matched[i];
            for (const std::size_t r : candidates) {
                if (try_rule(r, i)) matched.push_back(r);
                if (out_.work > budget_) {
                    out_.over_budget_rule = r;
                    break;
                }
            }
            std::sort(matched.begin(), matched.end(), [&](std::size_t a, std::size_t b) {
                const Selector& sa = rules_[a].selector;
                const Selector& sb = rules_[b].selector;
                if (sa.specificity != sb.specificity) return sa.specificity < sb.specificity;
                return rules_[a].order < rules_[b].order;
            });
            push(i, keys);
        }
        return std::move(out_);
    }

  private:
    struct RuleInfo {
        std::uint32_t self = kNoKey;
        std::vector<std::uint32_t> ancestors;  // keys of the compounds left of the last
    };
    struct Open {
        std::size_t element;
        std::size_t first_key;  // where its keys start in open_keys_
    };

    std::uint32_t intern(const std::string& key) {
        return keys_.emplace(key, static_cast<std::uint32_t>(keys_.size())).first->second;
    }
    void add_key(const std::string& key, std::vector<std::uint32_t>& out) const {
        if (const auto it = keys_.find(key); it != keys_.end()) out.push_back(it->second);
    }

    // The keys element `e` has, of those some rule needs, each once.
    void element_keys(const CssElement& e, std::vector<std::uint32_t>& out) const {
        out.clear();
        add_key("t:" + std::string(e.name), out);
        for (const auto& [name, value] : e.attributes) {
            add_key("@" + name, out);
            if (name == "id") add_key("#" + value, out);
            if (name != "class") continue;
            std::size_t b = 0;
            while (b < value.size()) {
                while (b < value.size() && is_css_space(value[b])) ++b;
                std::size_t e2 = b;
                while (e2 < value.size() && !is_css_space(value[e2])) ++e2;
                if (e2 > b) add_key("." + value.substr(b, e2 - b), out);
                b = e2;
            }
        }
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
    }

    void push(std::size_t element, const std::vector<std::uint32_t>& keys) {
        stack_.push_back(Open{element, open_keys_.size()});
        for (const std::uint32_t k : keys) {
            open_keys_.push_back(k);
            if (ancestor_count_[k]++ == 0 && by_ancestor_.count(k) != 0) active_.push_back(k);
        }
    }
    void pop() {
        const Open open = stack_.back();
        stack_.pop_back();
        while (open_keys_.size() > open.first_key) {
            const std::uint32_t k = open_keys_.back();
            open_keys_.pop_back();
            // Keys activate when first met on the way down and deactivate when that element
            // closes, so active_ is a stack in the same order.
            if (--ancestor_count_[k] == 0 && !active_.empty() && active_.back() == k) {
                active_.pop_back();
            }
        }
    }

    // Whether rule r matches element i: its ancestor keys first, then selector_matches'
    // greedy right-to-left walk (css.h), step for step.
    bool try_rule(std::size_t r, std::size_t i) {
        ++out_.work;
        const RuleInfo& info = info_[r];
        for (const std::uint32_t k : info.ancestors) {
            ++out_.work;
            if (ancestor_count_[k] == 0) return false;
        }
        const std::vector<CompoundSelector>& cs = rules_[r].selector.compounds;
        if (cs.empty()) return false;
        ++out_.work;
        if (!compound_passes(cs.back(), elements_[i], out_.work)) return false;
        std::size_t current = i;
        for (std::size_t c = cs.size() - 1; c > 0; --c) {
            const CompoundSelector& left = cs[c - 1];
            std::size_t p = elements_[current].parent;
            if (cs[c].combinator == CompoundSelector::Combinator::kChild) {
                ++out_.work;
                if (p == CssElement::kNoParent || !compound_passes(left, elements_[p], out_.work)) {
                    return false;
                }
                current = p;
                continue;
            }
            while (p != CssElement::kNoParent) {
                ++out_.work;
                if (compound_passes(left, elements_[p], out_.work)) break;
                p = elements_[p].parent;
            }
            if (p == CssElement::kNoParent) return false;
            current = p;
        }
        return true;
    }

    const std::vector<CssRule>& rules_;
    const std::vector<CssElement>& elements_;
    std::size_t budget_;
    std::vector<RuleInfo> info_;
    std::unordered_map<std::string, std::uint32_t> keys_;
    std::unordered_map<std::uint32_t, std::vector<std::size_t>> by_self_;
    std::unordered_map<std::uint32_t, std::vector<std::size_t>> by_ancestor_;
    std::vector<std::size_t> universal_;
    // Along the walk: the open elements (the current one's ancestors), their keys, how many
    // open elements have each key, and the keys with ancestor-indexed rules that some have.
    std::vector<Open> stack_;
    std::vector<std::uint32_t> open_keys_;
    std::vector<std::uint32_t> ancestor_count_;
    std::vector<std::uint32_t> active_;
    CssDocumentMatch out_;
};

}  // namespace

std::vector<std::string> css_tested_attributes(const std::vector<CssRule>& rules) {
    std::unordered_set<std::string> seen;
    std::vector<std::string> out;
    for (const CssRule& r : rules) {
        for (const CompoundSelector& c : r.selector.compounds) {
            for (const AttributeTest& t : c.tests) {
                if (seen.insert(t.name).second) out.push_back(t.name);
            }
        }
    }
    return out;
}

CssDocumentMatch css_match_document(const std::vector<CssRule>& rules,
                                    const std::vector<CssElement>& elements,
                                    std::size_t work_budget) {
    return Matcher(rules, elements, work_budget).run();
}

}  // namespace vellum::detail
