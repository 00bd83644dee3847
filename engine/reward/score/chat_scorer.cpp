#include "engine/reward/score/chat_scorer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "engine/reward/http_chat_client.h"
#include "engine/reward/score/clip_preprocess.h"
#include "engine/reward/score/http_fetch.h"
#include "engine/reward/score/model_store.h"
#include "engine/model/body_state.h"

namespace fs = std::filesystem;

namespace grove::reward::score {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A number from a JSON value: 7, 7.5, "7", "7/10", "7 out of 10", {"score": 7}. The nesting
// of {"score": ...} is followed 4 deep at most: a reply nesting it 100,000 deep must not
// recurse that far.
bool to_number(const nlohmann::json& v, double* out, int depth = 0) {
  if (v.is_number()) {
    *out = v.get<double>();
    return true;
  }
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    char* end = nullptr;
    size_t i = s.find_first_of("-0123456789.");
    if (i == std::string::npos) return false;
    double d = std::strtod(s.c_str() + i, &end);
    if (end == s.c_str() + i) return false;
    *out = d;
    return true;
  }
  if (v.is_object() && v.contains("score") && depth < 4) return to_number(v["score"], out, depth + 1);
  return false;
}

// The first balanced {...} in text that parses as a JSON object, trying at most 32 opening
// braces: each try scans to the end in the worst case, so without the cap a reply of 20,000
// '{' took minutes (quadratic); answers put their object among the first few braces.
bool find_json_object(const std::string& text, nlohmann::json* out) {
  int tries = 0;
  for (size_t start = text.find('{'); start != std::string::npos && tries < 32;
       start = text.find('{', start + 1), ++tries) {
    int depth = 0, nest = 0;
    bool in_str = false, esc = false;
    for (size_t i = start; i < text.size(); ++i) {
      char c = text[i];
      if (in_str) {
        if (esc) esc = false;
        else if (c == '\\') esc = true;
        else if (c == '"') in_str = false;
        continue;
      }
      // Nesting ({ and [) past 64 is no rating: nlohmann's copies of such a value recurse.
      if (c == '{' || c == '[') {
        if (++nest > 64) break;
      } else if (c == '}' || c == ']') {
        --nest;
      }
      if (c == '"') in_str = true;
      else if (c == '{') ++depth;
      else if (c == '}' && --depth == 0) {
        nlohmann::json j = nlohmann::json::parse(text.substr(start, i - start + 1), nullptr, false);
        if (!j.is_discarded() && j.is_object()) {
          *out = j;
          return true;
        }
        break;
      }
    }
  }
  return false;
}

// "task completion: 7" style answers without JSON.
bool find_labelled(const std::string& lower_text, const std::vector<std::string>& labels, double* out) {
  for (const std::string& l : labels) {
    size_t p = lower_text.find(l);
    if (p == std::string::npos) continue;
    size_t i = lower_text.find_first_of("0123456789", p + l.size());
    if (i == std::string::npos || i > p + l.size() + 12) continue;
    *out = std::strtod(lower_text.c_str() + i, nullptr);
    return true;
  }
  return false;
}

const std::vector<std::string> kTaskKeys = {"task_completion", "task completion", "task", "completion", "semantic"};
const std::vector<std::string> kNatKeys = {"motion_naturalness", "motion naturalness", "naturalness", "natural"};
const std::vector<std::string> kPhysKeys = {"physics", "physical_realism", "physical realism", "physical"};

void set_field(ChatRating& r, double* field, double v) {
  if (!std::isfinite(v)) return;
  if (v < 0 || v > 10) {
    r.clamped = true;
    v = std::clamp(v, 0.0, 10.0);
  }
  *field = v;
  r.valid = true;
}

}  // namespace

double ChatRating::criterion(const std::string& name) const {
  if (name == "task") return task;
  if (name == "naturalness") return naturalness;
  if (name == "physics") return physics;
  double s = 0;
  int k = 0;
  for (double v : {task, naturalness, physics})
    if (std::isfinite(v)) {
      s += v;
      ++k;
    }
  return k ? s / k : NAN;
}

