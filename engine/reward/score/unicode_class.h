// Minimal Unicode helpers for the CLIP tokenizer: UTF-8 decoding and a code point
// classifier for \p{L} (letters), \p{N} (numbers) and \s (whitespace).
//
// The classifier is table driven and covers ASCII, Latin-1, Latin Extended, IPA,
// Greek, Cyrillic, Armenian, Hebrew, Arabic, the main Indic scripts, Thai, Georgian,
// Hangul, Hiragana/Katakana, CJK ideographs, fullwidth forms and the common number
// blocks (digits of those scripts, super/subscripts, fractions, Roman numerals,
// circled numbers). Combining marks and symbols count as neither letter nor number,
// as in Unicode. Code points outside the tables are "other" (punctuation-like),
// which is what a rare-script letter would wrongly become: documented limitation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace grove::reward::score::unicode {

enum class CharClass { Letter, Number, Space, Other };

CharClass classify(uint32_t cp);
// Decodes UTF-8; invalid bytes become U+FFFD.
std::vector<uint32_t> decode_utf8(const std::string& s);
std::string encode_utf8(uint32_t cp);
std::string encode_utf8(const std::vector<uint32_t>& cps);
// Simple lower-casing (ASCII, Latin-1, Latin Extended-A, Greek, Cyrillic, fullwidth).
uint32_t to_lower(uint32_t cp);

}  // namespace grove::reward::score::unicode
