#include "engine/reward/offline_author.h"

#include <sstream>

#include "engine/reward/code_writer.h"
#include "engine/reward/instruction_parser.h"
#include "engine/reward/offline_vocabulary.h"
#include "engine/reward/term_templates.h"

namespace grove::reward {

OfflineAuthor::OfflineAuthor(ValidationLimits limits, bool validate) : limits_(limits), validate_(validate) {}
OfflineAuthor::~OfflineAuthor() = default;

AuthorResult OfflineAuthor::author(const std::string& instruction, const RewardModelInfo& info) {
  AuthorResult r;
  r.author = "offline";
  auto parsed = offline::parse_instruction(instruction);
  auto refuse = [&](const std::string& why) {
    r.ok = false;
    r.suggestions = offline::nearest_phrasings(instruction);
    std::ostringstream m;
    m << "The offline author cannot write a reward for \"" << instruction << "\": " << why
      << ". It only covers a fixed vocabulary (see engine/reward/OFFLINE_VOCABULARY.md); use the LLM author for "
         "open-ended instructions. Nearest supported phrasings:";
    for (const auto& s : r.suggestions) m << "\n  - " << s;
    r.message = m.str();
    return r;
  };
  if (parsed.skills.empty()) return refuse("no supported motion was recognised");
  if (!parsed.unknown_words.empty()) {
    std::string w;
    for (const auto& u : parsed.unknown_words) w += (w.empty() ? "\"" : "\", \"") + u;
    return refuse("it does not understand " + w + "\"");
  }
  offline::TermSet ts;
  std::ostringstream prov;
  prov << "offline author; skills:";
  for (const auto& c : parsed.skills) {
    offline::terms_for(c, info, &ts);
    prov << " " << c.skill << "(" << c.side;
    if (!c.direction.empty()) prov << ", " << c.direction;
    if (c.degrees > 0) prov << ", " << c.degrees << " deg";
    if (c.speed > 0) prov << ", " << c.speed << " m/s";
    if (c.letter) prov << ", '" << c.letter << "'";
    prov << ") from \"" << c.phrase.substr(c.phrase.find_first_not_of(' ')) << "\";";
    if (!ts.error.empty()) return refuse(ts.error);
  }
  if (!ts.missing_parts.empty()) {
    std::string mp;
    for (const auto& p : ts.missing_parts) mp += (mp.empty() ? "" : ", ") + p;
    prov << " unavailable body parts in model " << info.name << ": " << mp << ";";
    if (ts.terms.empty())
      return refuse("model " + info.name + " has none of the body parts it needs (" + mp + ")");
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
  if (!ts.missing_parts.empty()) r.message = "some terms were left out: model " + info.name + " lacks " + r.provenance.substr(r.provenance.find("unavailable"));
  return r;
}

}  // namespace grove::reward
