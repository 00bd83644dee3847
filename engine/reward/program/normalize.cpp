#include "engine/reward/program/normalize.h"

#include "engine/model/body_state.h"
#include "engine/reward/program/python_text.h"
#include "engine/reward/program/source_limits.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <regex>
#include <sstream>

namespace grove::reward {

namespace {

using namespace python_text;

// Continuation lines a `def` header or a body-name list may span. Together with the
// source limits (source_limits.h) they bound the re-scans below: no input makes the
// normaliser quadratic in the number of lines.
constexpr size_t kMaxHeaderLines = 40;
constexpr size_t kMaxListLines = 200;

bool is_input(const std::string& n) {
  for (const char* k : kRewardInputs)
    if (n == k) return true;
  return false;
}

std::string inputs_list() {
  std::string s;
  for (const char* k : kRewardInputs) s += (s.empty() ? "" : ", ") + std::string(k);
  return s;
}

class Normalizer {
 public:
  Normalizer(const RewardModelInfo& info, NormalizeResult* r) : info_(info), r_(r) {}

  void record(int line, const char* rule, const std::string& before, const std::string& after) {
    r_->rewrites.push_back({line, rule, before, after});
  }
  bool fail(int line, const std::string& msg) {
    r_->ok = false;
    r_->error_line = line;
    r_->error = (line > 0 ? "line " + std::to_string(line) + ": " : std::string()) + msg;
    return false;
  }

  bool run(const std::string& src);

 private:
  bool rewrite_line(Line& l, bool in_entry);
  bool rewrite_norm(std::string& code, int line);
  bool fix_header(size_t def_idx);
  void fix_returns(size_t begin, size_t end);
  void strip_trailing_commas();

