#include "engine/reward/author/instruction_parser.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "engine/reward/author/instruction_rules.h"
#include "engine/reward/author/lexicon.h"
#include "engine/reward/author/offline_vocabulary.h"

namespace grove::reward::offline {

namespace {

// Lower case; punctuation becomes spaces except the characters numbers and "m/s" need,
// commas (clause breaks) and apostrophes (dropped: "don't" -> "dont"). Phrases that
// contain a clause word are protected: "up and down" -> "up-and-down".
std::string normalize_text(const std::string& in) {
  std::string s;
  for (size_t i = 0; i < in.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(in[i]);
    if (c == 0xE2 && i + 2 < in.size() && static_cast<unsigned char>(in[i + 1]) == 0x80 &&
        static_cast<unsigned char>(in[i + 2]) == 0x99) {  // U+2019, the typographic apostrophe
      i += 2;
      if (i + 1 < in.size() && std::isalpha(static_cast<unsigned char>(in[i + 1])) && !s.empty() &&
          std::isalpha(static_cast<unsigned char>(s.back())))
        continue;
      s += ' ';
      continue;
    }
    if (c == 0xC2 && i + 1 < in.size() && static_cast<unsigned char>(in[i + 1]) == 0xB0) {  // the degree sign
      ++i;
      s += " degrees ";
      continue;
    }
    if (c >= 0x80) {  // other UTF-8: a space
      s += ' ';
      continue;
    }
    if (c == '\'') {
      if (!s.empty() && std::isalpha(static_cast<unsigned char>(s.back())) && i + 1 < in.size() &&
          std::isalpha(static_cast<unsigned char>(in[i + 1])))
        continue;
      s += ' ';
    } else if (c == ',' || c == ';' || c == ':' || c == '!' || c == '?') {
      s += " , ";
    } else if (std::isalnum(c) || c == '.' || c == '/' || c == '-') {
      s += static_cast<char>(std::tolower(c));
    } else {
      s += ' ';
    }
  }
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    // "t-pose" keeps its hyphen; other hyphens become spaces; dots only inside numbers.
    if (c == '-' && !(i > 0 && s[i - 1] == 't' && (i < 2 || s[i - 2] == ' '))) c = ' ';
    if (c == '.' && !(i > 0 && std::isdigit(static_cast<unsigned char>(s[i - 1])) && i + 1 < s.size() &&
                      std::isdigit(static_cast<unsigned char>(s[i + 1]))))
      c = ' ';
    out += c;
  }
  std::string collapsed;
  std::istringstream ws(out);
  for (std::string w; ws >> w;) collapsed += (collapsed.empty() ? "" : " ") + w;
  collapsed = " " + collapsed + " ";
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {" up and down ", " up-and-down "}, {" back and forth ", " back-and-forth "},
           {" side to side ", " side-to-side "}, {" and forth ", " and-forth "}})
    for (size_t at; (at = collapsed.find(from)) != std::string::npos;) collapsed.replace(at, from.size(), to);
  return collapsed;
}

enum class Status { Free, Used, Filler, Unknown, Negation };

struct Token {
  std::string text;      // as the rules see it (after a lexicon substitution or a pronoun)
  std::string original;  // as written
  Status status = Status::Free;
  bool implied = false;  // a verb repeated from the previous clause ("raise X and Y"): not written
};

double number_word(const std::string& w) {
  static const std::vector<std::pair<const char*, double>> n = {
      {"a", 1},      {"an", 1},      {"one", 1},     {"two", 2},      {"three", 3},  {"four", 4},     {"five", 5},
      {"six", 6},    {"seven", 7},   {"eight", 8},   {"nine", 9},     {"ten", 10},   {"fifteen", 15}, {"twenty", 20},
      {"thirty", 30}, {"forty", 40}, {"fifty", 50},  {"sixty", 60},   {"seventy", 70}, {"eighty", 80}, {"ninety", 90}};
  for (const auto& [k, v] : n)
    if (w == k) return v;
  if (!w.empty() && std::all_of(w.begin(), w.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)) || c == '.'; }))
    return std::atof(w.c_str());
  return 0;
}
// "forty five" -> 45.
double number_phrase(const std::string& s) {
  std::istringstream in(s);
  double v = 0;
  for (std::string w; in >> w;) v += number_word(w);
  return v;
}

