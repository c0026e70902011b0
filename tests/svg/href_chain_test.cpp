// Memoised href chains (href_chain.h, issue #12): every answer equals a fresh walk of the
// chain as paint_server.cpp made it before (the twin below), over seeded random documents of
// gradients, patterns and hatches whose hrefs form chains, cycles, kind changes and dangling
// references, asked in random order; chains past kMaxHrefChain are found; a 50,000-long chain
// asked 5,000 times costs one walk.

#include <gtest/gtest.h>
#include <libxml/parser.h>

#include <algorithm>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "href_chain.h"
#include "paint_server.h"
#include "style.h"
#include "xml.h"

namespace vellum::detail {
namespace {

struct DocFree {
    void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
using Doc = std::unique_ptr<xmlDoc, DocFree>;

Doc read(const std::string& text) {
    return Doc(xmlReadMemory(text.data(), static_cast<int>(text.size()), "t.svg", nullptr,
                             XML_PARSE_NONET));
}

// What the chains need from a document: ids, and a place for warnings.
class Host final : public PaintServerHost {
  public:
    explicit Host(xmlDoc* doc) { index(xmlDocGetRootElement(doc)); }
    const xmlNode* element_by_id(std::string_view id) override {
        const auto it = ids_.find(std::string(id));
        return it == ids_.end() ? nullptr : it->second;
    }
    std::optional<std::string> property(const xmlNode*, std::string_view) override { return {}; }
    Color current_color(const xmlNode*) override { return Color::black(); }
    std::optional<Transform> transform_attr(const xmlNode*, std::string_view) override {
        return {};
    }
    LengthContext length_context() override { return {}; }
    std::optional<Transform> view_box(const xmlNode*, const xmlNode*, double, double) override {
        return {};
    }
    void build_pattern_children(const xmlNode*, std::vector<Node>&) override {}
    SourcePos source_of(const xmlNode*) override { return {}; }
    void warn(const xmlNode* n, std::string_view, std::string message) override {
        warnings.emplace_back(n, std::move(message));
    }
    std::vector<std::pair<const xmlNode*, std::string>> warnings;
    std::vector<const xmlNode*> servers;

