#include "engine/reward/author/offline_author.h"

#include <algorithm>
#include <sstream>

#include "engine/reward/author/code_writer.h"
#include "engine/reward/author/instruction_parser.h"
#include "engine/reward/author/instruction_rules.h"
#include "engine/reward/author/lexicon.h"
#include "engine/reward/author/offline_vocabulary.h"
#include "engine/reward/author/posture_mode.h"
#include "engine/reward/author/term_templates.h"

namespace grove::reward {

namespace {

std::string quoted_list(const std::vector<std::string>& words) {
  std::string w;
  for (const auto& u : words) w += (w.empty() ? "\"" : ", \"") + u + "\"";
  return w;
}

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// One call as the provenance shows it: "wave(left) from "wave + left hand"".
std::string describe(const offline::SkillCall& c) {
  std::vector<std::string> f;
  auto num = [](double v) {
    std::ostringstream o;
    o << v;
    return o.str();
  };
  if (offline::takes_side(c.skill) && c.part != "head") f.push_back(c.side);
  if (!c.direction.empty()) f.push_back(c.direction);
  if (!c.part.empty())
    f.push_back(c.part + " " + c.spatial + " " + (c.target_side.empty() ? "" : c.target_side + " ") + c.target);
  if (c.skill == "raise_arms" && !c.relation.empty()) f.push_back("above the " + c.relation);
  if (c.degrees > 0) f.push_back(num(c.degrees) + " deg");
  if (c.speed > 0) f.push_back(num(c.speed) + " m/s");
  if (c.letter) f.push_back(std::string("'") + c.letter + "'");
  if (c.count > 0) f.push_back(std::to_string(c.count) + " times");
  if (c.duration > 0) f.push_back("for " + num(c.duration) + " s");
  std::string o = c.skill + "(";
  for (size_t i = 0; i < f.size(); ++i) o += (i ? ", " : "") + f[i];
  o += ")";
  if (c.step > 0) o += " [step " + std::to_string(c.step + 1) + "]";
  return o + " from \"" + trim(c.phrase) + "\"";
}

}  // namespace

OfflineAuthor::OfflineAuthor(ValidationLimits limits, bool validate) : limits_(limits), validate_(validate) {}
OfflineAuthor::~OfflineAuthor() = default;

AuthorResult OfflineAuthor::author(const std::string& instruction, const RewardModelInfo& info) {
  AuthorResult r;
  r.author = "offline";
  auto parsed = offline::parse_instruction(instruction);
  // Refusals name what was wrong, then the nearest phrasings by meaning: first the
  // instruction without the words it did not understand (when that alone is supported),
  // then the catalogue's phrasings sharing skills, verbs or body parts with it.
  auto refuse = [&](const std::string& why, const std::vector<std::string>& drop, bool suggest = true) {
    r.ok = false;
    if (suggest && !drop.empty()) {
      // The words as written, minus the dropped ones and the filler that led to them
      // ("wave gracefully with your left foot" -> "wave").
      std::vector<std::string> w;
      std::istringstream in(parsed.normalized);
      for (std::string x; in >> x;) w.push_back(x);
      std::vector<bool> gone(w.size(), false);
      std::vector<std::string> left = drop;
      for (size_t i = 0; i < w.size(); ++i) {
        auto it = std::find(left.begin(), left.end(), w[i]);
        if (it == left.end()) continue;
        left.erase(it);
        gone[i] = true;
        for (size_t k = i; k > 0 && !gone[k - 1] && offline::is_filler_word(w[k - 1]); --k) gone[k - 1] = true;
      }
      std::string rest;
      for (size_t i = 0; i < w.size(); ++i)
        if (!gone[i]) rest += (rest.empty() ? "" : " ") + w[i];
      while (!rest.empty()) {  // no filler or "and" left dangling at the end
        size_t sp = rest.find_last_of(' ');
        std::string last = sp == std::string::npos ? rest : rest.substr(sp + 1);
        if (!offline::is_filler_word(last) && !offline::is_clause_word(last)) break;
        rest = sp == std::string::npos ? "" : rest.substr(0, sp);
      }
      auto again = offline::parse_instruction(rest);
      if (!again.skills.empty() && again.unknown_words.empty() && again.negation_words.empty())
        r.suggestions.push_back(rest);
    }
    if (suggest)
      for (const auto& s : offline::nearest_phrasings(instruction))
        if (r.suggestions.size() < 5 && std::find(r.suggestions.begin(), r.suggestions.end(), s) == r.suggestions.end())
          r.suggestions.push_back(s);
    std::ostringstream m;
    m << "The offline author cannot write a reward for \"" << instruction << "\": " << why
      << ". It covers a fixed vocabulary (engine/reward/author/OFFLINE_VOCABULARY.md); use the LLM author for open-ended "
         "instructions.";
    // The phrasings themselves travel in r.suggestions (the CLI lists them, the studio
    // makes them clickable); the message says when there are none.
    if (suggest && r.suggestions.empty())
      m << " Nothing in the vocabulary shares a skill or body part with this instruction.";
    r.message = m.str();
    return r;
  };
  if (parsed.normalized.empty()) return refuse("the instruction is empty", {});
  if (!parsed.negation_words.empty())
    return refuse("it does not follow negations (" + quoted_list(parsed.negation_words) +
                      "): a reward cannot be written for what not to do; say what the character should do instead",
                  parsed.negation_words, false);
  if (parsed.skills.empty()) {
    std::string why = "no supported motion was recognised";
    if (!parsed.unknown_words.empty()) why += " (words not understood: " + quoted_list(parsed.unknown_words) + ")";
    return refuse(why, parsed.unknown_words);
  }
  if (!parsed.unknown_words.empty())
    return refuse("it does not understand " + quoted_list(parsed.unknown_words) +
                      " (every word must be used: it never drops part of an instruction)",
                  parsed.unknown_words);
  offline::TermSet ts;
  ts.steps = parsed.steps;
  std::ostringstream prov;
  prov << "offline author; skills:";
  for (const auto& c : parsed.skills) {
    offline::terms_for(c, info, &ts);
    prov << " " << describe(c) << ";";
    if (!ts.error.empty()) return refuse(ts.error, {});
  }
  if (parsed.steps > 1) prov << " a sequence of " << parsed.steps << " steps switched by progress;";
  {
    // The program holds the skill's own terms; balance and posture come from the posture
    // layer at run time (posture_reward.h), one place for every author. Say so, so that a
    // program without a balance term does not read as a skill done while falling.
    const PostureMode mode = posture_for_calls(parsed.skills);
    prov << " posture: " << to_string(mode);
    const std::string support = support_side_for_instruction(instruction);
    if (!support.empty()) prov << " on the " << support << " foot";
    prov << (keeps_feet(mode) ? " (balance and posture terms added by the posture layer at run time);"
                              : " (the program's own terms only: the posture layer adds none for going down);");
  }
  if (parsed.speed_factor != 1.0) prov << " speed x" << parsed.speed_factor << ";";
  if (!parsed.synonyms.empty()) {
    prov << " synonyms:";
    for (const auto& s : parsed.synonyms) prov << " " << s << ";";
  }
  if (!ts.missing_parts.empty()) {
    std::string mp;
    for (const auto& p : ts.missing_parts) mp += (mp.empty() ? "" : ", ") + p;
    prov << " unavailable body parts in model " << info.name << ": " << mp << ";";
    if (ts.terms.empty())
      return refuse("model " + info.name + " has none of the body parts it needs (" + mp + ")", {});
  }
  r.source = offline::write_program(instruction, ts, info);
  r.provenance = prov.str();
  if (validate_) {
    if (!sandbox_) sandbox_ = std::make_unique<RewardSandbox>(limits_);
    r.validation = sandbox_->validate(r.source, info);
    if (!r.validation.ok) {
      r.message = "internal error: the offline program failed validation: " + r.validation.report();
      return r;
    }
  }
  r.ok = true;
  if (!ts.missing_parts.empty())
    r.message = "some terms were left out: model " + info.name + " lacks " +
                r.provenance.substr(r.provenance.find("unavailable"));
  return r;
}

}  // namespace grove::reward
