// ClipTokenizer: OpenAI CLIP's byte-level BPE tokenizer, in C++.
//
// Same construction as CLIP's simple_tokenizer.py:
//   - vocabulary: the 256 byte tokens (byte_encoder order), the same with "</w>",
//     one token per merge (merges are lines 1..48894 of the vocab file, the first
//     line is a header), then <|startoftext|> and <|endoftext|>. With the standard
//     bpe_simple_vocab_16e6.txt.gz that is 49408 tokens, start 49406, end 49407.
//   - text cleaning: HTML entities unescaped (twice, like html.unescape(html.unescape)),
//     whitespace runs collapsed to one space, trimmed, lower-cased. ftfy's mojibake
//     repair is not reproduced (it is a no-op on clean UTF-8 text).
//   - pre-tokenisation: the pattern
//       <\|startoftext\|>|<\|endoftext\|>|'s|'t|'re|'ve|'m|'ll|'d|[\p{L}]+|[\p{N}]|[^\s\p{L}\p{N}]+
//     implemented by hand (std::regex has no \p{...}); code points are classified by
//     unicode_class.h's tables (letters/numbers/whitespace of the common scripts).
//   - each piece is UTF-8 bytes -> byte_encoder characters -> BPE by merge rank.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace grove::reward::score {

inline constexpr int kClipContextLength = 77;

class ClipTokenizer {
 public:
  // Reads a gzip-compressed (or plain) merges file. Throws std::runtime_error
  // naming the file when it cannot be read or has no merges.
  explicit ClipTokenizer(const std::string& vocab_path);
  // From the merges file's text (header line first), for tests.
  static ClipTokenizer from_merges_text(const std::string& text);

  // BPE token ids of the cleaned text, without start/end tokens.
  std::vector<int> encode(const std::string& text) const;
  // Start + encode(text) + end, truncated to context_length (end token kept),
  // zero padded to context_length: CLIP's clip.tokenize(text, truncate=True).
  std::vector<int64_t> tokenize(const std::string& text, int context_length = kClipContextLength) const;
  // Token ids back to text ("</w>" becomes a space), for debugging and tests.
  std::string decode(const std::vector<int>& ids) const;

  int start_token() const { return sot_; }
  int end_token() const { return eot_; }
  int vocab_size() const { return static_cast<int>(decoder_.size()); }
  int merge_count() const { return static_cast<int>(ranks_.size()); }

  // Exposed for tests: the cleaning and the pre-tokenisation pattern.
  static std::string clean_text(const std::string& text);
  static std::vector<std::string> pretokenize(const std::string& cleaned);

 private:
  ClipTokenizer() = default;
  void build(const std::string& merges_text);
  std::vector<std::string> bpe(const std::string& token) const;

  std::unordered_map<std::string, int> encoder_;
  std::vector<std::string> decoder_;
  std::unordered_map<std::string, int> ranks_;  // "first second" -> rank
  std::vector<std::string> byte_encoder_;        // byte -> UTF-8 of its unicode stand-in
  std::unordered_map<std::string, int> byte_decoder_;
  int sot_ = 0;
  int eot_ = 0;
};

// Reads a whole file, gunzipping when it starts with the gzip magic (zlib).
std::string read_maybe_gzip(const std::string& path);
// Writes text gzip-compressed (zlib), e.g. a test vocabulary.
void write_gzip(const std::string& path, const std::string& text);

}  // namespace grove::reward::score
