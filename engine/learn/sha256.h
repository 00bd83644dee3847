// SHA-256 (OpenSSL's libcrypto) as lowercase hex.
#pragma once

#include <cstddef>
#include <string>

namespace grove::learn {

std::string sha256_hex(const void* data, size_t size);
inline std::string sha256_hex(const std::string& s) { return sha256_hex(s.data(), s.size()); }

}  // namespace grove::learn
