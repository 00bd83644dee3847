#include "engine/reward/author/lexicon.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "engine/reward/author/offline_vocabulary.h"

namespace grove::reward::offline {

namespace {

// Used when WordNet is not installed: the common synonyms of the vocabulary's words.
const std::map<std::string, std::string>& shipped_list() {
  static const std::map<std::string, std::string> m = {
      {"hoist", "lift"},     {"elevate", "raise"},  {"heave", "lift"},     {"boost", "raise"},
      {"hunker", "squat"},   {"stoop", "bend"},     {"stroll", "walk"},    {"amble", "walk"},
      {"stride", "walk"},    {"saunter", "walk"},   {"wander", "walk"},    {"tread", "walk"},
      {"trot", "jog"},       {"dash", "run"},       {"race", "run"},       {"scurry", "run"},
      {"bound", "jump"},     {"spring", "jump"},    {"vault", "jump"},     {"pivot", "turn"},
      {"twirl", "spin"},     {"whirl", "spin"},     {"recline", "lie"},    {"applaud", "clap"},
      {"strike", "punch"},   {"hit", "punch"},      {"fist", "hand"},      {"palm", "hand"},
      {"mitt", "hand"},      {"paw", "hand"},       {"noggin", "head"},    {"skull", "head"},
      {"pate", "head"},      {"limb", "arm"},       {"pes", "foot"},       {"ankle", "foot"},
      {"genu", "knee"},      {"thorax", "chest"},   {"breast", "chest"},   {"bosom", "chest"},
  };
  return m;
}

std::vector<std::string> split(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

struct Synset {
  int lexfile = -1;
  std::vector<std::string> lemmas;
  std::vector<std::pair<std::string, long>> pointers;  // symbol, offset (same part of speech only)
};

}  // namespace

struct Lexicon::Impl {
  std::string dir;
  std::vector<std::string> verbs, nouns;
  bool wordnet = false;
  std::string description;
  // Per part of speech ("verb", "noun"): the index file's text, its sorted line starts,
  // the exception list and the data file path.
  struct Pos {
    std::string index;
    std::vector<size_t> lines;
    std::map<std::string, std::vector<std::string>> exceptions;
    std::string data_path;
  };
  std::map<std::string, Pos> pos;

  bool load(const std::string& p) {
    Pos& P = pos[p];
    std::ifstream idx(dir + "/index." + p, std::ios::binary);
    std::ifstream dat(dir + "/data." + p, std::ios::binary);
    if (!idx || !dat) return false;
    std::stringstream ss;
    ss << idx.rdbuf();
    P.index = ss.str();
    for (size_t i = 0; i < P.index.size();) {
      size_t e = P.index.find('\n', i);
      if (e == std::string::npos) e = P.index.size();
      if (P.index[i] != ' ') P.lines.push_back(i);  // the licence header lines start with spaces
      i = e + 1;
    }
    P.data_path = dir + "/data." + p;
    std::ifstream exc(dir + "/" + p + ".exc");
    for (std::string line; std::getline(exc, line);) {
      auto w = split(line);
      if (w.size() >= 2) P.exceptions[w[0]] = std::vector<std::string>(w.begin() + 1, w.end());
    }
    return !P.lines.empty();
  }

  // Synset offsets of a lemma in sense order (binary search over the sorted index).
  std::vector<long> senses(const std::string& p, const std::string& lemma) const {
    const Pos& P = pos.at(p);
    auto key_at = [&](size_t line) { return P.index.substr(line, P.index.find(' ', line) - line); };
    auto it = std::lower_bound(P.lines.begin(), P.lines.end(), lemma,
                               [&](size_t line, const std::string& k) { return key_at(line) < k; });
    if (it == P.lines.end() || key_at(*it) != lemma) return {};
    auto t = split(P.index.substr(*it, P.index.find('\n', *it) - *it));
    // lemma pos synset_cnt p_cnt [ptr_symbol]*p_cnt sense_cnt tagsense_cnt synset_offset*synset_cnt
    if (t.size() < 4) return {};
    size_t n = std::stoul(t[2]), pc = std::stoul(t[3]), first = 4 + pc + 2;
    std::vector<long> out;
    for (size_t i = first; i < t.size() && out.size() < n; ++i) out.push_back(std::stol(t[i]));
    return out;
  }

  Synset synset(const std::string& p, long offset) const {
    Synset s;
    std::ifstream f(pos.at(p).data_path, std::ios::binary);
    f.seekg(offset);
    std::string line;
    if (!std::getline(f, line)) return s;
    auto t = split(line);
    // offset lex_filenum ss_type w_cnt(hex) [word lex_id]* p_cnt [symbol offset pos src_tgt]*
    if (t.size() < 4) return s;
    s.lexfile = std::stoi(t[1]);
    size_t w = std::stoul(t[3], nullptr, 16), i = 4;
    for (size_t k = 0; k < w && i + 1 < t.size(); ++k, i += 2) {
      std::string lemma = t[i];
      auto paren = lemma.find('(');  // adjective markers like "(a)"
      if (paren != std::string::npos) lemma = lemma.substr(0, paren);
      std::transform(lemma.begin(), lemma.end(), lemma.begin(), [](unsigned char c) { return std::tolower(c); });
      s.lemmas.push_back(lemma);
    }
    if (i >= t.size()) return s;
    size_t pc = std::stoul(t[i++]);
    for (size_t k = 0; k < pc && i + 3 < t.size(); ++k, i += 4)
      if ((t[i + 2] == "v" && p == "verb") || (t[i + 2] == "n" && p == "noun"))
        s.pointers.push_back({t[i], std::stol(t[i + 1])});
    return s;
  }

