// JSON messages between the parent (validate_program.h, sandbox_session.h) and
// grove-reward-sandbox: one request per line on the child's stdin, one result line per
// request on its stdout, prefixed with kResultMarker (so nothing a program could print
// is mistaken for it). Untrusted source travels as text: the child normalises it.
//
//   {"op":"validate", "original", "info", "batch", "repeats", "check_ops"} -> ValidationResult
//   {"op":"load", "original", "info", "check_ops"}                         -> LoadResult
//   {"op":"eval", "n", "bodies", "dofs", "bytes"}   (arrays in the memfd)   -> EvalResult
#pragma once

#include <string>
#include <vector>

#include "engine/env/step_batch.h"
#include "engine/reward/program/validate_program.h"

namespace grove::reward {

inline constexpr const char* kResultMarker = "@@GROVE-RESULT@@";
inline constexpr const char* kReadyMarker = "@@GROVE-READY@@";
inline constexpr int kMaxComponents = 32;

struct SandboxRequest {
  std::string op;  // validate | load | eval
  std::string original;
  RewardModelInfo info;
  env::StepBatch batch;  // validate
  int repeats = 1;
  bool check_ops = true;
  int n = 0, bodies = 0, dofs = 0;  // eval
  size_t bytes = 0;                 // eval: memfd size the parent mapped
};

struct LoadResult {
  bool ok = false;
  std::string stage, error;
  int line = 0;
  NormalizeResult normalization;
};

struct EvalResult {
  bool ok = false;
  std::string stage, error;
  int line = 0;
  std::vector<std::string> names;  // components, values in the memfd after the totals
};

std::string encode_validate(const std::string& original, const RewardModelInfo& info, const env::StepBatch& batch,
                            int repeats, bool check_ops);
std::string encode_load(const std::string& original, const RewardModelInfo& info, bool check_ops);
std::string encode_eval(int n, int bodies, int dofs, size_t bytes);
bool decode_request(const std::string& json, SandboxRequest* r, std::string* error);

std::string encode_result(const ValidationResult& r);
bool decode_result(const std::string& json, ValidationResult* r, std::string* error);
std::string encode_load_result(const LoadResult& r);
bool decode_load_result(const std::string& json, LoadResult* r, std::string* error);
std::string encode_eval_result(const EvalResult& r);
bool decode_eval_result(const std::string& json, EvalResult* r, std::string* error);

// Memfd layout of an eval: inputs, then total [n] and up to kMaxComponents [n] outputs.
struct ShmLayout {
  size_t body_states = 0, dof_pos = 0, dof_vel = 0, contacts = 0, progress = 0, total = 0, components = 0;
  size_t floats = 0;  // whole size in floats
  static ShmLayout of(int n, int bodies, int dofs);
};

}  // namespace grove::reward