  const RewardModelInfo& info_;
  NormalizeResult* r_;
  std::vector<Line> lines_;
};

bool Normalizer::run(const std::string& src_in) {
  // Lines, CRLF and tabs.
  std::string src;
  for (char c : src_in)
    if (c != '\r') src += c;
  {
    std::istringstream in(src);
    std::string s;
    int n = 0;
    while (std::getline(in, s)) {
      ++n;
      if (s.find('\t') != std::string::npos) {
        std::string t;
        for (char c : s) t += (c == '\t') ? std::string("    ") : std::string(1, c);
        record(n, "tabs", s, t);
        s = t;
      }
      lines_.push_back({n, s, false});
    }
  }
  mark_strings(lines_);
  // Dedent the whole snippet.
  int common = 1 << 20;
  for (const auto& l : lines_)
    if (!l.in_string && !trim(l.text).empty()) common = std::min(common, indent_of(l.text));
  if (common > 0 && common < (1 << 20)) {
    for (auto& l : lines_)
      if (static_cast<int>(l.text.size()) >= common && indent_of(l.text) >= common) l.text = l.text.substr(common);
      else if (!l.in_string) l.text = trim(l.text);
    record(1, "dedent", std::to_string(common) + " leading spaces", "column 0");
  }
  // Top level: imports, decorators, name lists, defs; anything else is an error.
  std::vector<size_t> defs;
  std::vector<Line> kept;
  for (size_t i = 0; i < lines_.size(); ++i) {
    Line l = lines_[i];
    if (l.in_string || trim(l.text).empty() || indent_of(l.text) > 0) {
      kept.push_back(l);
      continue;
    }
    std::string t = trim(l.text);
    if (t[0] == '#') { kept.push_back(l); continue; }
    if (t.rfind("import ", 0) == 0 || t.rfind("from ", 0) == 0) {
      record(l.orig, "import", t, "");
      continue;
    }
    if (t[0] == '@') {
      record(l.orig, "decorator", t, "");
      continue;
    }
    static const std::regex list_re(R"(^([A-Za-z_]\w*)\s*(:[^=]*)?=\s*[\[\(])");
    std::smatch m;
    if (std::regex_search(t, m, list_re)) {
      std::string name = m[1];
      std::string up = name;
      for (auto& c : up) c = static_cast<char>(std::toupper(c));
      if (up.find("NAMES") != std::string::npos || up.find("BONE") != std::string::npos ||
          up.find("ORDER") != std::string::npos) {
        // Swallow the list up to its closing bracket.
        std::string acc = t;
        size_t j = i;
        while (!balanced(acc) && j + 1 < lines_.size()) {
          if (j - i >= kMaxListLines)
            return fail(l.orig, "the list `" + name + "` does not close within " + std::to_string(kMaxListLines) +
                                    " lines");
          acc += "\n" + lines_[++j].text;
        }
        record(l.orig, "body-name-list", name + " = [...] (" + std::to_string(j - i + 1) + " lines)",
               "removed; indices come from the loaded model");
        i = j;
        continue;
      }
    }
    if (t.rfind("def ", 0) == 0) {
      defs.push_back(kept.size());
      kept.push_back(l);
      // A multi-line header: keep its continuation lines (e.g. `) -> Tuple[...]:` at column 0).
      std::string acc;
      std::string code, comment;
      split_comment(l.text, &code, &comment);
      acc = code;
      const size_t def_line = i;
      while (!balanced(acc) && i + 1 < lines_.size()) {
        if (i - def_line >= kMaxHeaderLines)
          return fail(l.orig, "the `def` header does not close within " + std::to_string(kMaxHeaderLines) +
                                  " lines (an unbalanced bracket?)");
        kept.push_back(lines_[++i]);
        split_comment(lines_[i].text, &code, &comment);
        acc += " " + code;
      }
      continue;
    }
    if (t.rfind("\"\"\"", 0) == 0 || t.rfind("'''", 0) == 0 || t[0] == '"' || t[0] == '\'') {
      // A module docstring: keep as comment-free removal.
      record(l.orig, "import", t.substr(0, 40), "");
      // Skip the continuation lines of this string.
      while (i + 1 < lines_.size() && lines_[i + 1].in_string) ++i;
      continue;
    }
    return fail(l.orig, "top-level statement `" + t +
                            "` is not supported: a reward program is one or more `def` blocks "
                            "(move constants into the reward function)");
  }
  lines_ = kept;
  if (defs.empty()) return fail(0, "no `def` found: the reward must be a Python/TorchScript function");
  // Choose the entry function.
  auto def_name = [&](size_t idx) {
    static const std::regex re(R"(^def\s+([A-Za-z_]\w*))");
    std::smatch m;
    std::string t = lines_[idx].text;
    return std::regex_search(t, m, re) ? std::string(m[1]) : std::string();
  };
  size_t entry = defs.back();
  for (size_t d : defs)
    if (def_name(d).find("reward") != std::string::npos) entry = d;
  r_->entry = def_name(entry);
  if (r_->entry.empty()) return fail(lines_[entry].orig, "cannot read the function name");
  if (defs.size() > 1)
    record(lines_[entry].orig, "entry", std::to_string(defs.size()) + " functions",
           "entry is `" + r_->entry + "`");
  size_t entry_end = lines_.size();
  for (size_t d : defs)
    if (d > entry) { entry_end = d; break; }
  // Line rewrites everywhere; self only inside the entry.
  for (size_t i = 0; i < lines_.size(); ++i) {
    if (lines_[i].in_string) continue;
    if (!rewrite_line(lines_[i], i > entry && i < entry_end)) return false;
  }
  strip_trailing_commas();
  if (!fix_header(entry)) return false;
  // fix_header may remove continuation lines: recompute the entry end.
  entry_end = lines_.size();
  for (size_t i = entry + 1; i < lines_.size(); ++i)
    if (!lines_[i].in_string && !trim(lines_[i].text).empty() && indent_of(lines_[i].text) == 0 &&
        lines_[i].text.rfind("def ", 0) == 0) { entry_end = i; break; }
  fix_returns(entry + 1, entry_end);
  // Assemble.
  std::ostringstream o;
  for (const auto& l : lines_) {
    o << l.text << "\n";
    r_->line_map.push_back(l.orig);
  }
  r_->source = o.str();
  r_->ok = true;
  return true;
}

bool Normalizer::rewrite_line(Line& l, bool in_entry) {
  std::string code, comment;
  split_comment(l.text, &code, &comment);
  const std::string before = code;
  auto apply = [&](const std::regex& re, const char* rule,
                   const std::function<std::string(const std::smatch&)>& fn) -> bool {
    std::string out;
    auto begin = std::sregex_iterator(code.begin(), code.end(), re);
    auto endit = std::sregex_iterator();
    if (begin == endit) return true;
    size_t last = 0;
    for (auto it = begin; it != endit; ++it) {
      const std::smatch& m = *it;
      std::string rep = fn(m);
      if (!r_->error.empty()) return false;
      out += code.substr(last, m.position(0) - last) + rep;
      last = m.position(0) + m.length(0);
      record(l.orig, rule, m.str(0), rep);
    }
    out += code.substr(last);
    code = out;
    return true;
  };
  const int B = static_cast<int>(info_.body_names.size());
  // state_embeds slices.
  static const std::regex se_slice(
      R"re((?:self\.)?infos\s*\[\s*["']state_embeds["']\s*\]\s*\[\s*:\s*,\s*(?::\s*(\d+)|:)?\s*,\s*(\d*)\s*:\s*(\d+)\s*\])re");
  if (!apply(se_slice, "state-embeds", [&](const std::smatch& m) {
        int a = m[2].str().empty() ? 0 : std::stoi(m[2]);
        int b = std::stoi(m[3]);
        std::string name;
        namespace bs = model::body_state;
        if (a == bs::kPos && b == bs::kQuat) name = "body_pos";
        else if (a == bs::kQuat && b == bs::kLinVel) name = "body_rot";
        else if (a == bs::kLinVel && b == bs::kAngVel) name = "body_vel";
        else if (a == bs::kAngVel && b == bs::kWidth) name = "body_ang_vel";
        else {
          return std::string("torch.cat([body_pos, body_rot, body_vel, body_ang_vel], dim=2)[:, :, ") +
                 std::to_string(a) + ":" + std::to_string(b) + "]";
        }
        if (m[1].matched && std::stoi(m[1]) < B) name += "[:, :" + m[1].str() + "]";
        return name;
      }))
    return false;
  static const std::regex se_any(R"re((?:self\.)?infos\s*\[\s*["']state_embeds["']\s*\])re");
  if (!apply(se_any, "state-embeds", [&](const std::smatch&) {
        return std::string("torch.cat([body_pos, body_rot, body_vel, body_ang_vel], dim=2)");
      }))
    return false;
  // self.X
  static const std::regex self_attr(R"(\bself\.([A-Za-z_]\w*))");
  if (!apply(self_attr, "self-attr", [&](const std::smatch& m) {
        std::string a = m[1];
        static const std::pair<const char*, const char*> table[] = {
            {"_rigid_body_pos", "body_pos"}, {"_rigid_body_rot", "body_rot"},
            {"_rigid_body_vel", "body_vel"}, {"_rigid_body_ang_vel", "body_ang_vel"},
            {"rigid_body_pos", "body_pos"},  {"rigid_body_rot", "body_rot"},
            {"rigid_body_vel", "body_vel"},  {"rigid_body_ang_vel", "body_ang_vel"},
            {"_dof_pos", "dof_pos"},         {"_dof_vel", "dof_vel"},
            {"progress_buf", "progress"},    {"_progress", "progress"},
            {"contact_buf", "contacts"},     {"_contacts", "contacts"},
            {"device", "body_pos.device"}};
        if (is_input(a)) return a;
        for (const auto& p : table)
          if (a == p.first) return std::string(p.second);
        fail(l.orig, "`self." + a + "` is not a reward input; the inputs are: " + inputs_list());
        return std::string();
      }))
    return false;
  // NAMES.index("body")
  static const std::regex idx_re(R"re(\b([A-Za-z_]\w*)\.index\(\s*["']([^"']+)["']\s*\))re");
  if (!apply(idx_re, "name-index", [&](const std::smatch& m) {
        std::string list = m[1], up = list;
        for (auto& c : up) c = static_cast<char>(std::toupper(c));
        if (up.find("NAME") == std::string::npos && up.find("BONE") == std::string::npos &&
            up.find("BODY") == std::string::npos && up.find("BODIES") == std::string::npos)
          return m.str(0);
        int i = info_.body_index(m[2]);
        if (i < 0) {
          std::string names;
          for (const auto& n : info_.body_names) names += (names.empty() ? "" : ", ") + n;
          fail(l.orig, "body \"" + m[2].str() + "\" is not in model " + info_.name + "; bodies: " + names);
          return std::string();
        }
        return std::to_string(i);
      }))
    return false;
  // Constants and typing prefixes.
  static const std::regex const_re(R"(\b(?:math|np|numpy)\.(pi|e|inf|tau)\b)");
  if (!apply(const_re, "constant", [&](const std::smatch& m) {
        std::string c = m[1];
        if (c == "pi") return std::string("3.141592653589793");
        if (c == "tau") return std::string("6.283185307179586");
        if (c == "e") return std::string("2.718281828459045");
        return std::string("float(\"inf\")");
      }))
    return false;
  static const std::regex typing_re(R"(\btyping\.(Tuple|Dict|List|Optional)\b)");
  if (!apply(typing_re, "typing", [&](const std::smatch& m) { return m[1].str(); })) return false;
  // device strings.
  static const std::regex dev_re(R"re(device\s*=\s*(?:torch\.device\()?\s*["'](?:cuda|cpu)(?::\d+)?["']\s*\)?)re");
  if (!apply(dev_re, "device", [&](const std::smatch&) { return std::string("device=body_pos.device"); }))
    return false;
  // torch.norm with dim.
  if (!rewrite_norm(code, l.orig)) return false;
  if (in_entry && code.find("self.") != std::string::npos)
    return fail(l.orig, "`self` is not available in a reward program; the inputs are: " + inputs_list());
  (void)before;
  l.text = code + comment;
  return true;
}

