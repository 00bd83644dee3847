// The offline author's code writer: a TermSet -> TorchScript source in the style of the
// seed's LLM outputs (body extraction, named temperatures, exp-normalised components,
// total = mean of the components, dict of components).
#pragma once

#include <string>

#include "engine/reward/program/reward_inputs.h"
#include "engine/reward/author/term_templates.h"

namespace grove::reward::offline {

std::string write_program(const std::string& instruction, const TermSet& terms, const RewardModelInfo& info);

}  // namespace grove::reward::offline
