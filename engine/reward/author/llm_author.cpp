#include "engine/reward/author/llm_author.h"

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/reward/http_chat_client.h"
#include "engine/reward/author/prompt_builder.h"

namespace grove::reward {

using nlohmann::json;

std::string extract_code(const std::string& reply) {
  std::string best;
  size_t pos = 0;
  while ((pos = reply.find("```", pos)) != std::string::npos) {
    size_t eol = reply.find('\n', pos);
    if (eol == std::string::npos) break;
    std::string lang = reply.substr(pos + 3, eol - pos - 3);
    size_t end = reply.find("```", eol + 1);
    std::string block = reply.substr(eol + 1, end == std::string::npos ? std::string::npos : end - eol - 1);
    bool ok_lang = lang.empty() || lang.find("python") != std::string::npos || lang.find("py") != std::string::npos ||
                   lang.find("torch") != std::string::npos;
    if (ok_lang && block.find("def ") != std::string::npos && block.size() > best.size()) best = block;
    if (end == std::string::npos) break;
    pos = end + 3;
  }
  if (!best.empty()) return best;
  // Plain text: from the first decorator/def line to the end of its indented body.
  std::istringstream in(reply);
  std::string line, cur;
  bool inside = false;
  while (std::getline(in, line)) {
    bool starts = line.rfind("def ", 0) == 0 || line.rfind("@torch", 0) == 0;
    if (starts) {
      if (!inside) cur.clear();
      inside = true;
      cur += line + "\n";
    } else if (inside) {
      if (line.empty() || line[0] == ' ' || line[0] == '\t' || line[0] == ')') cur += line + "\n";
      else {
        if (cur.size() > best.size()) best = cur;
        inside = false;
      }
    }
  }
  if (inside && cur.size() > best.size()) best = cur;
  return best;
}

LlmAuthor::LlmAuthor(LlmConfig config) : cfg_(std::move(config)) {}
LlmAuthor::~LlmAuthor() = default;

namespace {
class Transcript {
 public:
  Transcript(const std::string& dir, const std::string& key_env) {
    const char* k = key_env.empty() ? nullptr : std::getenv(key_env.c_str());
    if (k) key_ = k;
    if (dir.empty()) return;
    std::filesystem::create_directories(dir);
    f_.open(dir + "/llm_transcript.jsonl", std::ios::app);
  }
  void write(json j) {
    if (!f_) return;
    j["time"] = static_cast<double>(std::time(nullptr));
    // Replies are redacted on receipt; this catches the key in anything else (and in
    // its JSON-escaped form), whatever its length.
    std::string s = redact_key(j.dump(-1, ' ', false, json::error_handler_t::replace), key_);
    if (!key_.empty()) s = redact_key(std::move(s), json(key_).dump().substr(1, json(key_).dump().size() - 2));
    f_ << s << "\n";
    f_.flush();
  }

