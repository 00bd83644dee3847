#include "engine/reward/score/clip_tokenizer.h"

#include <zlib.h>

#include <climits>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/reward/score/unicode_class.h"

namespace grove::reward::score {
namespace {

constexpr int kMaxMerges = 49152 - 256 - 2;  // 48894, as in simple_tokenizer.py

// CLIP's bytes_to_unicode(): printable bytes map to themselves, the rest to 256+n.
std::vector<uint32_t> bytes_to_unicode() {
  std::vector<uint32_t> map(256, 0);
  std::vector<bool> direct(256, false);
  for (int b = '!'; b <= '~'; ++b) direct[b] = true;
  for (int b = 0xA1; b <= 0xAC; ++b) direct[b] = true;
  for (int b = 0xAE; b <= 0xFF; ++b) direct[b] = true;
  int n = 0;
  for (int b = 0; b < 256; ++b) map[b] = direct[b] ? b : 256 + n++;
  return map;
}

// The order of bytes_to_unicode().values(): direct bytes first, then the others.
std::vector<int> byte_order() {
  std::vector<int> order;
  for (int b = '!'; b <= '~'; ++b) order.push_back(b);
  for (int b = 0xA1; b <= 0xAC; ++b) order.push_back(b);
  for (int b = 0xAE; b <= 0xFF; ++b) order.push_back(b);
  for (int b = 0; b < 256; ++b) {
    bool direct = (b >= '!' && b <= '~') || (b >= 0xA1 && b <= 0xAC) || (b >= 0xAE);
    if (!direct) order.push_back(b);
  }
  return order;
}

// html.unescape for the entities that occur in prompts (named basics and numeric).
std::string html_unescape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    size_t semi = s.find(';', i);
    if (semi == std::string::npos || semi - i > 10) {
      out += s[i];
      continue;
    }
    std::string name = s.substr(i + 1, semi - i - 1);
    std::string rep;
    if (name == "amp") rep = "&";
    else if (name == "lt") rep = "<";
    else if (name == "gt") rep = ">";
    else if (name == "quot") rep = "\"";
    else if (name == "apos") rep = "'";
    else if (name == "nbsp") rep = unicode::encode_utf8(0xA0);
    else if (name.size() > 1 && name[0] == '#') {
      try {
        unsigned long cp = (name[1] == 'x' || name[1] == 'X') ? std::stoul(name.substr(2), nullptr, 16)
                                                              : std::stoul(name.substr(1), nullptr, 10);
        if (cp > 0 && cp <= 0x10FFFF) rep = unicode::encode_utf8(static_cast<uint32_t>(cp));
      } catch (const std::exception&) {
      }
    }
    if (rep.empty()) {
      out += s[i];
      continue;
    }
    out += rep;
    i = semi;
  }
  return out;
}

bool starts_with_at(const std::vector<uint32_t>& cps, size_t i, const char* lit) {
  for (size_t k = 0; lit[k]; ++k) {
    if (i + k >= cps.size() || cps[i + k] != static_cast<unsigned char>(lit[k])) return false;
  }
  return true;
}

}  // namespace

std::string read_maybe_gzip(const std::string& path) {
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw std::runtime_error("cannot open '" + path + "'");
  unsigned char magic[2] = {0, 0};
  probe.read(reinterpret_cast<char*>(magic), 2);
  bool gz = probe.gcount() == 2 && magic[0] == 0x1F && magic[1] == 0x8B;
  probe.close();
  if (!gz) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot open '" + path + "' with zlib");
  std::string out;
  char buf[1 << 16];
  int got;
  while ((got = gzread(f, buf, sizeof(buf))) > 0) out.append(buf, static_cast<size_t>(got));
  int err = 0;
  const char* msg = gzerror(f, &err);
  std::string message = msg ? msg : "";
  gzclose(f);
  if (got < 0 || (err != Z_OK && err != Z_STREAM_END))
    throw std::runtime_error("'" + path + "' is not a valid gzip file (" + message + ")");
  return out;
}

