// Reading and writing visit()-described config structs (config_fields.h) from/to TOML.
//
// Reading promises: every key in a table must be a field or a sub-section
// (otherwise a ProjectError naming file:line, the dotted key and the nearest valid
// key); every value must have the field's type (integers are accepted where a
// float is expected); missing keys keep their defaults. Writing emits every field,
// so a saved project is complete and reloads to the same structs. A std::map<string, double>
// field is a table of numbers whose names are data, not schema.
// Include only from .cpp files of engine/project (toml++ is large).
#pragma once

#include <toml++/toml.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/project/config_fields.h"
#include "engine/project/project_error.h"

namespace grove::project {

// The closest candidate by edit distance, or "" if none is reasonably close.
std::string nearest_key(const std::string& key, const std::vector<std::string>& candidates);

// "file:line" of a node, or just "file".
std::string where(const std::string& file, const toml::node* node);

class TomlReader {
 public:
  TomlReader(const toml::table& table, std::string file, std::string prefix)
      : table_(table), file_(std::move(file)), prefix_(std::move(prefix)) {}

  template <class T>
  void field(const char* key, T& value, const char* /*doc*/) {
    known_.push_back(key);
    const toml::node* node = table_.get(key);
    if (!node) return;
    read_value(*node, key, value);
  }

  void field(const char* key, Choice choice, const char* doc) {
    field(key, *choice.value, doc);
    known_.push_back(key);
    const toml::node* node = table_.get(key);
    if (!node) return;
    for (const auto& a : choice.allowed)
      if (a == *choice.value) return;
    std::string list;
    for (const auto& a : choice.allowed) list += (list.empty() ? "" : ", ") + a;
    fail(node, key, "'" + *choice.value + "' is not one of: " + list);
  }

  template <class S>
  void section(const char* key, S& sub) {
    known_.push_back(key);
    const toml::node* node = table_.get(key);
    if (!node) {
      // Still walk it so nested sections stay at their defaults.
      return;
    }
    const toml::table* t = node->as_table();
    if (!t) fail(node, key, "expected a table ([" + dotted(key) + "])");
    TomlReader inner(*t, file_, dotted(key));
    sub.visit(inner);
    inner.reject_unknown();
  }

  // Errors for keys present in the table but not declared by visit().
  void reject_unknown() const {
    for (const auto& [k, node] : table_) {
      std::string key(k.str());
      bool ok = false;
      for (const auto& kk : known_) ok = ok || kk == key;
      if (ok) continue;
      std::string msg = where(file_, &node) + ": unknown key '" + dotted(key) + "'";
      std::string near = nearest_key(key, known_);
      if (!near.empty()) msg += " (did you mean '" + dotted(near) + "'?)";
      throw ProjectError(msg);
    }
  }

 private:
  std::string dotted(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

  [[noreturn]] void fail(const toml::node* node, const std::string& key, const std::string& what) const {
    throw ProjectError(where(file_, node) + ": " + dotted(key) + ": " + what);
  }

  static const char* type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string: return "a string";
      case toml::node_type::integer: return "an integer";
      case toml::node_type::floating_point: return "a float";
      case toml::node_type::boolean: return "a boolean";
      case toml::node_type::array: return "an array";
      case toml::node_type::table: return "a table";
      default: return "a date/time";
    }
  }

