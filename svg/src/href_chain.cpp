// Memoised paint-server href chains (href_chain.h).
//
// Why one walk's answer holds for every element it passed: let the walk from s0 visit
// s0 … sm. If it stops at sm because the test holds there, each si's own chain begins
// si … sm with no repeat, so sm is its answer too. If it stops at the chain's end or at a
// repeat, the test failed on every element it visited, and si's chain holds only elements
// of that walk (a cycle's tail included), so none is the answer for each. If it stops at an
// element already answered, that answer lies in the chain of each si, since the chain from
// the answered element cannot come back to an unanswered si (the walk that answered it
// would have answered si too).

#include "href_chain.h"

#include <algorithm>

#include "paint_server.h"
#include "style.h"
#include "xml.h"

namespace vellum::detail {
namespace {

bool is_gradient(const xmlNode* n) {
    return n != nullptr && n->type == XML_ELEMENT_NODE &&
           (xml::name(n) == "linearGradient" || xml::name(n) == "radialGradient");
}

template <typename F>
void for_each_element(const xmlNode* n, F&& f) {
    for (; n != nullptr; n = n->next) {
        if (n->type != XML_ELEMENT_NODE) continue;
        f(n);
        for_each_element(n->children, f);
    }
}

}  // namespace

const xmlNode* HrefChains::next(const xmlNode* n) {
    if (const auto it = next_.find(n); it != next_.end()) return it->second;
    const xmlNode* target = nullptr;
    if (const std::optional<std::string> h = xml::href(n)) {
        const std::string_view ref = trim(*h);
        if (ref.size() >= 2 && ref.front() == '#') target = host_.element_by_id(ref.substr(1));
    }
    // Gradients inherit from gradients of either kind, patterns from patterns (hatches from
    // hatches); anything else ends the chain (resvg's xlink-href-not-to-gradient,
    // stops-via-xlink-href-from-rect).
    if (target != nullptr &&
        (is_gradient(n) ? !is_gradient(target) : xml::name(target) != xml::name(n))) {
        target = nullptr;
    }
    next_.emplace(n, target);
    return target;
}

const HrefChains::Info& HrefChains::info(const xmlNode* start) {
    if (const auto it = info_.find(start); it != info_.end()) return it->second;
    std::vector<const xmlNode*> walk;
    std::unordered_map<const xmlNode*, std::size_t> at;
    Info tail;  // the chain after the walk: none, or an element measured before
    std::size_t cycle = walk.max_size();
    for (const xmlNode* cur = start;;) {
        at.emplace(cur, walk.size());
        walk.push_back(cur);
        const xmlNode* n = next(cur);
        if (n == nullptr) break;
        if (const auto known = info_.find(n); known != info_.end()) {
            tail = known->second;
            break;
        }
        if (const auto seen = at.find(n); seen != at.end()) {
            cycle = seen->second;
            break;
        }
        cur = n;
    }
    const std::size_t m = walk.size();
    if (cycle == walk.max_size()) {
        for (std::size_t i = 0; i < m; ++i) info_[walk[i]] = Info{m - i + tail.length, tail.closer};
    } else {
        // walk[cycle … m-1] is a cycle: each member's chain is the cycle from it, closed by
        // its predecessor's href; the elements before it lead into the cycle.
        for (std::size_t i = cycle; i < m; ++i) {
            info_[walk[i]] = Info{m - cycle, walk[i == cycle ? m - 1 : i - 1]};
        }
        for (std::size_t i = 0; i < cycle; ++i) info_[walk[i]] = Info{m - i, walk[m - 1]};
    }
    return info_.at(start);
}

const xmlNode* HrefChains::check(const xmlNode* root) {
    const xmlNode* found = nullptr;
    for_each_element(root, [&](const xmlNode* n) {
        if (found == nullptr && PaintServers::is_paint_server(n) &&
            info(n).length > kMaxHrefChain) {
            found = n;
        }
    });
    return found;
}

const xmlNode* HrefChains::first(const xmlNode* start, const std::string& key,
                                 const std::function<bool(const xmlNode*)>& test) {
    const std::uint32_t id =
        keys_.emplace(key, static_cast<std::uint32_t>(keys_.size())).first->second;
    std::vector<const xmlNode*> walk;
    std::unordered_set<const xmlNode*> seen;
    const xmlNode* answer = nullptr;
    // check() refused longer chains; the bound also holds for callers that skipped it.
    for (const xmlNode* cur = start; cur != nullptr && walk.size() <= kMaxHrefChain;) {
        if (const auto it = first_.find({cur, id}); it != first_.end()) {
            answer = it->second;
            break;
        }
        walk.push_back(cur);
        seen.insert(cur);
        if (test(cur)) {
            answer = cur;
            break;
        }
        cur = next(cur);
        if (cur != nullptr && seen.count(cur) != 0) break;  // the chain stops before a repeat
    }
    for (const xmlNode* n : walk) first_.emplace(std::make_pair(n, id), answer);
    return answer;
}

const xmlNode* HrefChains::with_attribute(const xmlNode* start, std::string_view name,
                                          std::string_view kind) {
    return first(start, "a:" + std::string(name) + ":" + std::string(kind), [&](const xmlNode* n) {
        return (kind.empty() || xml::name(n) == kind) && xml::attribute(n, name).has_value();
    });
}

const xmlNode* HrefChains::with_value(const xmlNode* start, std::string_view name,
                                      std::initializer_list<std::string_view> values) {
    std::string key = "v:" + std::string(name);
    for (const std::string_view v : values) key += ":" + std::string(v);
    return first(start, key, [&](const xmlNode* n) {
        const std::optional<std::string> v = xml::attribute(n, name);
        return v && std::find(values.begin(), values.end(), trim(*v)) != values.end();
    });
}

const xmlNode* HrefChains::with_child(const xmlNode* start, std::string_view child) {
    return first(start, "c:" + std::string(child), [&](const xmlNode* n) {
        for (const xmlNode* c = n->children; c != nullptr; c = c->next) {
            if (c->type == XML_ELEMENT_NODE && (child.empty() || xml::name(c) == child)) {
                return true;
            }
        }
        return false;
    });
}

void HrefChains::warn_cycle(const xmlNode* start) {
    const xmlNode* closer = info(start).closer;
    if (closer == nullptr || !warned_.insert(closer).second) return;
    const std::optional<std::string> h = xml::href(closer);
    host_.warn(closer, "href",
               "recursive href '" + std::string(trim(h.value_or(""))) + "' ignored");
}

std::vector<const xmlNode*> HrefChains::chain(const xmlNode* start) {
    std::vector<const xmlNode*> out{start};
    for (const xmlNode* n = next(start); n != nullptr && out.size() <= kMaxHrefChain; n = next(n)) {
        if (std::find(out.begin(), out.end(), n) != out.end()) break;
        out.push_back(n);
    }
    return out;
}

}  // namespace vellum::detail