ChatRating parse_chat_rating(const std::string& content) {
  ChatRating r;
  nlohmann::json j;
  if (find_json_object(content, &j)) {
    // Keys compared case-insensitively; nested {"ratings": {...}} accepted.
    if (j.contains("ratings") && j["ratings"].is_object()) j = j["ratings"];
    std::map<std::string, nlohmann::json> keys;
    for (auto it = j.begin(); it != j.end(); ++it) keys[lower(it.key())] = it.value();
    auto pick = [&](const std::vector<std::string>& names, double* field) {
      for (const std::string& n : names) {
        std::string k = n;
        std::replace(k.begin(), k.end(), ' ', '_');
        for (const std::string& cand : {n, k}) {
          auto it = keys.find(cand);
          double v;
          if (it != keys.end() && to_number(it->second, &v)) {
            set_field(r, field, v);
            return;
          }
        }
      }
    };
    pick(kTaskKeys, &r.task);
    pick(kNatKeys, &r.naturalness);
    pick(kPhysKeys, &r.physics);
    for (const char* k : {"reason", "reasoning", "explanation", "rationale"})
      if (keys.count(k) && keys[k].is_string()) r.reason = keys[k].get<std::string>();
  }
  if (!r.valid) {
    const std::string lt = lower(content);
    double v;
    if (find_labelled(lt, {"task completion", "task_completion", "task"}, &v)) set_field(r, &r.task, v);
    if (find_labelled(lt, {"motion naturalness", "naturalness"}, &v)) set_field(r, &r.naturalness, v);
    if (find_labelled(lt, {"physics"}, &v)) set_field(r, &r.physics, v);
  }
  if (!r.valid) {
    const std::string lt = lower(content);
    for (const char* p : {"i can't", "i cannot", "i can not", "i'm sorry", "i am sorry", "unable to", "i won't",
                          "not able to", "as an ai"})
      if (lt.find(p) != std::string::npos) r.refused = true;
    r.error = r.refused ? "the model declined to rate" : "no ratings found in the answer";
  }
  return r;
}

std::string chat_rating_prompt(const std::string& instruction) {
  return "You are judging frames of a physics-simulated humanoid character. The instruction it was given is:\n\"" +
         instruction +
         "\"\n\nRate the motion shown in the frames on three criteria, each on a 0-10 scale:\n"
         "- task_completion: semantic fidelity, how faithfully the motion embodies the instruction's intent.\n"
         "- motion_naturalness: kinematic plausibility, smooth and continuous movement; penalise jarring "
         "transitions, unnatural accelerations and anatomically implausible configurations.\n"
         "- physics: physical realism; penalise floating, ground penetration and impossible joint relationships.\n\n"
         "Answer with only a JSON object: {\"task_completion\": <0-10>, \"motion_naturalness\": <0-10>, "
         "\"physics\": <0-10>, \"reason\": \"<one sentence>\"}";
}

