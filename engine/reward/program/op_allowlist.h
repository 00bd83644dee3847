// The op allow-list: after compiling, every node of every function's TorchScript graph
// (sub-blocks of if/loop included) must be listed here, or the program is refused
// with the op and its line. Allowed: tensor math and reductions, indexing and shape
// ops, tensor creation on the CPU, control flow, lists/tuples/dicts/strings of the
// program's own values, and calls between the program's own functions. Refused, with
// everything not listed: torch.save/torch.load (aten::save, ...), print (prim::Print),
// warnings (aten::warn), fork/wait (prim::fork, aten::wait), custom ops (torch.ops.X.Y:
// any namespace but aten and prim), and devices other than the CPU (a Device input not
// taken from an input tensor's `.device`).
//
// The check runs inside the sandbox child on untrusted programs (so its result comes
// from the same compile the calls use); the header is torch-free.
#pragma once

#include <string>
#include <vector>

namespace torch::jit { struct CompilationUnit; }

namespace grove::reward {

struct OpViolation {
  bool found = false;
  std::string op;     // "aten::save", "prim::Print", "foo::bar"
  std::string why;    // what the op does, in words
  int line = 0;       // normalised source line (1-based), 0 when unknown
};

// true for "aten::add", "prim::If", ...; in-place forms ("aten::add_") follow their base op.
bool op_allowed(const std::string& qualified_name);

// The first node of `cu` (all functions, all blocks) that is not allowed.
OpViolation find_disallowed_op(const torch::jit::CompilationUnit& cu);

}  // namespace grove::reward
