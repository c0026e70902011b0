#include "utf8.h"

namespace vellum::text::detail {

char32_t decode_utf8(std::string_view text, std::size_t& pos) {
    const auto byte = [&](std::size_t i) { return static_cast<std::uint8_t>(text[i]); };
    const std::uint8_t b0 = byte(pos);
    if (b0 < 0x80) {
        ++pos;
        return b0;
    }
    // Lead byte → sequence length and the valid range of the second byte (Unicode Table 3-7):
    // the narrowed ranges after E0, ED, F0, F4 reject overlongs, surrogates and > U+10FFFF.
    int length = 0;
    std::uint8_t lo = 0x80, hi = 0xBF;
    char32_t cp = 0;
    if (b0 >= 0xC2 && b0 <= 0xDF) {
        length = 2;
        cp = b0 & 0x1Fu;
    } else if (b0 >= 0xE0 && b0 <= 0xEF) {
        length = 3;
        cp = b0 & 0x0Fu;
        if (b0 == 0xE0) lo = 0xA0;
        if (b0 == 0xED) hi = 0x9F;
    } else if (b0 >= 0xF0 && b0 <= 0xF4) {
        length = 4;
        cp = b0 & 0x07u;
        if (b0 == 0xF0) lo = 0x90;
        if (b0 == 0xF4) hi = 0x8F;
    } else {
        ++pos;  // a stray continuation byte or an invalid lead (C0, C1, F5..FF)
        return kReplacementChar;
    }
    std::size_t i = pos + 1;
    for (int k = 1; k < length; ++k, ++i) {
        if (i >= text.size()) {
            pos = i;  // truncated at the end: the maximal subpart is all that is left
            return kReplacementChar;
        }
        const std::uint8_t b = byte(i);
        const std::uint8_t min = k == 1 ? lo : 0x80, max = k == 1 ? hi : 0xBF;
        if (b < min || b > max) {
            pos = i;  // the offending byte starts the next decode
            return kReplacementChar;
        }
        cp = (cp << 6) | (b & 0x3Fu);
    }
    pos = i;
    return cp;
}

DecodedText decode_utf8(std::string_view text) {
    DecodedText out;
    out.codepoints.reserve(text.size());
    out.byte_offsets.reserve(text.size());
    std::size_t pos = 0;
    while (pos < text.size()) {
        out.byte_offsets.push_back(static_cast<std::uint32_t>(pos));
        out.codepoints.push_back(decode_utf8(text, pos));
    }
    return out;
}

}  // namespace vellum::text::detail