  private:
    void index(const xmlNode* n) {
        for (; n != nullptr; n = n->next) {
            if (n->type != XML_ELEMENT_NODE) continue;
            if (std::optional<std::string> id = xml::attribute(n, "id")) ids_.emplace(*id, n);
            if (PaintServers::is_paint_server(n)) servers.push_back(n);
            index(n->children);
        }
    }
    std::map<std::string, const xmlNode*> ids_;
};

bool is_gradient(const xmlNode* n) {
    return xml::name(n) == "linearGradient" || xml::name(n) == "radialGradient";
}

// The twin: paint_server.cpp's href_chain before issue #12, walked afresh for every question.
std::vector<const xmlNode*> old_chain(Host& host, const xmlNode* start) {
    std::vector<const xmlNode*> chain{start};
    const bool patterns = !is_gradient(start);
    for (const xmlNode* cur = start;;) {
        const std::optional<std::string> h = xml::href(cur);
        if (!h) break;
        const std::string_view ref = trim(*h);
        if (ref.size() < 2 || ref.front() != '#') break;
        const xmlNode* next = host.element_by_id(ref.substr(1));
        if (next == nullptr) break;
        if (std::find(chain.begin(), chain.end(), next) != chain.end()) break;
        if (patterns ? xml::name(next) != xml::name(start) : !is_gradient(next)) break;
        chain.push_back(next);
        cur = next;
    }
    return chain;
}

const char* const kKinds[] = {"linearGradient", "radialGradient", "pattern", "hatch", "rect"};

std::string random_document(std::mt19937& rng, int count) {
    std::string out =
        "<svg xmlns='http://www.w3.org/2000/svg' "
        "xmlns:xlink='http://www.w3.org/1999/xlink'>";
    for (int i = 0; i < count; ++i) {
        const char* kind = kKinds[rng() % std::size(kKinds)];
        out += std::string("<") + kind + " id='s" + std::to_string(i) + "'";
        switch (rng() % 6) {  // an href: to another element, itself, nothing, or no one
            case 0:
                break;
            case 1:
                out += " href=' #s" + std::to_string(i) + "'";
                break;
            case 2:
                out += " xlink:href='#nobody'";
                break;
            default:
                out +=
                    " xlink:href='#s" + std::to_string(rng() % static_cast<unsigned>(count)) + "'";
                break;
        }
        if (rng() % 3 == 0) out += " x1='1'";
        if (rng() % 3 == 0)
            out += rng() % 2 ? " gradientUnits='userSpaceOnUse'" : " gradientUnits='bad'";
        if (rng() % 4 == 0) out += " spreadMethod=' reflect '";
        out += ">";
        if (rng() % 3 == 0) out += "<stop offset='0'/>";
        if (rng() % 4 == 0) out += "<hatchpath/>";
        out += std::string("</") + kind + ">";
    }
    return out + "</svg>";
}

TEST(SvgHrefChains, MemoisedAnswersEqualFreshWalks) {
    std::mt19937 rng(12);
    std::size_t non_trivial = 0;
    for (int round = 0; round < 100; ++round) {
        const Doc doc = read(random_document(rng, 2 + static_cast<int>(rng() % 40)));
        ASSERT_TRUE(doc);
        Host host(doc.get());
        HrefChains chains(host);
        std::vector<const xmlNode*> order = host.servers;
        for (int pass = 0; pass < 3; ++pass) {
            std::shuffle(order.begin(), order.end(), rng);
            for (const xmlNode* s : order) {
                const std::vector<const xmlNode*> chain = old_chain(host, s);
                ASSERT_EQ(chains.chain(s), chain);
                non_trivial += chain.size() > 2;
                const auto first = [&](auto test) -> const xmlNode* {
                    for (const xmlNode* n : chain) {
                        if (test(n)) return n;
                    }
                    return nullptr;
                };
                EXPECT_EQ(chains.with_attribute(s, "x1"), first([](const xmlNode* n) {
                              return xml::attribute(n, "x1").has_value();
                          }));
                EXPECT_EQ(chains.with_attribute(s, "x1", "linearGradient"),
                          first([](const xmlNode* n) {
                              return xml::name(n) == "linearGradient" && xml::attribute(n, "x1");
                          }));
                EXPECT_EQ(
                    chains.with_value(s, "gradientUnits", {"userSpaceOnUse", "objectBoundingBox"}),
                    first([](const xmlNode* n) {
                        return xml::attribute(n, "gradientUnits").value_or("") == "userSpaceOnUse";
                    }));
                EXPECT_EQ(chains.with_value(s, "spreadMethod", {"reflect"}),
                          first([](const xmlNode* n) {
                              return xml::attribute(n, "spreadMethod").has_value();
                          }));
                const auto has_child = [](const xmlNode* n, std::string_view name) {
                    for (const xmlNode* c = n->children; c != nullptr; c = c->next) {
                        if (c->type == XML_ELEMENT_NODE && (name.empty() || xml::name(c) == name))
                            return true;
                    }
                    return false;
                };
                EXPECT_EQ(chains.with_child(s, "stop"),
                          first([&](const xmlNode* n) { return has_child(n, "stop"); }));
                EXPECT_EQ(chains.with_child(s, ""),
                          first([&](const xmlNode* n) { return has_child(n, ""); }));
            }
        }
    }
    EXPECT_GT(non_trivial, 50u);  // chains of three and more were asked about
}

TEST(SvgHrefChains, CyclesWarnOnceAtTheClosingHref) {
    const Doc doc = read(
        "<svg xmlns='http://www.w3.org/2000/svg'><linearGradient id='a' href='#b'/>"
        "<linearGradient id='b' href='#c'/><linearGradient id='c' href='#b'/></svg>");
    Host host(doc.get());
    HrefChains chains(host);
    EXPECT_EQ(chains.check(xmlDocGetRootElement(doc.get())), nullptr);
    for (int i = 0; i < 3; ++i) chains.warn_cycle(host.servers[0]);  // a → b → c → (b)
    chains.warn_cycle(host.servers[1]);                              // b → c → (b)
    ASSERT_EQ(host.warnings.size(), 1u);
    EXPECT_EQ(host.warnings[0].first, host.servers[2]);
    EXPECT_EQ(host.warnings[0].second, "recursive href '#b' ignored");
    chains.warn_cycle(host.servers[2]);  // c → b → (c): closed by b's href
    ASSERT_EQ(host.warnings.size(), 2u);
    EXPECT_EQ(host.warnings[1].first, host.servers[1]);
}

std::string long_chain(int length) {
    std::string out = "<svg xmlns='http://www.w3.org/2000/svg'>";
    for (int i = 0; i + 1 < length; ++i) {
        out += "<linearGradient id='g" + std::to_string(i) + "' href='#g" + std::to_string(i + 1) +
               "'/>";
    }
    return out + "<linearGradient id='g" + std::to_string(length - 1) +
           "'><stop/></linearGradient></svg>";
}

TEST(SvgHrefChains, ChainsPastTheLimitAreFound) {
    const Doc ok = read(long_chain(static_cast<int>(kMaxHrefChain)));
    Host ok_host(ok.get());
    EXPECT_EQ(HrefChains(ok_host).check(xmlDocGetRootElement(ok.get())), nullptr);
    const Doc past = read(long_chain(static_cast<int>(kMaxHrefChain) + 1));
    Host past_host(past.get());
    EXPECT_EQ(HrefChains(past_host).check(xmlDocGetRootElement(past.get())), past_host.servers[0]);
}

TEST(SvgHrefChains, AChainIsWalkedOnceForAllUses) {
    const Doc doc = read(long_chain(static_cast<int>(kMaxHrefChain)));
    Host host(doc.get());
    HrefChains chains(host);
    for (int use = 0; use < 5'000; ++use) {
        const xmlNode* s = host.servers[static_cast<std::size_t>(use) % host.servers.size()];
        ASSERT_EQ(chains.with_child(s, "stop"), host.servers.back());
        ASSERT_EQ(chains.with_attribute(s, "x1"), nullptr);
    }
    // Fresh walks would visit 5,000 × ~128 elements per question; memoised, each element
    // is visited once per question.
    EXPECT_EQ(chains.walked(), 2 * kMaxHrefChain);
}

}  // namespace
}  // namespace vellum::detail
