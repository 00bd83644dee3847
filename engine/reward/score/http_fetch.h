// Small HTTP(S) client helpers over cpp-httplib for the model store's downloads
// and the chat scorer. https needs OpenSSL (cpp-httplib built with it, as Debian's).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace grove::reward::score {

struct ParsedUrl {
  std::string scheme_host_port;  // "http://127.0.0.1:8080"
  std::string path;              // "/v1/chat/completions" (with query)
};
// Throws std::invalid_argument for anything but http:// or https:// URLs.
ParsedUrl parse_url(const std::string& url);
bool is_url(const std::string& s);

struct HttpResponse {
  int status = 0;           // 0 when no response (connection, timeout)
  std::string body;
  std::string error;        // transport error text when status == 0 or the body was cut short
  int64_t content_length = -1;
};

using Headers = std::vector<std::pair<std::string, std::string>>;

// Streams a GET body into sink (return false to abort). Follows redirects.
// timeout_s bounds each read and the wait for the headers; the whole transfer ends at
// deadline_s (0: 3600 s), and once timeout_s has passed a transfer averaging below
// min_bytes_per_s is cut as stalled (a server trickling bytes never trips a read timeout).
HttpResponse http_get_stream(const std::string& url, const std::function<bool(const char*, size_t)>& sink,
                             const std::function<bool(int64_t, int64_t)>& progress, double timeout_s,
                             double deadline_s = 0, double min_bytes_per_s = 1024);
// The whole request (connect, send, reply) ends at timeout_s, not only each read. A reply body
// above max_reply_bytes is cut while it arrives (status 0, error says so): a hostile endpoint
// cannot make the caller hold more than that.
inline constexpr size_t kMaxPostReplyBytes = 4u << 20;
HttpResponse http_post(const std::string& url, const std::string& body, const std::string& content_type,
                       const Headers& headers, double timeout_s, size_t max_reply_bytes = kMaxPostReplyBytes);

}  // namespace grove::reward::score