void write_gzip(const std::string& path, const std::string& text) {
  gzFile f = gzopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  if (!text.empty() && gzwrite(f, text.data(), static_cast<unsigned>(text.size())) == 0) {
    gzclose(f);
    throw std::runtime_error("gzip write failed for '" + path + "'");
  }
  gzclose(f);
}

ClipTokenizer::ClipTokenizer(const std::string& vocab_path) {
  std::string text;
  try {
    text = read_maybe_gzip(vocab_path);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("CLIP vocabulary: ") + e.what());
  }
  try {
    build(text);
  } catch (const std::exception& e) {
    throw std::runtime_error("CLIP vocabulary '" + vocab_path + "': " + e.what());
  }
}

ClipTokenizer ClipTokenizer::from_merges_text(const std::string& text) {
  ClipTokenizer t;
  t.build(text);
  return t;
}

void ClipTokenizer::build(const std::string& merges_text) {
  std::vector<uint32_t> b2u = bytes_to_unicode();
  byte_encoder_.assign(256, "");
  for (int b = 0; b < 256; ++b) {
    byte_encoder_[b] = unicode::encode_utf8(b2u[b]);
    byte_decoder_[byte_encoder_[b]] = b;
  }
  // Vocabulary in simple_tokenizer.py order.
  std::vector<int> order = byte_order();
  for (int b : order) decoder_.push_back(byte_encoder_[b]);
  for (int b : order) decoder_.push_back(byte_encoder_[b] + "</w>");
  // Merges: skip the header line, at most 48894 of them. Blank or malformed lines
  // (a short test vocabulary's trailing newline) are ignored.
  std::istringstream in(merges_text);
  std::string line;
  std::getline(in, line);  // "#version: 0.2"
  int line_no = 0;
  while (std::getline(in, line) && line_no < kMaxMerges) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    size_t sp = line.find(' ');
    if (line.empty() || sp == std::string::npos || sp == 0 || sp + 1 >= line.size() ||
        line.find(' ', sp + 1) != std::string::npos)
      continue;
    std::string a = line.substr(0, sp), b = line.substr(sp + 1);
    if (ranks_.count(a + " " + b)) continue;
    ranks_[a + " " + b] = static_cast<int>(ranks_.size());
    decoder_.push_back(a + b);
  }
  if (ranks_.empty()) throw std::runtime_error("no BPE merges found (expected 'a b' lines after a header)");
  decoder_.push_back("<|startoftext|>");
  decoder_.push_back("<|endoftext|>");
  for (size_t i = 0; i < decoder_.size(); ++i) encoder_.emplace(decoder_[i], static_cast<int>(i));
  sot_ = static_cast<int>(decoder_.size()) - 2;
  eot_ = static_cast<int>(decoder_.size()) - 1;
}

std::string ClipTokenizer::clean_text(const std::string& text) {
  std::string t = html_unescape(html_unescape(text));
  std::vector<uint32_t> cps = unicode::decode_utf8(t);
  std::vector<uint32_t> out;
  bool pending_space = false;
  for (uint32_t cp : cps) {
    if (unicode::classify(cp) == unicode::CharClass::Space) {
      pending_space = !out.empty();
      continue;
    }
    if (pending_space) out.push_back(' ');
    pending_space = false;
    out.push_back(unicode::to_lower(cp));
  }
  return unicode::encode_utf8(out);
}