  void read_value(const toml::node& n, const char* key, bool& v) const {
    if (auto b = n.value_exact<bool>()) v = *b;
    else fail(&n, key, std::string("expected a boolean (true/false), got ") + type_name(n));
  }
  void read_value(const toml::node& n, const char* key, int64_t& v) const {
    if (auto i = n.value_exact<int64_t>()) v = *i;
    else fail(&n, key, std::string("expected an integer, got ") + type_name(n));
  }
  void read_value(const toml::node& n, const char* key, int& v) const {
    int64_t w = v;
    read_value(n, key, w);
    if (w < std::numeric_limits<int>::min() || w > std::numeric_limits<int>::max())
      fail(&n, key, "integer out of range");
    v = static_cast<int>(w);
  }
  void read_value(const toml::node& n, const char* key, double& v) const {
    if (auto d = n.value_exact<double>()) v = *d;
    else if (auto i = n.value_exact<int64_t>()) v = static_cast<double>(*i);
    else fail(&n, key, std::string("expected a number, got ") + type_name(n));
    if (!std::isfinite(v)) fail(&n, key, "must be finite");
  }
  void read_value(const toml::node& n, const char* key, std::string& v) const {
    if (auto s = n.value_exact<std::string>()) v = *s;
    else fail(&n, key, std::string("expected a string, got ") + type_name(n));
  }
  void read_value(const toml::node& n, const char* key, std::vector<std::string>& v) const {
    const toml::array* a = n.as_array();
    if (!a) fail(&n, key, std::string("expected an array of strings, got ") + type_name(n));
    v.clear();
    for (const auto& e : *a) {
      std::string s;
      read_value(e, key, s);
      v.push_back(s);
    }
  }
  void read_value(const toml::node& n, const char* key, std::vector<int>& v) const {
    const toml::array* a = n.as_array();
    if (!a) fail(&n, key, std::string("expected an array of integers, got ") + type_name(n));
    v.clear();
    for (const auto& e : *a) {
      int i = 0;
      read_value(e, key, i);
      v.push_back(i);
    }
  }
  void read_value(const toml::node& n, const char* key, std::vector<double>& v) const {
    const toml::array* a = n.as_array();
    if (!a) fail(&n, key, std::string("expected an array of numbers, got ") + type_name(n));
    v.clear();
    for (const auto& e : *a) {
      double d = 0;
      read_value(e, key, d);
      v.push_back(d);
    }
  }

  // A table of numbers: { name = weight, ... } (names are free; values finite).
  void read_value(const toml::node& n, const char* key, std::map<std::string, double>& v) const {
    const toml::table* t = n.as_table();
    if (!t) fail(&n, key, std::string("expected a table of numbers (name = number), got ") + type_name(n));
    v.clear();
    for (const auto& [k, e] : *t) {
      const std::string name(k.str());
      double d = 0;
      read_value(e, (std::string(key) + "." + name).c_str(), d);
      v[name] = d;
    }
  }

  const toml::table& table_;
  std::string file_;
  std::string prefix_;
  std::vector<std::string> known_;
};

class TomlWriter {
 public:
  explicit TomlWriter(toml::table& table) : table_(table) {}

  template <class T>
  void field(const char* key, const T& value, const char* /*doc*/) {
    put(key, value);
  }
  void field(const char* key, Choice choice, const char* /*doc*/) { put(key, *choice.value); }

  template <class S>
  void section(const char* key, S& sub) {
    toml::table t;
    TomlWriter inner(t);
    sub.visit(inner);
    table_.insert_or_assign(key, std::move(t));
  }

 private:
  void put(const char* key, bool v) { table_.insert_or_assign(key, v); }
  void put(const char* key, int v) { table_.insert_or_assign(key, static_cast<int64_t>(v)); }
  void put(const char* key, int64_t v) { table_.insert_or_assign(key, v); }
  void put(const char* key, double v) { table_.insert_or_assign(key, v); }
  void put(const char* key, const std::string& v) { table_.insert_or_assign(key, v); }
  void put(const char* key, const std::vector<std::string>& v) {
    toml::array a;
    for (const auto& s : v) a.push_back(s);
    table_.insert_or_assign(key, std::move(a));
  }
  void put(const char* key, const std::vector<int>& v) {
    toml::array a;
    for (int i : v) a.push_back(static_cast<int64_t>(i));
    table_.insert_or_assign(key, std::move(a));
  }
  void put(const char* key, const std::map<std::string, double>& v) {
    toml::table t;
    for (const auto& [k, d] : v) t.insert_or_assign(k, d);
    table_.insert_or_assign(key, std::move(t));
  }
  void put(const char* key, const std::vector<double>& v) {
    toml::array a;
    for (double d : v) a.push_back(d);
    table_.insert_or_assign(key, std::move(a));
  }

  toml::table& table_;
};

}  // namespace grove::project
