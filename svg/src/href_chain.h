#pragma once

// Paint-server href inheritance chains (SVG 1.1 §13.2.2, §13.3), resolved once per element
// whatever the number of uses (issue #12: a 50,000-long chain painted 5,000 times walked the
// chain each time). A server's chain is the server, then what its href names while that is of
// its family (gradients inherit from gradients of either kind, patterns from patterns,
// hatches from hatches), stopping before an element already in it. Each question the paint
// code asks ("the first element of the chain with a valid gradientUnits") is answered for
// every element its walk passes and kept, so the walks of all uses together cost one pass
// per question. Chains longer than kMaxHrefChain make the document an error (check).
// Private to svg/.

#include <libxml/tree.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace vellum::detail {

class PaintServerHost;

/// The longest href chain accepted. Inkscape writes chains of two (a gradient positioning a
/// swatch of stops); resvg's tests go to three.
constexpr std::size_t kMaxHrefChain = 256;

/// The href chains of one document's paint servers, memoised.
class HrefChains {
  public:
    explicit HrefChains(PaintServerHost& host) : host_(host) {}

    /// The element `n` inherits from (the next in its chain when nothing before repeats), or
    /// null: its href's target when that is of n's family.
    const xmlNode* next(const xmlNode* n);

    /// Measures the chain of every paint server under `root` (linear in their number): the
    /// first, in document order, whose chain is longer than kMaxHrefChain, or null.
    const xmlNode* check(const xmlNode* root);

    /// The first element of `start`'s chain for which `test` holds, or null. `key` names the
    /// test: calls with equal keys must pass equal tests.
    const xmlNode* first(const xmlNode* start, const std::string& key,
                         const std::function<bool(const xmlNode*)>& test);
    /// The first element of the chain with attribute `name` (and, when `kind` is not empty,
    /// that is a `kind` element).
    const xmlNode* with_attribute(const xmlNode* start, std::string_view name,
                                  std::string_view kind = {});
    /// The first element of the chain whose attribute `name`, trimmed, is one of `values`
    /// (an invalid value is looked past).
    const xmlNode* with_value(const xmlNode* start, std::string_view name,
                              std::initializer_list<std::string_view> values);
    /// The first element of the chain with a child element named `child` (any, when empty).
    const xmlNode* with_child(const xmlNode* start, std::string_view child);

    /// Warns (once per element) that the href closing a cycle in start's chain is ignored.
    void warn_cycle(const xmlNode* start);

    /// start's whole chain, as the memo-free walk gives it (for tests; at most
    /// kMaxHrefChain + 1 long).
    std::vector<const xmlNode*> chain(const xmlNode* start);

    /// How many elements the walks of first() have visited so far (each (element, question)
    /// pair at most once).
    std::size_t walked() const { return first_.size(); }

  private:
    struct Info {
        std::size_t length = 0;
        const xmlNode* closer = nullptr;  // the element whose href repeats one before it
    };
    const Info& info(const xmlNode* start);

    PaintServerHost& host_;
    std::unordered_map<const xmlNode*, const xmlNode*> next_;
    std::unordered_map<const xmlNode*, Info> info_;
    std::unordered_map<std::string, std::uint32_t> keys_;
    struct PairHash {
        std::size_t operator()(const std::pair<const xmlNode*, std::uint32_t>& p) const {
            return std::hash<const void*>()(p.first) ^
                   (std::size_t{p.second} * 0x9E3779B97F4A7C15u);
        }
    };
    std::unordered_map<std::pair<const xmlNode*, std::uint32_t>, const xmlNode*, PairHash> first_;
    std::unordered_set<const xmlNode*> warned_;
};

}  // namespace vellum::detail
