// Config structs describe their fields once, with a visitor:
//
//   struct SimConfig {
//     int seed = 1;                      // the default lives here, nowhere else
//     template <class V> void visit(V& v) { v.field("seed", seed, "random seed"); }
//   };
//
// The TOML reader, the TOML writer, the CLI help and the round-trip test all walk
// the same visit(), so a key can never be readable but not writable, or documented
// with a different default. Supported field types: bool, int, int64_t, double,
// std::string, std::vector<std::string>, std::vector<int>, std::vector<double>,
// std::map<std::string, double> (a table of numbers). A visitor may also
// receive `v.section("name", sub)` for nested tables; `v.choice(...)` restricts a
// string to a fixed set of values.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace grove::project {

// Fields with a fixed set of allowed string values.
struct Choice {
  std::string* value;
  std::vector<std::string> allowed;
};

}  // namespace grove::project