const std::string kNum =
    R"((\d+(?:\.\d+)?|(?:twenty|thirty|forty|fifty|sixty|seventy|eighty|ninety)(?: (?:one|two|three|four|five|six|seven|eight|nine))?|one|two|three|four|five|six|seven|eight|nine|ten|fifteen|a|an))";

// One clause: tokens -> calls. Works on the tokens still free, rebuilt into text after
// every consuming match so that a rule never sees words another one took.
class ClauseParser {
 public:
  ClauseParser(std::vector<Token>* toks, std::vector<size_t> idx) : toks_(*toks), idx_(std::move(idx)) {}

  std::vector<RuleCall> calls;
  ClauseParams params;
  int count = 0;
  double duration = 0;

  void run() {
    find_params();
    for (const auto& rule : skill_rules())
      for (int guard = 0; guard < 4; ++guard) {
        std::string text = rebuild();
        std::smatch m;
        if (!std::regex_search(text, m, rule.re)) break;
        size_t before = calls.size();
        rule.make(m, params, &calls);
        consume(m.position(0), m.length(0));
        if (calls.size() == before) break;
      }
    check_manner_degrees();
    bind_leftovers();
    if (calls.empty()) return;
    for (auto& c : calls) {
      if (count > 0) c.call.count = count;
      if (duration > 0) c.call.duration = duration;
    }
  }

 private:
  std::vector<Token>& toks_;
  std::vector<size_t> idx_;      // this clause's token indices
  std::vector<size_t> starts_;   // char offset of each free token in the last rebuild
  std::vector<size_t> free_;     // free token indices in the last rebuild

  std::string rebuild() {
    std::string t = " ";
    starts_.clear();
    free_.clear();
    for (size_t i : idx_)
      if (toks_[i].status == Status::Free) {
        starts_.push_back(t.size());
        free_.push_back(i);
        t += toks_[i].text + " ";
      }
    return t;
  }
  void consume(long pos, long len) {
    for (size_t k = 0; k < free_.size(); ++k) {
      long a = static_cast<long>(starts_[k]), b = a + static_cast<long>(toks_[free_[k]].text.size());
      if (a >= pos && b <= pos + len) toks_[free_[k]].status = Status::Used;
    }
  }
  // Finds and consumes a pattern; returns the match.
  bool take(const std::regex& re, std::smatch* m, std::string* text) {
    *text = rebuild();
    if (!std::regex_search(*text, *m, re)) return false;
    consume(m->position(0), m->length(0));
    return true;
  }

  void find_params() {
    static const std::regex deg(R"((?: by| at| to| through| about)? )" + kNum + R"( ?(?:degrees?|deg)\b)");
    static const std::regex right_angle(R"((?: by| at| to| through)? (?:a |an )?right angle\b)");
    static const std::regex speed(R"((?: at| with)?(?: a speed of)? (\d+(?:\.\d+)?) ?(?:m/s|ms|mps|meters per second|metres per second|m per s)\b)");
    static const std::regex count_w(R"( (once|twice|thrice)\b)");
    static const std::regex count_n(R"( )" + kNum + R"( times\b)");
    // "ten jumps", "three squats": the number is the count, the noun stays for the rule.
    static const std::regex count_noun(R"( )" + kNum +
                                       R"((?= (?:jumps|squats|hops|claps|kicks|punches|bows|waves|steps|lunges)\b))");
    static const std::regex dur(R"( for )" + kNum + R"( (seconds?|secs?|s|minutes?|mins?)\b)");
    static const std::regex slow(R"( (slowly|slow|gently|leisurely|carefully|calmly)\b)");
    static const std::regex fast(R"( (fast|quickly|quick|briskly|rapidly|swiftly|vigorously|faster)\b)");
    static const std::regex deep(R"( (deeply|deep|all the way|fully)\b)");
    static const std::regex slight(R"( (slightly|a little bit|a little|a bit|a touch)\b)");
    std::smatch m;
    std::string t;
    if (take(deg, &m, &t)) params.degrees = number_phrase(m.str(1));
    else if (take(right_angle, &m, &t)) params.degrees = 90.0;
    if (take(speed, &m, &t)) params.speed = std::stod(m.str(1));
    if (take(count_w, &m, &t)) count = m.str(1) == "once" ? 1 : m.str(1) == "twice" ? 2 : 3;
    else if (take(count_n, &m, &t)) count = static_cast<int>(number_phrase(m.str(1)));
    else if (take(count_noun, &m, &t)) count = static_cast<int>(number_phrase(m.str(1)));
    if (take(dur, &m, &t)) duration = number_phrase(m.str(1)) * (m.str(2).rfind("min", 0) == 0 ? 60.0 : 1.0);
    if (take(slow, &m, &t)) params.speed_factor = 0.5;
    if (take(fast, &m, &t)) params.speed_factor = 1.5;
    snapshot();
    if (params.degrees == 0 && take(deep, &m, &t)) manner_degrees(90.0);
    snapshot();
    if (params.degrees == 0 && take(slight, &m, &t)) manner_degrees(20.0);
  }

