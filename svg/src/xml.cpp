#include "xml.h"

#include <memory>

namespace vellum::xml {

namespace {

constexpr std::string_view kXlinkNamespace = "http://www.w3.org/1999/xlink";

std::string value_of(const xmlNode* n, const xmlAttr* a) {
    std::unique_ptr<xmlChar, CharFree> v(xmlNodeListGetString(n->doc, a->children, 1));
    return std::string(v ? reinterpret_cast<const char*>(v.get()) : "");
}

}  // namespace

std::string_view name(const xmlNode* n) { return reinterpret_cast<const char*>(n->name); }

std::optional<std::string> attribute(const xmlNode* n, std::string_view name) {
    for (const xmlAttr* a = n->properties; a != nullptr; a = a->next) {
        if (a->ns != nullptr) continue;
        if (std::string_view(reinterpret_cast<const char*>(a->name)) != name) continue;
        return value_of(n, a);
    }
    return std::nullopt;
}

void append_utf8(std::string& out, char32_t c) {
    if (c < 0x80) {
        out.push_back(static_cast<char>(c));
    } else if (c < 0x800) {
        out.push_back(static_cast<char>(0xC0 | (c >> 6)));
        out.push_back(static_cast<char>(0x80 | (c & 0x3F)));
    } else if (c < 0x10000) {
        out.push_back(static_cast<char>(0xE0 | (c >> 12)));
        out.push_back(static_cast<char>(0x80 | ((c >> 6) & 0x3F)));
        out.push_back(static_cast<char>(0x80 | (c & 0x3F)));
    } else {
        out.push_back(static_cast<char>(0xF0 | (c >> 18)));
        out.push_back(static_cast<char>(0x80 | ((c >> 12) & 0x3F)));
        out.push_back(static_cast<char>(0x80 | ((c >> 6) & 0x3F)));
        out.push_back(static_cast<char>(0x80 | (c & 0x3F)));
    }
}

std::optional<std::string> href(const xmlNode* n) {
    if (std::optional<std::string> v = attribute(n, "href")) return v;
    for (const xmlAttr* a = n->properties; a != nullptr; a = a->next) {
        if (a->ns == nullptr || a->ns->href == nullptr) continue;
        if (std::string_view(reinterpret_cast<const char*>(a->ns->href)) != kXlinkNamespace ||
            std::string_view(reinterpret_cast<const char*>(a->name)) != "href") {
            continue;
        }
        return value_of(n, a);
    }
    return std::nullopt;
}

}  // namespace vellum::xml