std::string base64_encode(const std::vector<unsigned char>& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    uint32_t v = (in[i] << 16) | (in[i + 1] << 8) | in[i + 2];
    out += t[v >> 18];
    out += t[(v >> 12) & 63];
    out += t[(v >> 6) & 63];
    out += t[v & 63];
  }
  if (i < in.size()) {
    uint32_t v = in[i] << 16;
    if (i + 1 < in.size()) v |= in[i + 1] << 8;
    out += t[v >> 18];
    out += t[(v >> 12) & 63];
    out += i + 1 < in.size() ? t[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

ChatScorer::ChatScorer(FrameSource* frames, ChatScorerOptions options)
    : frames_(frames), options_(std::move(options)) {
  if (options_.views < 1) options_.views = 1;
}

ChatRating ChatScorer::rate(const std::vector<Image>& frames, const std::string& instruction) {
  const std::string prompt = chat_rating_prompt(instruction);
  nlohmann::json content = nlohmann::json::array();
  content.push_back({{"type", "text"}, {"text", prompt}});
  std::string key_material = options_.model + "\n" + prompt;
  for (const Image& img : frames) {
    std::vector<unsigned char> png = encode_png(downscale_to_fit(img, options_.max_image_side));
    key_material += sha256_hex(png.data(), png.size());
    content.push_back({{"type", "image_url"}, {"image_url", {{"url", "data:image/png;base64," + base64_encode(png)}}}});
  }
  const std::string key = sha256_hex(key_material.data(), key_material.size());
  fs::path cache_file;
  if (!options_.cache_dir.empty()) {
    cache_file = fs::path(options_.cache_dir) / (key + ".json");
    if (fs::exists(cache_file)) {
      std::ifstream in(cache_file);
      nlohmann::json c = nlohmann::json::parse(in, nullptr, false);
      if (c.is_object() && c.contains("content")) {
        ChatRating r = parse_chat_rating(c["content"].get<std::string>());
        r.cached = true;
        ++cache_hits_;
        return r;
      }
    }
  }
  nlohmann::json body = {{"model", options_.model},
                         {"temperature", 0},
                         {"messages", nlohmann::json::array({{{"role", "user"}, {"content", content}}})}};
  const std::string payload = body.dump();
  Headers headers;
  std::string api_key;
  if (const char* k = std::getenv(options_.api_key_env.c_str()); k && *k) {
    api_key = k;
    headers.emplace_back("Authorization", std::string("Bearer ") + k);
  }
  std::string url = options_.endpoint;
  while (!url.empty() && url.back() == '/') url.pop_back();
  url += "/chat/completions";

  ChatRating r;
  for (int attempt = 0; attempt <= std::max(0, options_.max_retries); ++attempt) {
    // Rate limit: space requests by min_interval_s.
    if (any_request_ && options_.min_interval_s > 0) {
      auto next = last_request_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(options_.min_interval_s));
      std::this_thread::sleep_until(next);
    }
    last_request_ = std::chrono::steady_clock::now();
    any_request_ = true;
    ++requests_;
    HttpResponse resp;
    try {
      resp = http_post(url, payload, "application/json", headers, options_.timeout_s);
    } catch (const std::exception& e) {
      resp.error = e.what();
    }
    if (resp.status == 200) {
      nlohmann::json j = nlohmann::json::parse(resp.body, nullptr, false);
      std::string text;
      if (!j.is_discarded() && j.contains("choices") && j["choices"].is_array() && !j["choices"].empty()) {
        const auto& msg = j["choices"][0].value("message", nlohmann::json::object());
        // An endpoint echoing the key: redacted before the answer is parsed, cached or shown.
        if (msg.contains("content") && msg["content"].is_string())
          text = redact_key(msg["content"].get<std::string>(), api_key);
        if (msg.contains("refusal") && msg["refusal"].is_string() && text.empty()) {
          r = ChatRating{};
          r.refused = true;
          r.error = "the model declined to rate: " + redact_key(msg["refusal"].get<std::string>(), api_key);
          break;
        }
      } else {
        r = ChatRating{};
        r.error = "the endpoint's answer is not a chat completion";
        break;
      }
      r = parse_chat_rating(text);
      if (r.valid && !cache_file.empty()) {
        std::error_code ec;
        fs::create_directories(options_.cache_dir, ec);
        nlohmann::json c = {{"model", options_.model}, {"instruction", instruction}, {"content", text}};
        fs::path tmp = cache_file;
        tmp += ".tmp";
        std::ofstream(tmp) << c.dump() << "\n";
        fs::rename(tmp, cache_file, ec);
      }
      break;
    }
    r = ChatRating{};
    r.unavailable = true;
    if (resp.status == 0) r.error = "no answer from " + url + " (" + resp.error + ")";
    else r.error = "HTTP " + std::to_string(resp.status) + " from " + url;
    const bool retry = resp.status == 0 || resp.status == 429 || resp.status >= 500;
    if (!retry) break;
    if (resp.status == 429 && attempt < options_.max_retries)
      std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(1000 * std::max(0.2, options_.min_interval_s))));
  }
  if (!r.valid) {
    ++failures_;
    last_error_ = r.error;
  }
  return r;
}

std::vector<float> ChatScorer::score(const ScoreBatch& batch) {
  if (!frames_) throw std::runtime_error("the chat scorer needs a frame source (renderer) and none was given");
  if (!batch.spec) throw std::runtime_error("ScoreBatch without a model");
  const size_t row = static_cast<size_t>(batch.bodies) * model::kBodyStateWidth;
  if (batch.body_states.size() != row * batch.n) throw std::runtime_error("ScoreBatch body_states size mismatch");
  std::vector<float> out(batch.n, 0.0f);
  for (int i = 0; i < batch.n; ++i) {
    std::vector<float> states(batch.body_states.begin() + i * row, batch.body_states.begin() + (i + 1) * row);
    std::vector<Image> frames;
    for (int v = 0; v < options_.views; ++v) {
      FrameRequest req;
      req.style = options_.style;
      req.camera = options_.camera;
      req.view = v;
      req.width = req.height = options_.image_size;
      frames.push_back(frames_->render(*batch.spec, states, req));
    }
    ChatRating r = rate(frames, batch.instruction);
    const double c = r.criterion(options_.criterion);
    // Fail loudly: a missing rating is not a rating of 0 (issue #21).
    const std::string where = "chat scorer (" + options_.model + " at " + options_.endpoint + "), pose " +
                              std::to_string(i + 1) + " of " + std::to_string(batch.n) + ": ";
    if (r.unavailable) throw ScorerUnavailable(where + r.error);
    if (!r.valid) throw std::runtime_error(where + r.error);
    if (!std::isfinite(c))
      throw std::runtime_error(where + "the answer has no '" + options_.criterion + "' rating (" +
                               (r.reason.empty() ? "no reason given" : "reason: " + r.reason.substr(0, 200)) + ")");
    out[i] = static_cast<float>(c / 10.0);
  }
  return out;
}

}  // namespace grove::reward::score