  // WordNet's morphy: the exception list, then the suffix rules, keeping forms in the index.
  std::vector<std::string> base_forms(const std::string& p, const std::string& w) const {
    std::vector<std::string> out;
    auto add = [&](const std::string& b) {
      if (!b.empty() && std::find(out.begin(), out.end(), b) == out.end() && !senses(p, b).empty()) out.push_back(b);
    };
    add(w);
    const Pos& P = pos.at(p);
    auto e = P.exceptions.find(w);
    if (e != P.exceptions.end())
      for (const auto& b : e->second) add(b);
    static const std::vector<std::pair<std::string, std::string>> verb_rules = {
        {"s", ""}, {"ies", "y"}, {"es", "e"}, {"es", ""}, {"ed", "e"}, {"ed", ""}, {"ing", "e"}, {"ing", ""}};
    static const std::vector<std::pair<std::string, std::string>> noun_rules = {
        {"s", ""}, {"ses", "s"}, {"xes", "x"}, {"zes", "z"}, {"ches", "ch"}, {"shes", "sh"}, {"men", "man"}, {"ies", "y"}};
    for (const auto& [suf, rep] : p == "verb" ? verb_rules : noun_rules)
      if (w.size() > suf.size() + 1 && w.compare(w.size() - suf.size(), suf.size(), suf) == 0) {
        std::string b = w.substr(0, w.size() - suf.size()) + rep;
        add(b);
        // "hopping" -> "hopp" -> "hop": a doubled final consonant.
        if (rep.empty() && b.size() > 2 && b[b.size() - 1] == b[b.size() - 2]) add(b.substr(0, b.size() - 1));
      }
    return out;
  }

  std::string first_target(const std::vector<std::string>& lemmas, const std::vector<std::string>& targets) const {
    for (const auto& t : targets)
      if (std::find(lemmas.begin(), lemmas.end(), t) != lemmas.end()) return t;
    return "";
  }

  std::string lookup(const std::string& p, const std::string& word) const {
    const auto& targets = p == "verb" ? verbs : nouns;
    const int kSenses = 3;
    for (const auto& base : base_forms(p, word)) {
      auto offs = senses(p, base);
      for (size_t i = 0; i < offs.size() && i < static_cast<size_t>(kSenses); ++i) {
        Synset s = synset(p, offs[i]);
        if (p == "noun" && s.lexfile != 8) continue;  // noun.body only: "back" the body part, not the direction
        std::string hit = first_target(s.lemmas, targets);
        if (!hit.empty()) return hit;
        for (const auto& [sym, off] : s.pointers) {
          // @ hypernym (a stroll is a walk); #p part holonym (a palm is part of a hand).
          if (sym != "@" && !(p == "noun" && sym == "#p")) continue;
          Synset h = synset(p, off);
          hit = first_target(h.lemmas, targets);
          if (!hit.empty()) return hit;
        }
      }
    }
    return "";
  }
};

Lexicon::Lexicon(std::string wordnet_dir, std::vector<std::string> verbs, std::vector<std::string> nouns)
    : impl_(std::make_unique<Impl>()) {
  impl_->dir = std::move(wordnet_dir);
  impl_->verbs = std::move(verbs);
  impl_->nouns = std::move(nouns);
  impl_->wordnet = impl_->load("verb") && impl_->load("noun");
  if (impl_->wordnet) {
    impl_->description = "WordNet 3.0 (" + impl_->dir + ")";
  } else {
    impl_->pos.clear();
    impl_->description = "shipped synonym list (WordNet not found in " + impl_->dir +
                         ": install Debian's wordnet-base, scripts/setup.sh does, or set GROVE_WORDNET_DIR)";
  }
}

Lexicon::~Lexicon() = default;

std::string Lexicon::canonical(const std::string& word, std::string* source, bool noun_first) const {
  const auto& v = impl_->verbs;
  const auto& n = impl_->nouns;
  if (std::find(v.begin(), v.end(), word) != v.end() || std::find(n.begin(), n.end(), word) != n.end()) return word;
  std::string hit;
  if (impl_->wordnet) {
    hit = impl_->lookup(noun_first ? "noun" : "verb", word);
    if (hit.empty()) hit = impl_->lookup(noun_first ? "verb" : "noun", word);
    if (!hit.empty() && source) *source = "WordNet";
  }
  // The shipped list also fills WordNet's gaps ("dash" is a kind of "rush", not of "run").
  if (hit.empty()) {
    auto it = shipped_list().find(word);
    if (source) *source = "shipped list";
    if (it != shipped_list().end()) return it->second;
    // Plurals and -ing forms of the shipped words.
    for (const char* suf : {"s", "es", "ing", "ed"}) {
      std::string s = suf;
      if (word.size() > s.size() + 2 && word.compare(word.size() - s.size(), s.size(), s) == 0) {
        it = shipped_list().find(word.substr(0, word.size() - s.size()));
        if (it != shipped_list().end()) return it->second;
      }
    }
    return "";
  }
  return hit;
}

bool Lexicon::has_wordnet() const { return impl_->wordnet; }
const std::string& Lexicon::description() const { return impl_->description; }

std::string Lexicon::default_dir() {
  const char* e = std::getenv("GROVE_WORDNET_DIR");
  return e && *e ? e : "/usr/share/wordnet";
}

const Lexicon& default_lexicon() {
  static const Lexicon lex(Lexicon::default_dir(), lexicon_verbs(), lexicon_nouns());
  return lex;
}

}  // namespace grove::reward::offline
