#include "engine/model/input_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace grove::model {

namespace {

std::string human(std::size_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= 1024 && bytes % 1024 == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

// Closes the descriptor on every path out.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string read_input_file(const std::string& path, std::size_t max_bytes, const std::string& what) {
  const std::string p = quote_for_message(path, 200);
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) throw InputFileError(p + ": " + what + " not found");
  if (S_ISDIR(st.st_mode)) throw InputFileError(p + ": is a directory, not a " + what);
  if (!S_ISREG(st.st_mode))
    throw InputFileError(p + ": is not a regular file (a device, FIFO or socket); a " + what +
                         " must be a regular file");
  if (static_cast<unsigned long long>(st.st_size) > max_bytes)
    throw InputFileError(p + ": " + what + " is too large (" + std::to_string(st.st_size) +
                         " bytes; the limit is " + human(max_bytes) + ")");
  // O_NONBLOCK: if the path was swapped for a FIFO after stat, open must not wait for a writer.
  Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (f.fd < 0) throw InputFileError(p + ": cannot open the " + what + ": " + std::strerror(errno));
  struct stat st2;
  if (::fstat(f.fd, &st2) != 0 || !S_ISREG(st2.st_mode))
    throw InputFileError(p + ": is not a regular file; a " + what + " must be a regular file");
  std::string out;
  out.reserve(static_cast<std::size_t>(st2.st_size));
  char buf[1 << 16];
  while (true) {
    ssize_t n = ::read(f.fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputFileError(p + ": error while reading the " + what + ": " + std::strerror(errno));
    }
    if (n == 0) break;
    if (out.size() + static_cast<std::size_t>(n) > max_bytes)
      throw InputFileError(p + ": " + what + " is too large (more than " + human(max_bytes) + ")");
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

std::string quote_for_message(const std::string& text, std::size_t max_chars) {
  std::string out;
  const std::size_t n = text.size() < max_chars ? text.size() : max_chars;
  out.reserve(n + 32);
  for (std::size_t i = 0; i < n; ++i) {
    unsigned char c = static_cast<unsigned char>(text[i]);
    out += (c < 0x20 && c != '\t') || c == 0x7f ? '?' : static_cast<char>(c);
  }
  if (text.size() > n) out += "... (" + std::to_string(text.size() - n) + " more characters)";
  return out;
}

}  // namespace grove::model
