#include "engine/reward/program/sandbox_protocol.h"

#include <nlohmann/json.hpp>

#include "engine/model/body_state.h"

namespace grove::reward {

using nlohmann::json;

namespace {

// Invalid UTF-8 in a program's text or messages must not make a message unencodable.
std::string dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

json info_json(const RewardModelInfo& i) {
  return {{"name", i.name},           {"body_names", i.body_names}, {"body_parents", i.body_parents},
          {"rest_pos", i.rest_pos},   {"dof_names", i.dof_names},   {"dof_range", i.dof_range}};
}
RewardModelInfo info_from(const json& j) {
  RewardModelInfo i;
  i.name = j.at("name").get<std::string>();
  i.body_names = j.at("body_names").get<std::vector<std::string>>();
  i.body_parents = j.at("body_parents").get<std::vector<int>>();
  i.rest_pos = j.at("rest_pos").get<std::vector<std::array<double, 3>>>();
  i.dof_names = j.at("dof_names").get<std::vector<std::string>>();
  i.dof_range = j.at("dof_range").get<std::vector<std::array<double, 2>>>();
  return i;
}

json norm_json(const NormalizeResult& n) {
  json rw = json::array();
  for (const auto& w : n.rewrites) rw.push_back({w.line, w.rule, w.before, w.after});
  return {{"ok", n.ok},         {"error", n.error},       {"error_line", n.error_line}, {"source", n.source},
          {"entry", n.entry},   {"line_map", n.line_map}, {"rewrites", rw}};
}
NormalizeResult norm_from(const json& j) {
  NormalizeResult n;
  n.ok = j.at("ok");
  n.error = j.at("error");
  n.error_line = j.at("error_line");
  n.source = j.at("source");
  n.entry = j.at("entry");
  n.line_map = j.at("line_map").get<std::vector<int>>();
  for (const auto& w : j.at("rewrites")) n.rewrites.push_back({w.at(0), w.at(1), w.at(2), w.at(3)});
  return n;
}

// Every reply decoder: parse, read the shared status fields, then `rest`; a malformed reply
// is an error message, never an exception.
template <class R, class Rest>
bool decode_reply(const std::string& text, R* r, std::string* error, Rest rest) {
  try {
    json j = json::parse(text);
    r->ok = j.at("ok");
    r->stage = j.at("stage");
    r->error = j.at("error");
    r->line = j.at("line");
    rest(j, r);
    return true;
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
}

}  // namespace

std::string encode_validate(const std::string& original, const RewardModelInfo& info, const env::StepBatch& b,
                            int repeats, bool check_ops) {
  json j{{"op", "validate"}, {"original", original}, {"info", info_json(info)}, {"repeats", repeats},
         {"check_ops", check_ops}};
  j["batch"] = {{"n", b.n},           {"bodies", b.bodies},     {"dofs", b.dofs},
                {"body_states", b.body_states}, {"dof_pos", b.dof_pos}, {"dof_vel", b.dof_vel},
                {"contacts", b.contacts}, {"progress", b.progress}};
  return dump(j);
}

std::string encode_load(const std::string& original, const RewardModelInfo& info, bool check_ops) {
  return dump({{"op", "load"}, {"original", original}, {"info", info_json(info)}, {"check_ops", check_ops}});
}

std::string encode_eval(int n, int bodies, int dofs, size_t bytes) {
  return dump({{"op", "eval"}, {"n", n}, {"bodies", bodies}, {"dofs", dofs}, {"bytes", bytes}});
}

bool decode_request(const std::string& text, SandboxRequest* r, std::string* error) {
  try {
    json j = json::parse(text);
    r->op = j.at("op").get<std::string>();
    if (r->op == "eval") {
      r->n = j.at("n");
      r->bodies = j.at("bodies");
      r->dofs = j.at("dofs");
      r->bytes = j.at("bytes");
      return true;
    }
    r->original = j.at("original").get<std::string>();
    r->info = info_from(j.at("info"));
    r->check_ops = j.value("check_ops", true);
    if (r->op == "load") return true;
    if (r->op != "validate") {
      *error = "unknown op '" + r->op + "'";
      return false;
    }
    r->repeats = j.value("repeats", 1);
    const json& jb = j.at("batch");
    r->batch.n = jb.at("n");
    r->batch.bodies = jb.at("bodies");
    r->batch.dofs = jb.at("dofs");
    r->batch.body_states = jb.at("body_states").get<std::vector<float>>();
    r->batch.dof_pos = jb.at("dof_pos").get<std::vector<float>>();
    r->batch.dof_vel = jb.at("dof_vel").get<std::vector<float>>();
    r->batch.contacts = jb.at("contacts").get<std::vector<float>>();
    r->batch.progress = jb.at("progress").get<std::vector<float>>();
    return true;
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
}

std::string encode_result(const ValidationResult& r) {
  return dump({{"ok", r.ok},
               {"stage", r.stage},
               {"error", r.error},
               {"line", r.line},
               {"components", r.components},
               {"mean_total", r.mean_total},
               {"std_total", r.std_total},
               {"seconds_per_call", r.seconds_per_call},
               {"spread_score", r.spread_score},
               {"normalization", norm_json(r.normalization)}});
}

bool decode_result(const std::string& text, ValidationResult* r, std::string* error) {
  return decode_reply(text, r, error, [](const json& j, ValidationResult* v) {
    v->components = j.at("components").get<std::vector<std::string>>();
    v->mean_total = j.at("mean_total");
    v->std_total = j.at("std_total");
    v->seconds_per_call = j.at("seconds_per_call");
    v->spread_score = j.at("spread_score");
    v->normalization = norm_from(j.at("normalization"));
  });
}

std::string encode_load_result(const LoadResult& r) {
  return dump({{"ok", r.ok}, {"stage", r.stage}, {"error", r.error}, {"line", r.line},
               {"normalization", norm_json(r.normalization)}});
}

bool decode_load_result(const std::string& text, LoadResult* r, std::string* error) {
  return decode_reply(text, r, error,
                      [](const json& j, LoadResult* v) { v->normalization = norm_from(j.at("normalization")); });
}

std::string encode_eval_result(const EvalResult& r) {
  return dump({{"ok", r.ok}, {"stage", r.stage}, {"error", r.error}, {"line", r.line}, {"names", r.names}});
}

bool decode_eval_result(const std::string& text, EvalResult* r, std::string* error) {
  return decode_reply(text, r, error,
                      [](const json& j, EvalResult* v) { v->names = j.at("names").get<std::vector<std::string>>(); });
}

ShmLayout ShmLayout::of(int n, int bodies, int dofs) {
  ShmLayout l;
  const size_t N = static_cast<size_t>(n), B = static_cast<size_t>(bodies), D = static_cast<size_t>(dofs);
  size_t at = 0;
  l.body_states = at;
  at += N * B * model::kBodyStateWidth;
  l.dof_pos = at;
  at += N * D;
  l.dof_vel = at;
  at += N * D;
  l.contacts = at;
  at += N * B;
  l.progress = at;
  at += N;
  l.total = at;
  at += N;
  l.components = at;
  at += N * kMaxComponents;
  l.floats = at;
  return l;
}

}  // namespace grove::reward