  // "deeply", "slightly": an angle for a bend only; elsewhere the words are not understood.
  std::vector<size_t> manner_tokens_;
  void manner_degrees(double deg) {
    params.degrees = deg;
    for (size_t i : idx_)
      if (toks_[i].status == Status::Used && std::find(used_before_.begin(), used_before_.end(), i) == used_before_.end())
        manner_tokens_.push_back(i);
    snapshot();
  }
  std::vector<size_t> used_before_;
  void snapshot() {
    used_before_.clear();
    for (size_t i : idx_)
      if (toks_[i].status == Status::Used) used_before_.push_back(i);
  }
  void check_manner_degrees() {
    if (manner_tokens_.empty()) return;
    bool bend = false;
    for (const auto& rc : calls) bend |= rc.call.skill == "bend";
    if (bend) return;
    for (size_t i : manner_tokens_) toks_[i].status = Status::Free;
    for (auto& rc : calls) rc.call.degrees = 0;
  }

  static bool arm_skill(const std::string& s) {
    return s == "raise_arms" || s == "lower_arms" || s == "arms_forward" || s == "wave" || s == "bend_elbow" ||
           s == "clap" || s == "box" || s == "throw" || s == "swim" || s == "t_pose" || s == "conduct" || s == "letter";
  }
  static bool leg_skill(const std::string& s) {
    return s == "kick" || s == "hop" || s == "one_leg" || s == "lift_leg" || s == "bend_knee" || s == "jump" ||
           s == "squat" || s == "kneel" || s == "locomotion" || s == "jump_rope" || s == "stand_still";
  }
  static int limb_of(const std::string& w) {  // 1 arm, 2 leg, 0 none
    if (w == "hand" || w == "hands" || w == "arm" || w == "arms" || w == "fist" || w == "fists") return 1;
    if (w == "leg" || w == "legs" || w == "foot" || w == "feet" || w == "knee" || w == "knees") return 2;
    return 0;
  }
  static bool limb_matches(const RuleCall& rc, int limb) {
    const auto& c = rc.call;
    if (c.skill == "part_target" || c.skill == "part_target_low")
      return (limb == 1) == (c.part == "hand" || c.part == "lower_arm");
    return limb == 1 ? arm_skill(c.skill) : leg_skill(c.skill);
  }
  static bool is_side_word(const std::string& w) {
    return w == "left" || w == "right" || w == "both" || w == "two" || w == "each" || w == "one";
  }

