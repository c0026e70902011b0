#pragma once
// UTF-8 decoding that never fails: ill-formed input becomes U+FFFD, one per maximal ill-formed
// subsequence (Unicode 15 §3.9 "U+FFFD substitution of maximal subparts", as WHATWG Encoding).

#include <cstdint>
#include <string_view>
#include <vector>

namespace vellum::text::detail {

inline constexpr char32_t kReplacementChar = 0xFFFD;

/// Decoded text: codepoints and the byte offset where each starts.
struct DecodedText {
    std::vector<char32_t> codepoints;
    std::vector<std::uint32_t> byte_offsets;  // same size; plus nothing (use text size for end)
};

/// Decodes one codepoint at `pos` (< text.size()); advances pos past it (at least one byte).
char32_t decode_utf8(std::string_view text, std::size_t& pos);

/// Decodes all of `text`.
DecodedText decode_utf8(std::string_view text);

}  // namespace vellum::text::detail