 private:
  std::ofstream f_;
  std::string key_;
};
}  // namespace

AuthorResult LlmAuthor::author(const std::string& instruction, const RewardModelInfo& info) {
  AuthorResult r;
  r.author = "llm";
  Transcript tr(cfg_.run_dir, cfg_.api_key_env);
  Prompt prompt = build_reward_prompt(instruction, info);
  std::vector<ChatMessage> messages{{"system", prompt.system}, {"user", prompt.user}};
  tr.write({{"event", "prompt"}, {"instruction", instruction}, {"model", cfg_.model}, {"base_url", cfg_.base_url},
            {"temperature", cfg_.temperature}, {"samples", cfg_.samples}, {"max_rounds", cfg_.max_rounds},
            {"api_key_env", cfg_.api_key_env}, {"system", prompt.system}, {"user", prompt.user}});
  if (!sandbox_) {
    ValidationLimits lim;
    lim.timeout_s = cfg_.validation_timeout_s;
    sandbox_ = std::make_unique<RewardSandbox>(lim);
  }
  std::vector<std::string> all_errors;
  for (int round = 1; round <= std::max(1, cfg_.max_rounds); ++round) {
    std::vector<std::string> reports;
    std::string first_reply;
    int best = -1;
    double best_score = -1.0;
    std::vector<std::pair<std::string, ValidationResult>> valid;
    for (int s = 0; s < std::max(1, cfg_.samples); ++s) {
      auto log = [&](const std::string& kind, const std::string& detail) {
        tr.write({{"event", kind}, {"round", round}, {"sample", s}, {"detail", detail}});
      };
      ChatReply reply = chat_completion(cfg_, messages, (round - 1) * 1000 + s, log);
      if (!reply.ok) {
        std::string e = "request error: " + reply.error;
        reports.push_back(e);
        all_errors.push_back("round " + std::to_string(round) + " sample " + std::to_string(s + 1) + ": " + e);
        // Unavailable: gave up after retries, or refused us as a client (no key or a wrong one,
        // no such path or model). More samples and rounds would fail the same way.
        if (reply.retryable_failure || reply.status == 401 || reply.status == 403 || reply.status == 404) {
          r.message = "the LLM endpoint " + cfg_.base_url + " is unavailable: " + reply.error;
          r.unavailable = true;
          tr.write({{"event", "failed"}, {"round", round}, {"message", r.message}});
          return r;
        }
        continue;
      }
      if (first_reply.empty()) first_reply = reply.content;
      std::string code = extract_code(reply.content);
      tr.write({{"event", "extraction"}, {"round", round}, {"sample", s}, {"from_cache", reply.from_cache},
                {"code", code}});
      if (code.empty()) {
        std::string e = "the reply contains no code: put the reward function in one ```python ... ``` block";
        reports.push_back(e);
        all_errors.push_back("round " + std::to_string(round) + " sample " + std::to_string(s + 1) + ": " + e);
        continue;
      }
      ValidationResult v = sandbox_->validate(code, info);
      // The cache keeps only replies whose code validated; a cached one that no longer
      // does (stricter rules, a tampered entry) is removed.
      if (v.ok && !reply.from_cache) cache_store(cfg_, messages, (round - 1) * 1000 + s, reply.content);
      if (!v.ok && reply.from_cache) cache_drop(cfg_, messages, (round - 1) * 1000 + s);
      tr.write({{"event", "validation"}, {"round", round}, {"sample", s}, {"ok", v.ok}, {"stage", v.stage},
                {"error", v.error}, {"line", v.line}, {"rewrites", v.normalization.rewrites_text()},
                {"components", v.components}, {"spread_score", v.spread_score}});
      if (!v.ok) {
        reports.push_back(v.report());
        all_errors.push_back("round " + std::to_string(round) + " sample " + std::to_string(s + 1) + ": " +
                             v.stage + ": " + v.error);
        continue;
      }
      valid.push_back({code, v});
      if (v.spread_score > best_score) {
        best_score = v.spread_score;
        best = static_cast<int>(valid.size()) - 1;
      }
    }
    if (best >= 0) {
      r.ok = true;
      r.source = valid[best].first;
      r.validation = valid[best].second;
      std::ostringstream p;
      p << "llm author; " << cfg_.model << " at " << cfg_.base_url << "; round " << round << " of "
        << cfg_.max_rounds << "; " << valid.size() << " valid of " << cfg_.samples
        << " samples; chosen by spread score " << best_score;
      r.provenance = p.str();
      tr.write({{"event", "choice"}, {"round", round}, {"provenance", r.provenance}, {"source", r.source}});
      return r;
    }
    // Eureka: the first reply and every failure, verbatim, as the next message.
    if (!first_reply.empty()) messages.push_back({"assistant", first_reply});
    messages.push_back({"user", build_feedback(reports)});
    tr.write({{"event", "feedback"}, {"round", round}, {"message", messages.back().content}});
  }
  std::ostringstream m;
  m << "no usable reward after " << cfg_.max_rounds << " round(s) of " << cfg_.samples << " sample(s):";
  for (const auto& e : all_errors) m << "\n  " << e;
  r.message = m.str();
  tr.write({{"event", "failed"}, {"message", r.message}});
  return r;
}

}  // namespace grove::reward