  // Sides, limbs, directions and pose words left in the clause bind to its skills.
  void bind_leftovers() {
    if (calls.empty()) return;
    rebuild();
    std::vector<size_t> f = free_;
    auto word = [&](size_t k) -> const std::string& { return toks_[f[k]].text; };
    auto use = [&](size_t k) { toks_[f[k]].status = Status::Used; };
    for (size_t k = 0; k < f.size(); ++k) {
      if (toks_[f[k]].status != Status::Free) continue;
      const std::string& w = word(k);
      if (is_side_word(w)) {
        // The limb it names, skipping filler: "left hand", "the right leg".
        size_t j = k + 1;
        while (j < f.size() && is_filler_word(word(j))) ++j;
        int limb = j < f.size() ? limb_of(word(j)) : 0;
        if (w == "one" && limb == 0) continue;
        std::string side = w == "left" || w == "right" ? w : w == "one" ? "right" : "both";
        for (auto& rc : calls) {
          if (!takes_side(rc.call.skill) || (limb && !limb_matches(rc, limb))) continue;
          if (rc.side_explicit && rc.call.side != side) continue;
          // One-sided skills (wave, kick, hop...) cannot take "both".
          bool one_sided = rc.call.skill == "kick" || rc.call.skill == "hop" || rc.call.skill == "throw" ||
                           rc.call.skill == "one_leg" || rc.call.skill == "lift_leg";
          if (one_sided && side == "both") continue;
          rc.call.side = side;
          rc.side_explicit = true;
          use(k);
          if (limb) use(j);
          rc.call.phrase += "+ " + w + (limb ? " " + word(j) : std::string()) + " ";
          break;
        }
        continue;
      }
      if (int limb = limb_of(w)) {
        for (const auto& rc : calls)
          if (limb_matches(rc, limb)) {
            use(k);
            break;
          }
        continue;
      }
      auto any = [&](std::initializer_list<const char*> skills) {
        for (auto& rc : calls)
          for (const char* s : skills)
            if (rc.call.skill == s) return &rc;
        return static_cast<RuleCall*>(nullptr);
      };
      if (w == "low" && any({"squat", "kneel", "bend", "sit", "lower_arms", "part_target_low"})) use(k);
      else if (w == "up" && any({"raise_arms", "lift_leg", "jump", "kick", "hop", "stand_still", "part_target"})) use(k);
      else if (w == "down" && any({"lower_arms", "squat", "sit", "kneel", "lie", "bend", "part_target_low"})) use(k);
      else if ((w == "high" || w == "higher") && any({"kick", "jump", "lift_leg", "raise_arms", "hop"})) use(k);
      else if ((w == "wide" || w == "apart" || w == "out") && any({"t_pose", "letter", "jump"})) use(k);
      else if (w == "forward" || w == "forwards" || w == "backward" || w == "backwards") {
        bool back = w[0] == 'b';
        if (RuleCall* rc = any({"jump", "bend", "locomotion"})) {
          rc->call.direction = back ? "backward" : "forward";
          use(k);
        } else if (!back && any({"kick", "arms_forward", "box", "throw"})) {
          use(k);
        }
      } else if ((w == "place" || w == "spot") && k > 0 && (word(k - 1) == "in" || word(k - 1) == "the") &&
                 any({"jump", "hop", "turn", "stand_still", "jump_rope"})) {
        use(k);
      } else if (w == "hold" || w == "keep" || w == "maintain" || w == "stay") {
        // "... and hold the pose", "hold it there"
        size_t j = k + 1;
        while (j < f.size() && (is_filler_word(word(j)) || word(j) == "this")) ++j;
        if (j < f.size() && (word(j) == "pose" || word(j) == "position" || word(j) == "posture" || word(j) == "there" ||
                             word(j) == "still")) {
          use(k);
          use(j);
        } else if (j + 1 < f.size() && limb_of(word(j)) && (word(j + 1) == "there" || word(j + 1) == "up" ||
                                                            word(j + 1) == "still")) {
          use(k);
          use(j);
          use(j + 1);
          use(k);
          use(j);
        } else if (j == f.size() || word(j) == "it") {
          use(k);
          if (j < f.size()) use(j);
        }
      }
    }
  }
};

struct Separator {
  size_t length;  // tokens
  bool sequence;  // "then": a new step
};

// One-word clause breaks: a new step, or the same step.
const char* const kSequenceWords[] = {"then", "afterwards", "afterward", "next", "finally", "before"};
const char* const kTogetherWords[] = {",", "and", "but", "while", "whilst", "meanwhile", "simultaneously", "plus", "as", "when"};

// A clause break at token i, or length 0.
Separator separator_at(const std::vector<Token>& t, size_t i) {
  auto at = [&](size_t k, const char* w) { return k < t.size() && t[k].text == w; };
  if (at(i, "and") && at(i + 1, "then")) return {2, true};
  if (at(i, "after") && at(i + 1, "that")) return {2, true};
  if (at(i, "followed") && at(i + 1, "by")) return {2, true};
  if (at(i, "at") && at(i + 1, "the") && at(i + 2, "same") && at(i + 3, "time")) return {4, false};
  for (const char* w : kSequenceWords)
    if (at(i, w)) return {1, true};
  for (const char* w : kTogetherWords)
    if (at(i, w)) return {1, false};
  return {0, false};
}

bool is_negation(const std::vector<Token>& t, size_t i) {
  static const std::set<std::string> n = {"not",     "never", "dont",  "doesnt", "cant", "cannot", "wont",
                                          "without", "no",    "nor",   "neither", "stop", "avoid", "refrain",
                                          "isnt",    "arent", "nothing"};
  return n.count(t[i].text) > 0;
}

