#pragma once

// Document mutations for the robustness tests (issue #6): the edits a careless tool or a
// hostile author makes to an SVG file — bytes flipped, elements duplicated and nested inside
// themselves, attribute values swapped, numbers replaced by extremes, the file cut short.
// Deterministic for a given seed, so a failure names the seed that reproduces it.

#include <cstddef>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace vellum::testing {

/// The start offsets of opening tags ("<name", not "</", "<!" or "<?").
inline std::vector<std::size_t> tag_starts(const std::string& doc) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i + 1 < doc.size(); ++i) {
        if (doc[i] == '<' && doc[i + 1] != '/' && doc[i + 1] != '!' && doc[i + 1] != '?') {
            out.push_back(i);
        }
    }
    return out;
}

/// [begin, end) of the element whose opening tag starts at `start`: up to its "/>" or to the
/// matching close tag of the same name (nesting of the same name counted). Falls back to the
/// opening tag alone when the document is too broken to tell.
inline std::pair<std::size_t, std::size_t> element_span(const std::string& doc, std::size_t start) {
    std::size_t name_end = start + 1;
    while (name_end < doc.size() && doc[name_end] != ' ' && doc[name_end] != '>' &&
           doc[name_end] != '/' && doc[name_end] != '\n' && doc[name_end] != '\t') {
        ++name_end;
    }
    const std::string name = doc.substr(start + 1, name_end - start - 1);
    const std::size_t open_end = doc.find('>', start);
    if (open_end == std::string::npos) return {start, doc.size()};
    if (open_end > 0 && doc[open_end - 1] == '/') return {start, open_end + 1};
    int depth = 1;
    std::size_t i = open_end + 1;
    while (i < doc.size() && !name.empty()) {
        const std::size_t lt = doc.find('<', i);
        if (lt == std::string::npos) break;
        if (doc.compare(lt, name.size() + 2, "</" + name) == 0) {
            if (--depth == 0) {
                const std::size_t gt = doc.find('>', lt);
                return {start, gt == std::string::npos ? doc.size() : gt + 1};
            }
        } else if (doc.compare(lt, name.size() + 1, "<" + name) == 0) {
            const std::size_t gt = doc.find('>', lt);
            if (gt != std::string::npos && doc[gt - 1] != '/') ++depth;
        }
        i = lt + 1;
    }
    return {start, open_end + 1};
}

/// One mutation of `doc`, chosen and placed by `rng`.
inline std::string mutate(std::string doc, std::mt19937& rng) {
    if (doc.empty()) return doc;
    const auto pick = [&](std::size_t n) {
        return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
    };
    static constexpr const char* kExtremes[] = {
        "NaN",         "inf",   "-inf",        "1e39",        "-1e39", "1e-46", "0", "-0",
        "99999999999", "1e308", "-2147483649", "0.000000001", "1e",    "--1",   ".", "1..2"};
    static constexpr char kPunct[] = "<>\"'=/&;#:()%-.eE0123456789 ,";
    const std::vector<std::size_t> tags = tag_starts(doc);
    switch (pick(7)) {
        case 0: {  // Flip a few bytes, to anything or to syntax.
            const std::size_t n = 1 + pick(8);
            for (std::size_t k = 0; k < n; ++k) {
                char& c = doc[pick(doc.size())];
                c = pick(2) == 0 ? static_cast<char>(pick(256)) : kPunct[pick(sizeof(kPunct) - 1)];
            }
            return doc;
        }
        case 1: {  // Duplicate an element next to itself or elsewhere.
            if (tags.empty()) return doc;
            const auto [b, e] = element_span(doc, tags[pick(tags.size())]);
            const std::string copy = doc.substr(b, e - b);
            const std::size_t at = pick(2) == 0 ? e : tags[pick(tags.size())];
            doc.insert(at, copy);
            return doc;
        }
        case 2: {  // Nest an element inside itself, several levels deep.
            if (tags.empty()) return doc;
            const std::size_t start = tags[pick(tags.size())];
            auto [b, e] = element_span(doc, start);
            const std::size_t levels = 1 + pick(6);
            for (std::size_t k = 0; k < levels; ++k) {
                const std::string copy = doc.substr(b, e - b);
                const std::size_t open_end = doc.find('>', b);
                if (open_end == std::string::npos || open_end + 1 >= e) break;
                doc.insert(open_end + 1, copy);
                e += copy.size();
            }
            return doc;
        }
        case 3: {  // Swap the values of two attributes.
            std::vector<std::pair<std::size_t, std::size_t>> values;
            for (std::size_t i = doc.find("=\""); i != std::string::npos;
                 i = doc.find("=\"", i + 2)) {
                const std::size_t close = doc.find('"', i + 2);
                if (close == std::string::npos) break;
                values.emplace_back(i + 2, close);
            }
            if (values.size() < 2) return doc;
            std::size_t x = pick(values.size());
            std::size_t y = pick(values.size());
            if (x == y) return doc;
            if (x > y) std::swap(x, y);
            const std::string vx = doc.substr(values[x].first, values[x].second - values[x].first);
            const std::string vy = doc.substr(values[y].first, values[y].second - values[y].first);
            // The later one first, so the earlier offsets stay valid.
            doc.replace(values[y].first, vy.size(), vx);
            doc.replace(values[x].first, vx.size(), vy);
            return doc;
        }
        case 4: {  // Replace a number with an extreme or malformed one.
            std::vector<std::size_t> digits;
            for (std::size_t i = 0; i < doc.size(); ++i) {
                if (doc[i] >= '0' && doc[i] <= '9' &&
                    (i == 0 || doc[i - 1] < '0' || doc[i - 1] > '9')) {
                    digits.push_back(i);
                }
            }
            if (digits.empty()) return doc;
            const std::size_t at = digits[pick(digits.size())];
            std::size_t end = at;
            while (end < doc.size() && ((doc[end] >= '0' && doc[end] <= '9') || doc[end] == '.')) {
                ++end;
            }
            doc.replace(at, end - at, kExtremes[pick(std::size(kExtremes))]);
            return doc;
        }
        case 5:  // Cut the file short.
            doc.resize(pick(doc.size()));
            return doc;
        default: {  // Delete an element.
            if (tags.empty()) return doc;
            const auto [b, e] = element_span(doc, tags[pick(tags.size())]);
            doc.erase(b, e - b);
            return doc;
        }
    }
}

}  // namespace vellum::testing
