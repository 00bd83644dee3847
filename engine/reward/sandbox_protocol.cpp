#include "engine/reward/sandbox_protocol.h"

#include <nlohmann/json.hpp>

namespace grove::reward {

using nlohmann::json;

std::string encode_request(const std::string& original, const NormalizeResult& norm, const env::StepBatch& b,
                           int repeats) {
  json j;
  j["original"] = original;
  j["source"] = norm.source;
  j["entry"] = norm.entry;
  j["line_map"] = norm.line_map;
  j["repeats"] = repeats;
  j["batch"] = {{"n", b.n},           {"bodies", b.bodies},     {"dofs", b.dofs},
                {"body_states", b.body_states}, {"dof_pos", b.dof_pos}, {"dof_vel", b.dof_vel},
                {"contacts", b.contacts}, {"progress", b.progress}};
  return j.dump();
}

bool decode_request(const std::string& text, std::string* original, NormalizeResult* norm, env::StepBatch* b,
                    int* repeats, std::string* error) {
  try {
    json j = json::parse(text);
    *original = j.at("original").get<std::string>();
    norm->source = j.at("source").get<std::string>();
    norm->entry = j.at("entry").get<std::string>();
    norm->line_map = j.at("line_map").get<std::vector<int>>();
    norm->ok = true;
    *repeats = j.value("repeats", 1);
    const json& jb = j.at("batch");
    b->n = jb.at("n");
    b->bodies = jb.at("bodies");
    b->dofs = jb.at("dofs");
    b->body_states = jb.at("body_states").get<std::vector<float>>();
    b->dof_pos = jb.at("dof_pos").get<std::vector<float>>();
    b->dof_vel = jb.at("dof_vel").get<std::vector<float>>();
    b->contacts = jb.at("contacts").get<std::vector<float>>();
    b->progress = jb.at("progress").get<std::vector<float>>();
    return true;
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
}

std::string encode_result(const ValidationResult& r) {
  json j{{"ok", r.ok},
         {"stage", r.stage},
         {"error", r.error},
         {"line", r.line},
         {"components", r.components},
         {"mean_total", r.mean_total},
         {"std_total", r.std_total},
         {"seconds_per_call", r.seconds_per_call},
         {"spread_score", r.spread_score}};
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

bool decode_result(const std::string& text, ValidationResult* r, std::string* error) {
  try {
    json j = json::parse(text);
    r->ok = j.at("ok");
    r->stage = j.at("stage");
    r->error = j.at("error");
    r->line = j.at("line");
    r->components = j.at("components").get<std::vector<std::string>>();
    r->mean_total = j.at("mean_total");
    r->std_total = j.at("std_total");
    r->seconds_per_call = j.at("seconds_per_call");
    r->spread_score = j.at("spread_score");
    return true;
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
}

}  // namespace grove::reward
