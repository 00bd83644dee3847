// Which bodies a reward program reads: the integer body indices it subscripts the body
// inputs with (`body_pos[:, 5, :]`, `body_vel[:, 11]`, `contacts[:, 2]`), found by one
// linear scan of the source. The offline author always writes that form; an LLM program
// that indexes bodies another way (a tensor of indices, a loop) is reported as reading
// every body. The planner uses it to explore mostly the joints that move those bodies.
#pragma once

#include <string>
#include <vector>

namespace grove::reward {

struct BodiesRead {
  std::vector<int> bodies;  // sorted, unique, each in [0, body_count)
  bool all = false;         // an index the scan could not read (or none at all): every body
};

BodiesRead bodies_read(const std::string& source, int body_count);

}  // namespace grove::reward
