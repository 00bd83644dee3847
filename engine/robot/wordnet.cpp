#include "engine/robot/wordnet.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace grove::robot {

namespace {
const std::map<char, std::string> kFiles = {{'v', "verb"}, {'r', "adv"}, {'a', "adj"}};
// Words whose WordNet senses read wrongly in a motion description.
const std::set<std::string> kSkip = {"the", "a", "an", "to", "and", "then", "of", "in", "on", "with", "your", "both",
                                     "left", "right", "up", "down", "is", "it", "at", "by", "while", "back", "side",
                                     "sides", "place", "still", "head", "arm", "arms", "knees", "legs", "foot", "feet"};
}  // namespace

WordNet::WordNet(const std::string& dir) : dir_(dir) {
  for (const auto& [pos, name] : kFiles) {
    std::ifstream in(dir + "/index." + name);
    if (!in) throw std::runtime_error(dir + "/index." + name + ": WordNet index not found (apt-get install wordnet-base)");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == ' ') continue;  // licence header
      std::istringstream ss(line);
      std::string lemma, p;
      int synsets = 0, pointers = 0;
      ss >> lemma >> p >> synsets >> pointers;
      std::string skip;
      for (int k = 0; k < pointers; ++k) ss >> skip;
      int sense_cnt = 0, tagged = 0;
      ss >> sense_cnt >> tagged;
      std::vector<long> offs;
      long o;
      while (ss >> o) offs.push_back(o);
      index_[pos][lemma] = offs;
    }
  }
}

std::vector<std::string> WordNet::synonyms(const std::string& word, char pos, int senses) const {
  std::vector<std::string> out;
  auto pi = index_.find(pos);
  if (pi == index_.end()) return out;
  std::string w = word;
  std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return (char)std::tolower(c); });
  auto it = pi->second.find(w);
  if (it == pi->second.end()) return out;
  std::ifstream data(dir_ + "/data." + kFiles.at(pos), std::ios::binary);
  if (!data) return out;
  for (int s = 0; s < senses && s < (int)it->second.size(); ++s) {
    data.seekg(it->second[s]);
    std::string line;
    std::getline(data, line);
    std::istringstream ss(line);
    std::string off, lex, type, wcnt_hex;
    ss >> off >> lex >> type >> wcnt_hex;
    const int wcnt = (int)std::strtol(wcnt_hex.c_str(), nullptr, 16);
    for (int k = 0; k < wcnt; ++k) {
      std::string lemma, lex_id;
      ss >> lemma >> lex_id;
      const size_t paren = lemma.find('(');
      if (paren != std::string::npos) lemma.resize(paren);  // adjective markers: "(a)", "(p)"
      bool ok = lemma != w && !lemma.empty();
      for (char c : lemma) ok &= std::islower((unsigned char)c) || c == '_';
      if (!ok) continue;
      std::replace(lemma.begin(), lemma.end(), '_', ' ');
      if (std::find(out.begin(), out.end(), lemma) == out.end()) out.push_back(lemma);
    }
  }
  return out;
}

std::vector<std::string> WordNet::paraphrase(const std::string& text, int count, uint64_t seed) const {
  std::vector<std::string> words;
  std::istringstream ss(text);
  std::string t;
  while (ss >> t) words.push_back(t);
  // Candidates: (word index, synonym) over the content words.
  std::vector<std::pair<int, std::string>> cand;
  for (char pos : {'v', 'r', 'a'}) {
    for (size_t i = 0; i < words.size(); ++i) {
      std::string w = words[i];
      while (!w.empty() && !std::isalpha((unsigned char)w.back())) w.pop_back();
      if (w.size() < 3 || kSkip.count(w)) continue;
      for (const auto& s : synonyms(w, pos)) cand.emplace_back((int)i, s);
    }
  }
  std::vector<std::string> out;
  if (cand.empty()) return out;
  for (int k = 0; k < (int)cand.size() && (int)out.size() < count; ++k) {
    const auto& [i, syn] = cand[(seed + (uint64_t)k * 7) % cand.size()];
    std::vector<std::string> w2 = words;
    std::string tail;
    while (!w2[i].empty() && !std::isalpha((unsigned char)w2[i].back())) tail.insert(tail.begin(), w2[i].back()), w2[i].pop_back();
    w2[i] = syn + tail;
    std::string s;
    for (size_t j = 0; j < w2.size(); ++j) s += (j ? " " : "") + w2[j];
    if (s != text && std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  }
  return out;
}

}  // namespace grove::robot
