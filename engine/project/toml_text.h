// Tidying of the TOML text a project is saved as. toml++ (3.3, built without float
// charconv on GCC) prints doubles with max_digits10, so 0.7 is written 0.69999999999999996;
// the saved file should read as the user wrote it and still load to the same bits.
#pragma once

#include <string>

namespace grove::project {

// Every float value outside strings and comments rewritten in its shortest form that parses
// back to the same double (std::to_chars), keeping a ".0" where the shortest form would read
// as an integer. Keys, strings, integers and everything else are left as they are.
std::string shortest_floats(const std::string& toml);

}  // namespace grove::project