bool Normalizer::rewrite_norm(std::string& code, int line) {
  static const std::regex alias(R"(\btorch\.linalg\.(?:vector_)?norm\()");
  {
    std::smatch m;
    std::string s = code;
    std::string out;
    bool any = false;
    while (std::regex_search(s, m, alias)) {
      out += m.prefix().str() + "torch.norm(";
      record(line, "norm", m.str(0), "torch.norm(");
      s = m.suffix();
      any = true;
    }
    if (any) code = out + s;
  }
  // Each torch.norm( or .norm( call with a dim keyword and no p: insert p=2.
  size_t pos = 0;
  while ((pos = code.find("norm(", pos)) != std::string::npos) {
    bool method = pos > 0 && code[pos - 1] == '.';
    if (!method || (pos >= 1 && pos > 0 && std::isalnum(static_cast<unsigned char>(code[pos - 1])))) {
      pos += 5;
      continue;
    }
    bool torch_fn = pos >= 6 && code.compare(pos - 6, 6, "torch.") == 0;
    size_t open = pos + 4;
    size_t close = match_paren(code, open);
    if (close == std::string::npos) break;  // spans lines: leave to the compiler
    std::string inner = code.substr(open + 1, close - open - 1);
    auto args = split_args(inner);
    int positional = 0;
    bool has_dim = false, has_p = false;
    for (auto& a : args) {
      std::string t = trim(a);
      static const std::regex kw(R"(^([A-Za-z_]\w*)\s*=[^=])");
      std::smatch m;
      if (std::regex_search(t, m, kw)) {
        std::string k = m[1];
        if (k == "dim") has_dim = true;
        if (k == "p") has_p = true;
        if (k == "ord") {
          a = "p=" + trim(t.substr(t.find('=') + 1));
          has_p = true;
        }
      } else {
        ++positional;
      }
    }
    int base = torch_fn ? 1 : 0;  // torch.norm(x, ...) has the tensor as first positional
    if (has_dim && !has_p && positional <= base) {
      std::vector<std::string> out;
      for (size_t i = 0; i < args.size(); ++i) {
        if (static_cast<int>(i) == base) out.push_back("p=2");
        out.push_back(args[i]);
      }
      if (static_cast<int>(args.size()) <= base) out.push_back("p=2");
      std::string joined;
      for (auto& a : out) joined += (joined.empty() ? "" : ", ") + a;
      std::string before = code.substr(open + 1, close - open - 1);
      code = code.substr(0, open + 1) + joined + code.substr(close);
      record(line, "norm", "norm(" + before + ")", "norm(" + joined + ")");
      close = open + 1 + joined.size();
    }
    pos = close;
  }
  return true;
}

