#include "engine/reward/author/code_writer.h"

#include <cctype>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "engine/reward/author/offline_vocabulary.h"

namespace grove::reward::offline {

namespace {

bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Replaces whole identifiers `from` by `to` in `s`.
std::string rename(const std::string& s, const std::string& from, const std::string& to) {
  std::string out;
  for (size_t i = 0; i < s.size();) {
    if (s.compare(i, from.size(), from) == 0 && (i == 0 || !ident_char(s[i - 1])) &&
        (i + from.size() >= s.size() || !ident_char(s[i + from.size()]))) {
      out += to;
      i += from.size();
    } else {
      out += s[i++];
    }
  }
  return out;
}

std::string lhs(const std::string& line) { return line.substr(0, line.find(' ')); }

std::string number(double v) {
  char tb[32];
  std::snprintf(tb, sizeof tb, "%.3g", v);
  std::string s = tb;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

// A sequence: every name a step defines (constants, intermediates, components,
// temperatures) gets the step's prefix, so that two steps never share one.
TermSet prefix_steps(const TermSet& in) {
  TermSet out = in;
  if (in.steps <= 1) return out;
  for (int k = 0; k < in.steps; ++k) {
    const std::string pre = "step" + std::to_string(k + 1) + "_";
    std::set<std::string> names;
    for (size_t i = 0; i < in.constants.size(); ++i)
      if (in.constant_steps[i] == k) names.insert(lhs(in.constants[i]));
    for (const auto& t : in.terms)
      if (t.step == k)
        for (const auto& s : t.setup) names.insert(lhs(s));
    auto apply = [&](const std::string& s) {
      std::string r = s;
      for (const auto& n : names) r = rename(r, n, pre + n);
      return r;
    };
    for (size_t i = 0; i < out.constants.size(); ++i)
      if (out.constant_steps[i] == k) out.constants[i] = apply(in.constants[i]);
    for (auto& t : out.terms) {
      if (t.step != k) continue;
      for (auto& s : t.setup) s = apply(s);
      t.error = apply(t.error);
      t.name = pre + t.name;
      t.temp_name = pre + t.temp_name;
    }
  }
  return out;
}

}  // namespace

std::string write_program(const std::string& instruction, const TermSet& input, const RewardModelInfo& info) {
  const TermSet ts = prefix_steps(input);
  std::ostringstream o;
  std::string safe;
  for (char c : instruction) safe += (c == '"' || c == '\\' || c == '\n') ? ' ' : c;
  // Normal form (normalize.h): the canonical signature, no decorator, no imports.
  o << canonical_signature("compute_reward") << "\n";
  o << "    \"\"\"Reward for: " << safe << " (offline author, model " << info.name << ").\"\"\"\n";
  // Body extraction, in model order; orientation only for the parts whose terms read it.
  std::set<std::string> parts;
  std::string all_code;
  for (const auto& t : ts.terms) {
    parts.insert(t.parts.begin(), t.parts.end());
    all_code += t.error + "\n";
    for (const auto& s : t.setup) all_code += s + "\n";
  }
  o << "    # Bodies used (index in the model body order)\n";
  for (const auto& pt : part_table()) {
    if (!parts.count(pt.part)) continue;
    int i = resolve_part(info, pt.part);
    o << "    " << pt.part << "_pos = body_pos[:, " << i << ", :]  # " << info.body_names[i] << "\n";
    o << "    " << pt.part << "_vel = body_vel[:, " << i << ", :]\n";
    if (all_code.find(std::string(pt.part) + "_rot") != std::string::npos)
      o << "    " << pt.part << "_rot = body_rot[:, " << i << ", :]  # quaternion x y z w\n";
  }
  if (!ts.constants.empty()) {
    o << "\n    # Targets\n";
    for (const auto& c : ts.constants) o << "    " << c << "\n";
  }
  if (ts.steps > 1) {
    o << "\n    # Sequence of " << ts.steps << " steps: step k counts while (k-1)/" << ts.steps
      << " <= progress < k/" << ts.steps << "\n";
    for (int k = 0; k < ts.steps; ++k) {
      std::string lo = number(double(k) / ts.steps), hi = number(double(k + 1) / ts.steps);
      std::string cond = k == 0 ? "(progress < " + hi + ")"
                         : k + 1 == ts.steps ? "(progress >= " + lo + ")"
                                             : "((progress >= " + lo + ") & (progress < " + hi + "))";
      o << "    step" << k + 1 << "_active = " << cond << ".float()\n";
    }
  }
  std::set<std::string> temps, setups;
  std::map<int, std::vector<std::string>> names;  // step -> components
  std::vector<std::string> all;
  for (const auto& t : ts.terms) {
    o << "\n    # " << t.comment << (ts.steps > 1 ? " (step " + std::to_string(t.step + 1) + ")" : "") << "\n";
    for (const auto& s : t.setup)
      if (setups.insert(s).second) o << "    " << s << "\n";
    std::string temp = t.temp_name;
    for (int k = 2; temps.count(temp); ++k) temp = t.temp_name + "_" + std::to_string(k);
    temps.insert(temp);
    o << "    " << temp << " = " << number(t.temperature) << "\n";
    o << "    " << t.name << " = "
      << (ts.steps > 1 ? "step" + std::to_string(t.step + 1) + "_active * " : std::string())
      << "torch.exp(-(" << t.error << ") / " << temp << ")\n";
    names[t.step].push_back(t.name);
    all.push_back(t.name);
  }
  if (ts.steps > 1) {
    o << "\n    # Total: the mean of the active step's exp-normalised components, in [0, 1]\n";
    o << "    total_reward = ";
    bool first = true;
    for (const auto& [step, comps] : names) {
      o << (first ? "" : " + ") << "(";
      for (size_t i = 0; i < comps.size(); ++i) o << (i ? " + " : "") << comps[i];
      o << ") / " << comps.size() << ".0";
      first = false;
    }
    o << "\n";
  } else {
    o << "\n    # Total: the mean of the exp-normalised components, in [0, 1]\n";
    o << "    total_reward = (";
    for (size_t i = 0; i < all.size(); ++i) o << (i ? " + " : "") << all[i];
    o << ") / " << all.size() << ".0\n";
  }
  o << "    reward_components = {\n";
  for (size_t i = 0; i < all.size(); ++i)
    o << "        \"" << all[i] << "\": " << all[i] << (i + 1 < all.size() ? "," : "") << "\n";
  o << "    }\n";
  o << "    return total_reward, reward_components\n";
  return o.str();
}

}  // namespace grove::reward::offline