std::vector<std::string> ClipTokenizer::pretokenize(const std::string& cleaned) {
  using unicode::CharClass;
  std::vector<uint32_t> cps = unicode::decode_utf8(cleaned);
  std::vector<std::string> out;
  size_t i = 0;
  static const char* const kSpecial[] = {"<|startoftext|>", "<|endoftext|>"};
  static const char* const kContractions[] = {"'s", "'t", "'re", "'ve", "'m", "'ll", "'d"};
  auto cls = [&](size_t k) { return unicode::classify(cps[k]); };
  while (i < cps.size()) {
    bool matched = false;
    // Alternatives in the pattern's order: the first that matches wins.
    for (const char* lit : kSpecial) {
      if (starts_with_at(cps, i, lit)) {
        out.emplace_back(lit);
        i += std::char_traits<char>::length(lit);
        matched = true;
        break;
      }
    }
    if (matched) continue;
    for (const char* lit : kContractions) {
      if (starts_with_at(cps, i, lit)) {
        out.emplace_back(lit);
        i += std::char_traits<char>::length(lit);
        matched = true;
        break;
      }
    }
    if (matched) continue;
    CharClass c = cls(i);
    size_t j = i + 1;
    if (c == CharClass::Space) {
      i = j;
      continue;
    }
    if (c == CharClass::Letter) {
      while (j < cps.size() && cls(j) == CharClass::Letter) ++j;
    } else if (c == CharClass::Other) {
      while (j < cps.size() && cls(j) == CharClass::Other) ++j;
    }  // Number: one code point
    out.push_back(unicode::encode_utf8(std::vector<uint32_t>(cps.begin() + i, cps.begin() + j)));
    i = j;
  }
  return out;
}

std::vector<std::string> ClipTokenizer::bpe(const std::string& token) const {
  if (token == "<|startoftext|>" || token == "<|endoftext|>") return {token};
  // Split into byte-encoded symbols (each a UTF-8 string of one code point).
  std::vector<std::string> word;
  for (unsigned char b : token) word.push_back(byte_encoder_[b]);
  if (word.empty()) return {};
  word.back() += "</w>";
  while (word.size() > 1) {
    int best = INT_MAX;
    size_t best_i = 0;
    for (size_t k = 0; k + 1 < word.size(); ++k) {
      auto it = ranks_.find(word[k] + " " + word[k + 1]);
      if (it != ranks_.end() && it->second < best) {
        best = it->second;
        best_i = k;
      }
    }
    if (best == INT_MAX) break;
    const std::string first = word[best_i], second = word[best_i + 1];
    std::vector<std::string> merged;
    merged.reserve(word.size());
    for (size_t k = 0; k < word.size();) {
      if (k + 1 < word.size() && word[k] == first && word[k + 1] == second) {
        merged.push_back(first + second);
        k += 2;
      } else {
        merged.push_back(word[k]);
        ++k;
      }
    }
    word.swap(merged);
  }
  return word;
}

std::vector<int> ClipTokenizer::encode(const std::string& text) const {
  std::vector<int> ids;
  for (const std::string& piece : pretokenize(clean_text(text))) {
    for (const std::string& sym : bpe(piece)) {
      auto it = encoder_.find(sym);
      if (it == encoder_.end()) throw std::runtime_error("BPE symbol not in the vocabulary: " + sym);
      ids.push_back(it->second);
    }
  }
  return ids;
}

std::vector<int64_t> ClipTokenizer::tokenize(const std::string& text, int context_length) const {
  if (context_length < 2) throw std::invalid_argument("context length must be >= 2");
  std::vector<int> ids = encode(text);
  std::vector<int64_t> out;
  out.reserve(context_length);
  out.push_back(sot_);
  for (int id : ids) out.push_back(id);
  out.push_back(eot_);
  if (static_cast<int>(out.size()) > context_length) {
    out.resize(context_length);
    out.back() = eot_;
  }
  out.resize(context_length, 0);
  return out;
}

std::string ClipTokenizer::decode(const std::vector<int>& ids) const {
  std::string joined;
  for (int id : ids) {
    if (id < 0 || id >= static_cast<int>(decoder_.size())) continue;
    joined += decoder_[id];
  }
  std::string out;
  std::vector<uint32_t> cps = unicode::decode_utf8(joined);
  for (size_t i = 0; i < cps.size(); ++i) {
    if (starts_with_at(cps, i, "</w>")) {
      out += ' ';
      i += 3;
      continue;
    }
    auto it = byte_decoder_.find(unicode::encode_utf8(cps[i]));
    if (it != byte_decoder_.end()) out += static_cast<char>(it->second);
    else out += unicode::encode_utf8(cps[i]);
  }
  return out;
}

}  // namespace grove::reward::score
