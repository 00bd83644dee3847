// `grove-reward-sandbox --probe FILE`: after isolation, tries what a hostile reward
// program (or a bug in LibTorch reached by one) would try, and prints one JSON object:
// for each attempt, "refused: <errno text>" or "ALLOWED". FILE is a file the caller
// watches (the canary): it is opened for writing, truncated, renamed and removed, and a
// sibling file is created. `port`: a TCP port listening on 127.0.0.1 outside the
// sandbox (0: none) that it tries to connect to. Used by tests.
#pragma once

#include <string>

#include "engine/reward/program/sandbox/isolation.h"

namespace grove::reward::sandbox {

int run_probe(const std::string& canary, int port, const IsolationReport& iso);

}  // namespace grove::reward::sandbox
