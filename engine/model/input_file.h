// Reading untrusted input files with bounds: only regular files (never a FIFO, a device
// such as /dev/zero, a socket or a directory), at most a stated number of bytes, and error
// messages of bounded length. Every reader of a user-supplied file goes through here, so a
// hostile path can neither hang the process nor make it allocate without limit.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace grove::model {

// What went wrong reading a file; what() is "PATH: reason" (no line: the content was not read).
struct InputFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Size limits of the file kinds the engine reads (bytes).
inline constexpr std::size_t kMaxModelFileBytes = 64u << 20;    // MJCF / URDF, each included file
inline constexpr std::size_t kMaxProjectFileBytes = 1u << 20;   // project TOML
inline constexpr std::size_t kMaxTextFileBytes = 16u << 20;     // pose JSON, reward programs
inline constexpr std::size_t kMaxDataFileBytes = 512u << 20;    // states CSV

// Reads the whole of a regular file of at most `max_bytes`. `what` names the kind of file
// in messages ("model file", "project file"). Throws InputFileError when the path does not
// exist, is not a regular file, is larger than the limit (checked before reading and while
// reading, so a file that grows is caught too) or cannot be read.
std::string read_input_file(const std::string& path, std::size_t max_bytes, const std::string& what);

// `text` cut to at most `max_chars` characters, with "... (N more characters)" appended when cut,
// and control characters other than tab shown as '?': for quoting untrusted text in messages.
std::string quote_for_message(const std::string& text, std::size_t max_chars = 120);

}  // namespace grove::model
