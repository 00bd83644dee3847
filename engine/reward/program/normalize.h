// Normalisation: turns the reward code LLMs actually write (seed 000 B.2) into a
// TorchScript function torch::jit::compile accepts, with the canonical signature of
// reward_inputs.h. Pure string/line processing, no torch. Every rewrite is recorded
// (original line, rule, before, after); anything it cannot handle is an error that
// says so — it never guesses silently.
//
// | rule              | accepts                                                   | becomes                                           |
// |-------------------|-----------------------------------------------------------|---------------------------------------------------|
// | tabs              | tab indentation                                           | 4 spaces                                          |
// | dedent            | the whole snippet indented (pasted from markdown)         | column 0                                          |
// | import            | `import torch`, `from typing import Tuple, Dict`          | removed (torch, Tensor, Tuple, Dict, List, Optional are built in) |
// | decorator         | `@torch.jit.script` and any other decorator line          | removed                                           |
// | body-name-list    | a top-level `SMPL_BONE_ORDER_NAMES = [...]` list          | removed (indices come from the loaded model)      |
// | entry             | several defs                                              | the entry is the last def whose name contains "reward", else the last def |
// | signature         | `(self)`, a subset of the inputs, wrong/missing annotations, any return annotation | the canonical signature (all inputs, bound by name) |
// | state-embeds      | `self.infos["state_embeds"][:, :15, :3]` (3:7, 7:10, 10:13) | body_pos / body_rot / body_vel / body_ang_vel    |  // lint: not a body state
// | state-embeds      | other uses of `infos["state_embeds"]`                     | `torch.cat([body_pos, body_rot, body_vel, body_ang_vel], dim=2)` |
// | self-attr         | `self._rigid_body_pos`, `self.body_pos`, `self._dof_pos`, `self.progress_buf`, `self.device` ... | the input (or `body_pos.device`) |
// | name-index        | `SMPL_BONE_ORDER_NAMES.index("left_hand")` (any *NAMES*/*BONE*/*BODY* list) | the literal index in the loaded model |
// | norm              | `torch.norm(x, dim=1)`, `x.norm(dim=-1)`, `torch.linalg.norm`, `torch.linalg.vector_norm`, `ord=` | `torch.norm(x, p=2, dim=1)` (the overload TorchScript knows) |
// | device            | `device="cuda:0"` / `device='cpu'`                        | `device=body_pos.device`                          |
// | constant          | `math.pi`, `np.pi`, `numpy.pi`, `math.e`, `math.inf`      | the literal                                       |
// | typing            | `typing.Tuple`, `typing.Dict`, `torch.Tensor` annotations | `Tuple`, `Dict` (torch.Tensor is kept)            |
// | return-total-only | `return total` (no components)                            | `return total, D` where D is the one dict built in the function, else `{}` |
//
// Errors (never rewritten): a parameter that is not an input, `self.X` that is not one,
// an unknown body name in `.index("...")`, other top-level statements, no def at all.
#pragma once

#include <string>
#include <vector>

#include "engine/reward/program/reward_inputs.h"

namespace grove::reward {

struct Rewrite {
  int line = 0;        // 1-based line in the original source
  std::string rule;    // a rule name from the table above
  std::string before;
  std::string after;
};

struct NormalizeResult {
  bool ok = false;
  std::string error;       // when !ok: what could not be handled, with "line N"
  int error_line = 0;      // original line of the error, 0 when none
  std::string source;      // the normalised TorchScript source
  std::string entry;       // name of the reward function
  std::vector<int> line_map;  // normalised line i (0-based) -> original line (1-based), 0 = inserted
  std::vector<Rewrite> rewrites;

  // Maps `line N` references of a TorchScript error (normalised lines) to the original
  // lines: "line 12" -> "line 14 (normalised line 12)". The rest is kept verbatim.
  std::string map_error(const std::string& compiler_error) const;
  // Original line of the first `line N` in a compiler error, 0 when none.
  int first_error_line(const std::string& compiler_error) const;
  // One line per rewrite: "line 3 [norm] torch.norm(a, dim=1) -> torch.norm(a, p=2, dim=1)".
  std::string rewrites_text() const;
};

NormalizeResult normalize_reward_source(const std::string& source, const RewardModelInfo& info);

}  // namespace grove::reward