bool Normalizer::fix_header(size_t d) {
  // Collect the header up to the ':' at depth 0.
  std::string hdr;
  size_t j = d;
  size_t colon = std::string::npos;
  for (; j < lines_.size() && j - d < kMaxHeaderLines; ++j) {
    std::string code, comment;
    split_comment(lines_[j].text, &code, &comment);
    hdr += (j == d ? "" : " ") + code;
    // find ':' at depth 0 after the parameter list
    size_t open = hdr.find('(');
    if (open != std::string::npos) {
      size_t close = match_paren(hdr, open);
      if (close != std::string::npos) {
        colon = hdr.find(':', close);
        if (colon != std::string::npos) break;
      }
    }
  }
  if (colon == std::string::npos) return fail(lines_[d].orig, "cannot find the end of the `def` line");
  size_t open = hdr.find('(');
  size_t close = match_paren(hdr, open);
  std::string params = hdr.substr(open + 1, close - open - 1);
  for (const auto& p : split_args(params)) {
    std::string name = trim(p.substr(0, p.find_first_of(":=")));
    if (name.empty() || name == "self" || name == "*" || name == "/") continue;
    if (name[0] == '*') return fail(lines_[d].orig, "`" + name + "` parameters are not supported");
    if (!is_input(name))
      return fail(lines_[d].orig, "parameter `" + name + "` is not a reward input; the inputs are: " +
                                      inputs_list() + " (bound by name, any subset, any order)");
  }
  std::string rest = trim(hdr.substr(colon + 1));
  std::string canon = canonical_signature(r_->entry);
  std::string old = trim(hdr.substr(0, colon + 1));
  if (old != canon) record(lines_[d].orig, "signature", old, canon);
  lines_[d].text = canon + (rest.empty() ? "" : " " + rest);
  lines_.erase(lines_.begin() + static_cast<long>(d) + 1, lines_.begin() + static_cast<long>(j) + 1);
  return true;
}

