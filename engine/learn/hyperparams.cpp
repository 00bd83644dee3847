#include "engine/learn/hyperparams.h"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace grove::learn {
namespace {

// Shortest decimal that parses back to the same double.
std::string format_double(double v) {
  char buf[64];
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

class Writer {
 public:
  KeyValues kv;
  std::string prefix;
  template <class S> void section(const char* k, S& sub) {
    Writer w;
    w.prefix = prefix + k + ".";
    sub.visit(w);
    kv.insert(w.kv.begin(), w.kv.end());
  }
  void field(const char* k, double& v, const char*) { kv[prefix + k] = format_double(v); }
  void field(const char* k, int& v, const char*) { kv[prefix + k] = std::to_string(v); }
  void field(const char* k, int64_t& v, const char*) { kv[prefix + k] = std::to_string(v); }
  void field(const char* k, bool& v, const char*) { kv[prefix + k] = v ? "true" : "false"; }
  void field(const char* k, std::string& v, const char*) { kv[prefix + k] = v; }
  void field(const char* k, std::vector<int>& v, const char*) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + std::to_string(v[i]);
    kv[prefix + k] = s;
  }
};

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

template <class T>
bool parse_int(const std::string& s0, T& out) {
  std::string s = trim(s0);
  auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && !s.empty();
}

class Reader {
 public:
  explicit Reader(const KeyValues& kv, std::map<std::string, bool>* used, std::string* errors,
                  std::string prefix = "")
      : kv_(kv), used_(*used), errors_(*errors), prefix_(std::move(prefix)) {}
  template <class S> void section(const char* k, S& sub) {
    Reader r(kv_, &used_, &errors_, prefix_ + k + ".");
    sub.visit(r);
  }

  void field(const char* k, double& v, const char*) {
    const std::string* s = find(k);
    if (!s) return;
    std::string t = trim(*s);
    char* end = nullptr;
    double d = std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size()) return bad(k, *s, "a number");
    v = d;
  }
  void field(const char* k, int& v, const char*) {
    const std::string* s = find(k);
    if (!s) return;
    int x;
    if (!parse_int(*s, x)) return bad(k, *s, "an integer");
    v = x;
  }
  void field(const char* k, int64_t& v, const char*) {
    const std::string* s = find(k);
    if (!s) return;
    int64_t x;
    if (!parse_int(*s, x)) return bad(k, *s, "an integer");
    v = x;
  }
  void field(const char* k, bool& v, const char*) {
    const std::string* s = find(k);
    if (!s) return;
    std::string t = trim(*s);
    if (t == "true" || t == "1") v = true;
    else if (t == "false" || t == "0") v = false;
    else bad(k, *s, "true or false");
  }
  void field(const char* k, std::string& v, const char*) {
    if (const std::string* s = find(k)) v = *s;
  }
  void field(const char* k, std::vector<int>& v, const char*) {
    const std::string* s = find(k);
    if (!s) return;
    std::vector<int> out;
    std::string t = trim(*s);
    // Accept "400,200,100" and "[400, 200, 100]".
    if (!t.empty() && t.front() == '[') t = t.substr(1);
    if (!t.empty() && t.back() == ']') t.pop_back();
    std::stringstream ss(t);
    std::string item;
    while (std::getline(ss, item, ',')) {
      if (trim(item).empty()) continue;
      int x;
      if (!parse_int(item, x) || x <= 0) return bad(k, *s, "a list of positive integers");
      out.push_back(x);
    }
    v = out;
  }

 private:
  const std::string* find(const char* k) {
    key_ = prefix_ + k;
    auto it = kv_.find(key_);
    if (it == kv_.end()) return nullptr;
    used_[key_] = true;
    return &it->second;
  }
  void bad(const char*, const std::string& s, const char* what) {
    errors_ += key_ + ": '" + s + "' is not " + what + "\n";
  }
  const KeyValues& kv_;
  std::map<std::string, bool>& used_;
  std::string& errors_;
  std::string prefix_;
  std::string key_;
};

}  // namespace

std::vector<int> default_hidden_for_model(const std::string& model_name) {
  std::string m;
  for (char c : model_name) m += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (m.rfind("humanoid", 0) == 0) return {400, 200, 100};
  return {256, 128, 64};
}

template <class C>
KeyValues to_kv(const C& config) {
  C copy = config;  // visit() takes non-const refs
  Writer w;
  copy.visit(w);
  return w.kv;
}

template <class C>
bool from_kv(C& config, const KeyValues& kv, std::string* error) {
  C tmp = config;
  std::map<std::string, bool> used;
  std::string errors;
  Reader r(kv, &used, &errors);
  tmp.visit(r);
  for (const auto& [k, v] : kv)
    if (!used.count(k)) errors += k + ": unknown key\n";
  // Valid fields apply even when others are bad; the caller decides whether to stop.
  config = tmp;
  if (error) *error = errors;
  return errors.empty();
}

template KeyValues to_kv(const NetworkConfig&);
template KeyValues to_kv(const PpoConfig&);
template KeyValues to_kv(const SacConfig&);
template KeyValues to_kv(const DqnConfig&);
template bool from_kv(NetworkConfig&, const KeyValues&, std::string*);
template bool from_kv(PpoConfig&, const KeyValues&, std::string*);
template bool from_kv(SacConfig&, const KeyValues&, std::string*);
template bool from_kv(DqnConfig&, const KeyValues&, std::string*);

}  // namespace grove::learn
