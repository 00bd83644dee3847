// JSON messages between validate_program() and grove-reward-sandbox (stdin -> stdout).
#pragma once

#include <string>

#include "engine/env/step_batch.h"
#include "engine/reward/validate_program.h"

namespace grove::reward {

std::string encode_request(const std::string& original, const NormalizeResult& norm, const env::StepBatch& batch,
                           int repeats);
bool decode_request(const std::string& json, std::string* original, NormalizeResult* norm, env::StepBatch* batch,
                    int* repeats, std::string* error);
std::string encode_result(const ValidationResult& r);
bool decode_result(const std::string& json, ValidationResult* r, std::string* error);

}  // namespace grove::reward
