#include "engine/reward/code_writer.h"

#include <cstdio>
#include <set>
#include <sstream>

#include "engine/reward/offline_vocabulary.h"

namespace grove::reward::offline {

std::string write_program(const std::string& instruction, const TermSet& ts, const RewardModelInfo& info) {
  std::ostringstream o;
  std::string safe;
  for (char c : instruction) safe += (c == '"' || c == '\\' || c == '\n') ? ' ' : c;
  o << "@torch.jit.script\n";
  o << "def compute_reward(body_pos: torch.Tensor, body_rot: torch.Tensor, body_vel: torch.Tensor,\n"
       "                   body_ang_vel: torch.Tensor, dof_pos: torch.Tensor, dof_vel: torch.Tensor,\n"
       "                   contacts: torch.Tensor, progress: torch.Tensor) -> Tuple[torch.Tensor, Dict[str, torch.Tensor]]:\n";
  o << "    \"\"\"Reward for: " << safe << " (offline author, model " << info.name << ").\"\"\"\n";
  // Body extraction, in model order.
  std::set<std::string> parts;
  for (const auto& t : ts.terms) parts.insert(t.parts.begin(), t.parts.end());
  o << "    # Bodies used (index in the model body order)\n";
  for (const auto& pt : part_table()) {
    if (!parts.count(pt.part)) continue;
    int i = resolve_part(info, pt.part);
    o << "    " << pt.part << "_pos = body_pos[:, " << i << ", :]  # " << info.body_names[i] << "\n";
    o << "    " << pt.part << "_vel = body_vel[:, " << i << ", :]\n";
  }
  if (!ts.constants.empty()) {
    o << "\n    # Targets\n";
    for (const auto& c : ts.constants) o << "    " << c << "\n";
  }
  std::set<std::string> temps, setups;
  std::vector<std::string> names;
  for (const auto& t : ts.terms) {
    o << "\n    # " << t.comment << "\n";
    for (const auto& s : t.setup)
      if (setups.insert(s).second) o << "    " << s << "\n";
    std::string temp = t.temp_name;
    for (int k = 2; temps.count(temp); ++k) temp = t.temp_name + "_" + std::to_string(k);
    temps.insert(temp);
    char tb[32];
    std::snprintf(tb, sizeof tb, "%.3g", t.temperature);
    std::string tv = tb;
    if (tv.find_first_of(".e") == std::string::npos) tv += ".0";
    o << "    " << temp << " = " << tv << "\n";
    o << "    " << t.name << " = torch.exp(-(" << t.error << ") / " << temp << ")\n";
    names.push_back(t.name);
  }
  o << "\n    # Total: the mean of the exp-normalised components, in [0, 1]\n";
  o << "    total_reward = (";
  for (size_t i = 0; i < names.size(); ++i) o << (i ? " + " : "") << names[i];
  o << ") / " << names.size() << ".0\n";
  o << "    reward_components = {\n";
  for (size_t i = 0; i < names.size(); ++i)
    o << "        \"" << names[i] << "\": " << names[i] << (i + 1 < names.size() ? "," : "") << "\n";
  o << "    }\n";
  o << "    return total_reward, reward_components\n";
  return o.str();
}

}  // namespace grove::reward::offline