// Plural of a lexicon noun when the written word was plural ("fists" -> "hands").
std::string keep_number(const std::string& written, const std::string& canon) {
  if (written.size() < 2 || written.back() != 's' || canon.back() == 's') return canon;
  if (canon == "foot") return "feet";
  static const std::set<std::string> nouns = {"hand", "arm", "leg", "knee", "shoulder", "hip", "toe", "elbow"};
  return nouns.count(canon) ? canon + "s" : canon;
}

}  // namespace

bool is_clause_word(const std::string& w) {
  for (const char* c : kSequenceWords)
    if (w == c) return true;
  for (const char* c : kTogetherWords)
    if (w == c) return true;
  return false;
}

ParsedInstruction parse_instruction(const std::string& instruction) {
  ParsedInstruction p;
  const std::string s = normalize_text(instruction);
  std::vector<Token> toks;
  {
    std::istringstream in(s);
    for (std::string w; in >> w;) toks.push_back({w, w, Status::Free});
  }
  for (const auto& t : toks)
    if (t.text != ",") p.normalized += (p.normalized.empty() ? "" : " ") + t.text;

  // Negations are marked first: the author refuses them rather than ignore the "not".
  for (size_t i = 0; i < toks.size(); ++i)
    if (is_negation(toks, i)) {
      toks[i].status = Status::Negation;
      if (toks[i].text == "not" && i > 0 && (toks[i - 1].text == "do" || toks[i - 1].text == "does"))
        toks[i - 1].status = Status::Negation;
    }

  // "them" is the last plural limb named ("raise your arms, then lower them").
  {
    std::string last;
    for (auto& t : toks) {
      if (t.text == "arms" || t.text == "hands" || t.text == "legs" || t.text == "knees" || t.text == "feet") last = t.text;
      else if (t.text == "them" && !last.empty()) t.text = last;
    }
  }

  // Clauses and their steps.
  struct Clause {
    std::vector<size_t> idx;
    int step;
  };
  std::vector<Clause> clauses(1, Clause{{}, 0});
  for (size_t i = 0; i < toks.size();) {
    Separator sep = separator_at(toks, i);
    if (sep.length > 0) {
      for (size_t k = i; k < i + sep.length; ++k)
        if (toks[k].status == Status::Free) toks[k].status = toks[k].text == "," ? Status::Filler : Status::Used;
      int step = clauses.back().step + (sep.sequence ? 1 : 0);
      if (!clauses.back().idx.empty()) clauses.push_back({{}, step});
      else clauses.back().step = step;
      i += sep.length;
      continue;
    }
    clauses.back().idx.push_back(i++);
  }

  const Lexicon& lex = default_lexicon();
  std::vector<std::vector<RuleCall>> clause_calls(clauses.size());
  std::vector<int> clause_count(clauses.size(), 0);
  std::vector<double> clause_duration(clauses.size(), 0.0);
  auto parse_clause = [&](size_t c) {
    auto attempt = [&]() {
      for (size_t i : clauses[c].idx)
        if (toks[i].status == Status::Used) toks[i].status = Status::Free;
      ClauseParser cp(&toks, clauses[c].idx);
      cp.run();
      clause_calls[c] = cp.calls;
      clause_count[c] = cp.count;
      clause_duration[c] = cp.duration;
      if (cp.params.speed_factor != 1.0) p.speed_factor = cp.params.speed_factor;
    };
    attempt();
    // Words no rule took: a synonym from the lexicon, then the clause once more.
    bool substituted = false;
    std::map<size_t, std::string> sources;
    for (size_t i : clauses[c].idx) {
      Token& t = toks[i];
      if (t.status != Status::Free || is_filler_word(t.text) || is_vocabulary_word(t.text)) continue;
      std::string source;
      // After a determiner or a side the word is a noun ("your palms", "the left mitt").
      static const std::set<std::string> determiners = {"your", "the", "his", "her", "my", "a", "both", "two",
                                                        "left", "right", "each", "its", "their", "on", "to",
                                                        "with", "at", "onto", "behind"};
      const bool noun_first = i > 0 && determiners.count(toks[i - 1].text) > 0;
      std::string canon = lex.canonical(t.text, &source, noun_first);
      if (canon.empty() || canon == t.text) continue;
      t.text = keep_number(t.original, canon);
      sources[i] = source;
      substituted = true;
    }
    if (!substituted) return;
    attempt();
    for (size_t i : clauses[c].idx) {
      Token& t = toks[i];
      if (t.text == t.original) continue;
      if (t.status == Status::Used) {
        std::string note = t.original + " -> " + t.text + " (" + sources[i] + ")";
        if (std::find(p.synonyms.begin(), p.synonyms.end(), note) == p.synonyms.end()) p.synonyms.push_back(note);
      } else {
        t.text = t.original;  // the synonym did not help: report the word as written
      }
    }
  };
  for (size_t c = 0; c < clauses.size(); ++c) parse_clause(c);
  // A clause without a verb of its own repeats the previous clause's: "raise your left
  // hand and your right knee" -> "... and raise your right knee".
  for (size_t c = 1; c < clauses.size(); ++c) {
    if (!clause_calls[c].empty() || clauses[c].idx.empty() || clause_calls[c - 1].empty()) continue;
    std::istringstream first(clause_calls[c - 1].front().call.phrase);
    std::string verb;
    first >> verb;
    if (verb.empty()) continue;
    Token implied{verb, verb, Status::Free, true};
    toks.push_back(implied);
    clauses[c].idx.insert(clauses[c].idx.begin(), toks.size() - 1);
    parse_clause(c);
    if (clause_calls[c].empty() || toks.back().status != Status::Used) {
      clauses[c].idx.erase(clauses[c].idx.begin());
      toks.back().status = Status::Filler;
      clause_calls[c].clear();
      for (size_t i : clauses[c].idx)
        if (toks[i].status == Status::Used) toks[i].status = Status::Free;
    }
  }
  // A clause without a skill ("..., with the left hand", "and hold it") belongs to its
  // neighbour: the previous clause, else the next one, parsed again with its words.
  for (size_t c = 0; c < clauses.size(); ++c) {
    if (!clause_calls[c].empty() || clauses.size() == 1) continue;
    bool has_words = false;
    for (size_t i : clauses[c].idx) has_words |= toks[i].status == Status::Free;
    if (!has_words) continue;
    size_t into = c > 0 ? c - 1 : c + 1;
    while (into > 0 && into < clauses.size() && clauses[into].idx.empty()) into += c > 0 ? -1 : 1;
    if (into >= clauses.size() || clauses[into].idx.empty() || clause_calls[into].empty()) continue;
    auto& dst = clauses[into].idx;
    dst.insert(c > into ? dst.end() : dst.begin(), clauses[c].idx.begin(), clauses[c].idx.end());
    std::sort(dst.begin(), dst.end());
    clauses[c].idx.clear();
    parse_clause(into);
  }

  for (size_t c = 0; c < clauses.size(); ++c)
    for (auto& rc : clause_calls[c]) {
      SkillCall call = rc.call;
      call.step = clauses[c].step;
      // The same skill twice in one step ("running" + "jumping hurdles" both walk): once.
      bool dup = false;
      for (const auto& q : p.skills)
        dup |= q.skill == call.skill && q.side == call.side && q.direction == call.direction && q.step == call.step &&
               q.part == call.part && q.target == call.target && q.target_side == call.target_side &&
               q.speed == call.speed && q.degrees == call.degrees && q.letter == call.letter;
      if (!dup) p.skills.push_back(call);
    }
  // Steps are renumbered densely (a "then" after a clause with no skill does not count).
  std::vector<int> used_steps;
  for (const auto& c : p.skills)
    if (std::find(used_steps.begin(), used_steps.end(), c.step) == used_steps.end()) used_steps.push_back(c.step);
  std::sort(used_steps.begin(), used_steps.end());
  for (auto& c : p.skills)
    c.step = static_cast<int>(std::find(used_steps.begin(), used_steps.end(), c.step) - used_steps.begin());
  p.steps = std::max<int>(1, static_cast<int>(used_steps.size()));

  for (auto& t : toks) {
    if (t.text == "," || t.implied) continue;
    if (t.status == Status::Free) t.status = is_filler_word(t.original) ? Status::Filler : Status::Unknown;
    switch (t.status) {
      case Status::Used: p.used_words.push_back(t.original); break;
      case Status::Filler: p.filler_words.push_back(t.original); break;
      case Status::Negation: p.negation_words.push_back(t.original); break;
      default: p.unknown_words.push_back(t.original); break;
    }
  }
  return p;
}

double turn_target_degrees(const SkillCall& call) {
  if (call.degrees > 0) return call.degrees;
  return call.phrase.find("around") != std::string::npos ? 180.0 : 90.0;
}

}  // namespace grove::reward::offline
