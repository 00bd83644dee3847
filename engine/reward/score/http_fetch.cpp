#include "engine/reward/score/http_fetch.h"

#include <httplib.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "engine/reward/http_deadline.h"

namespace grove::reward::score {
namespace {

void set_timeouts(httplib::Client& cli, double timeout_s) {
  double t = timeout_s > 0 ? timeout_s : 60.0;
  time_t sec = static_cast<time_t>(std::floor(t));
  time_t usec = static_cast<time_t>((t - std::floor(t)) * 1e6);
  cli.set_connection_timeout(sec, usec);
  cli.set_read_timeout(sec, usec);
  cli.set_write_timeout(sec, usec);
}

}  // namespace

bool is_url(const std::string& s) { return s.rfind("http://", 0) == 0 || s.rfind("https://", 0) == 0; }

ParsedUrl parse_url(const std::string& url) {
  if (!is_url(url)) throw std::invalid_argument("not an http(s) URL: '" + url + "'");
  size_t start = url.find("://") + 3;
  size_t slash = url.find('/', start);
  ParsedUrl p;
  p.scheme_host_port = url.substr(0, slash);
  p.path = slash == std::string::npos ? "/" : url.substr(slash);
  if (p.scheme_host_port.size() <= start) throw std::invalid_argument("URL without a host: '" + url + "'");
  return p;
}

HttpResponse http_get_stream(const std::string& url, const std::function<bool(const char*, size_t)>& sink,
                             const std::function<bool(int64_t, int64_t)>& progress, double timeout_s,
                             double deadline_s, double min_bytes_per_s) {
  ParsedUrl p = parse_url(url);
  httplib::Client cli(p.scheme_host_port);
  set_timeouts(cli, timeout_s);
  cli.set_follow_location(true);
  HttpResponse out;
  int status = 0;
  const double total = deadline_s > 0 ? deadline_s : 3600.0;
  const double grace = timeout_s > 0 ? timeout_s : 60.0;
  const auto t0 = std::chrono::steady_clock::now();
  int64_t received = 0;
  bool stalled = false;
  // Below the minimum rate after the grace period: cut (checked on every chunk).
  auto too_slow = [&] {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > grace && received < min_bytes_per_s * s) stalled = true;
    return stalled;
  };
  RequestDeadline deadline(total, [&cli] { cli.stop(); });
  auto res = cli.Get(
      p.path, httplib::Headers{},
      [&](const httplib::Response& r) {
        status = r.status;
        if (r.has_header("Content-Length")) {
          try {
            out.content_length = std::stoll(r.get_header_value("Content-Length"));
          } catch (const std::exception&) {
          }
        }
        return true;
      },
      [&](const char* data, size_t len) {
        received += static_cast<int64_t>(len);
        if (too_slow()) return false;
        if (status / 100 != 2) {
          out.body.append(data, len);  // keep error bodies (small) for the message
          return out.body.size() < 65536;
        }
        return sink(data, len);
      },
      [&](uint64_t cur, uint64_t total) {
        if (!progress) return true;
        return progress(static_cast<int64_t>(cur), total ? static_cast<int64_t>(total) : -1);
      });
  deadline.done();
  out.status = status;
  if (deadline.expired()) {
    out.error = "transfer cut at its total deadline of " + std::to_string(total) + " s";
    if (out.status / 100 == 2) out.status = 0;
  } else if (stalled) {
    out.error = "transfer stalled: " + std::to_string(received) + " bytes in " +
                std::to_string(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()) +
                " s, below " + std::to_string(min_bytes_per_s) + " bytes/s after the " + std::to_string(grace) +
                " s timeout";
    if (out.status / 100 == 2) out.status = 0;
  } else if (!res) {
    out.error = httplib::to_string(res.error());
    if (res.error() == httplib::Error::Canceled) out.error = "transfer aborted";
    else if (status != 0) out.error = "transfer interrupted (" + out.error + ")";
  }
  return out;
}

HttpResponse http_post(const std::string& url, const std::string& body, const std::string& content_type,
                       const Headers& headers, double timeout_s, size_t max_reply_bytes) {
  ParsedUrl p = parse_url(url);
  httplib::Client cli(p.scheme_host_port);
  set_timeouts(cli, timeout_s);
  cli.set_follow_location(true);
  httplib::Request req;
  req.method = "POST";
  req.path = p.path;
  for (const auto& kv : headers) req.headers.emplace(kv.first, kv.second);
  req.headers.emplace("Content-Type", content_type);
  req.body = body;
  // The reply is collected here, bounded, instead of in httplib's unbounded Response::body.
  std::string reply;
  bool too_large = false;
  req.content_receiver = [&](const char* data, size_t n, uint64_t, uint64_t) {
    if (reply.size() + n > max_reply_bytes) {
      too_large = true;
      return false;
    }
    reply.append(data, n);
    return true;
  };
  RequestDeadline deadline(timeout_s > 0 ? timeout_s : 60.0, [&cli] { cli.stop(); });
  auto res = cli.send(req);
  deadline.done();
  HttpResponse out;
  if (deadline.expired()) {
    out.error = "request cut at its total deadline of " + std::to_string(timeout_s) + " s";
    return out;
  }
  if (too_large) {
    out.error = "the reply is larger than " + std::to_string(max_reply_bytes) + " bytes: cut";
    return out;
  }
  if (!res) {
    out.error = httplib::to_string(res.error());
    return out;
  }
  out.status = res->status;
  out.body = std::move(reply);
  return out;
}

}  // namespace grove::reward::score