// TorchScript's parser rejects `{"a": x,}` and `[a, b,\n]`: drop a comma right before a closer.
void Normalizer::strip_trailing_commas() {
  for (size_t i = 0; i < lines_.size(); ++i) {
    if (lines_[i].in_string) continue;
    std::string code, comment;
    split_comment(lines_[i].text, &code, &comment);
    // Same line: ", }" ", ]" ", )".
    static const std::regex same(R"(,\s*([\}\]]))");
    std::string fixed = std::regex_replace(code, same, "$1");
    if (fixed != code) {
      record(lines_[i].orig, "trailing-comma", trim(code), trim(fixed));
      code = fixed;
    }
    std::string t = trim(code);
    if (!t.empty() && t.back() == ',') {
      size_t j = i + 1;
      while (j < lines_.size() && (trim(lines_[j].text).empty() || trim(lines_[j].text)[0] == '#')) ++j;
      if (j < lines_.size() && !lines_[j].in_string) {
        std::string n = trim(lines_[j].text);
        if (!n.empty() && (n[0] == '}' || n[0] == ']' || n[0] == ')')) {
          size_t k = code.find_last_of(',');
          record(lines_[i].orig, "trailing-comma", t, trim(code.substr(0, k)));
          code = code.substr(0, k) + code.substr(k + 1);
        }
      }
    }
    lines_[i].text = code + comment;
  }
}

void Normalizer::fix_returns(size_t begin, size_t end) {
  // The one variable the function assigns a dict literal to, if exactly one.
  static const std::regex dict_assign(R"(^\s*([A-Za-z_]\w*)\s*(?::[^=]*)?=\s*\{)");
  std::vector<std::string> dicts;
  for (size_t i = begin; i < end; ++i) {
    std::smatch m;
    if (!lines_[i].in_string && std::regex_search(lines_[i].text, m, dict_assign)) {
      std::string n = m[1];
      if (std::find(dicts.begin(), dicts.end(), n) == dicts.end()) dicts.push_back(n);
    }
  }
  for (size_t i = begin; i < end; ++i) {
    if (lines_[i].in_string) continue;
    std::string code, comment;
    split_comment(lines_[i].text, &code, &comment);
    std::string t = trim(code);
    if (t.rfind("return", 0) != 0 || (t.size() > 6 && std::isalnum(static_cast<unsigned char>(t[6])))) continue;  // lint: not a body state
    std::string expr = trim(t.substr(6));
    if (expr.empty() || !balanced(expr)) continue;  // multi-line returns are left to the compiler
    std::string inner = expr;
    if (inner.front() == '(' && match_paren(inner, 0) == inner.size() - 1) inner = inner.substr(1, inner.size() - 2);
    if (has_top_level_comma(inner)) continue;
    std::string comp = dicts.size() == 1 ? dicts[0] : std::string("{}");
    std::string fixed = std::string(indent_of(code), ' ') + "return " + expr + ", " + comp;
    record(lines_[i].orig, "return-total-only", t,
           trim(fixed) + (dicts.size() == 1 ? "  (the dict built in the function)" : "  (no components)"));
    lines_[i].text = fixed + (comment.empty() ? "" : "  " + comment);
  }
}

}  // namespace

NormalizeResult normalize_reward_source(const std::string& source, const RewardModelInfo& info) {
  NormalizeResult r;
  // Bounded input first: everything below scans lines with regexes and re-scans headers.
  SourceCheck limits = check_source_limits(source);
  if (!limits.ok) {
    r.error = limits.error;
    r.error_line = limits.line;
    return r;
  }
  Normalizer n(info, &r);
  if (!n.run(source)) {
    r.ok = false;
    r.source.clear();
  }
  return r;
}

namespace {
// The number of a "line N" reference; 0 when it has more digits than any line count (the
// error text quotes untrusted source: std::stoi threw out_of_range on "line 99999999999").
int line_number(const std::string& digits) {
  if (digits.empty() || digits.size() > 9) return 0;
  return std::stoi(digits);
}
}  // namespace

std::string NormalizeResult::map_error(const std::string& e) const {
  static const std::regex re(R"(\bline (\d+))");
  std::string out;
  std::smatch m;
  std::string s = e;
  while (std::regex_search(s, m, re)) {
    int n = line_number(m[1]);
    out += m.prefix().str();
    if (n >= 1 && n <= static_cast<int>(line_map.size()) && line_map[n - 1] > 0 && line_map[n - 1] != n)
      out += "line " + std::to_string(line_map[n - 1]) + " (normalised line " + std::to_string(n) + ")";
    else
      out += m.str(0);
    s = m.suffix();
  }
  return out + s;
}

int NormalizeResult::first_error_line(const std::string& e) const {
  static const std::regex re(R"(\bline (\d+))");
  std::smatch m;
  if (!std::regex_search(e, m, re)) return 0;
  int n = line_number(m[1]);
  if (n >= 1 && n <= static_cast<int>(line_map.size())) return line_map[n - 1];
  return 0;
}

std::string NormalizeResult::rewrites_text() const {
  std::ostringstream o;
  for (const auto& w : rewrites)
    o << "line " << w.line << " [" << w.rule << "] " << w.before << " -> " << (w.after.empty() ? "(removed)" : w.after)
      << "\n";
  return o.str();
}

}  // namespace grove::reward
