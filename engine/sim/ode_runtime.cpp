#include "engine/sim/ode_runtime.h"

#include <ode/ode.h>

#include <atomic>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>

namespace grove::sim {
namespace {

// All mutable runtime state lives in one function-local static (no file-scope globals).
struct Runtime {
  std::mutex mutex;
  OdeMessageSink sink;
  std::deque<OdeMessage> recent;
  long count = 0;
  std::mutex trimesh;
};

Runtime& runtime() {
  static Runtime r;
  return r;
}

int& scope_depth() {
  thread_local int depth = 0;
  return depth;
}

OdeMessage record(OdeMessage::Kind kind, int num, const char* msg, va_list ap) {
  char buf[1024];
  std::vsnprintf(buf, sizeof buf, msg ? msg : "", ap);
  OdeMessage m{kind, num, buf};
  OdeMessageSink sink;
  {
    Runtime& r = runtime();
    std::lock_guard<std::mutex> lock(r.mutex);
    r.recent.push_back(m);
    if (r.recent.size() > 64) r.recent.pop_front();
    ++r.count;
    sink = r.sink;
  }
  if (sink) sink(m);
  return m;
}

// dError/dDebug abort or exit after the handler returns: never return from them. Throwing
// while another exception unwinds would call std::terminate, and returning aborts: both end the
// process, so the message at least reaches stderr first. World keeps this path unreachable by
// never destroying an ODE world that faulted (see quarantine()).
[[noreturn]] void fail(const char* kind, const OdeMessage& m) {
  if (std::uncaught_exceptions() > 0) {
    std::fprintf(stderr, "grove: fatal: %s %d during error handling: %s\n", kind, m.number, m.text.c_str());
    std::fflush(stderr);
    std::abort();
  }
  throw OdeError(std::string(kind) + " " + std::to_string(m.number) + ": " + m.text);
}
void on_error(int num, const char* msg, va_list ap) {
  fail("ODE error", record(OdeMessage::Kind::Error, num, msg, ap));
}
void on_debug(int num, const char* msg, va_list ap) {
  fail("ODE internal check failed", record(OdeMessage::Kind::Debug, num, msg, ap));
}
void on_message(int num, const char* msg, va_list ap) {
  record(OdeMessage::Kind::Message, num, msg, ap);
}

}  // namespace

void ode_init() {
  static const bool done = [] {
    dSetErrorHandler(&on_error);
    dSetDebugHandler(&on_debug);
    dSetMessageHandler(&on_message);
    dInitODE2(0);
    return true;
  }();
  (void)done;
}

OdeThreadScope::OdeThreadScope() {
  ode_init();
  if (scope_depth()++ == 0) dAllocateODEDataForThread(dAllocateMaskAll);
}

OdeThreadScope::~OdeThreadScope() {
  if (--scope_depth() == 0) dCleanupODEAllDataForThread();
}

bool OdeThreadScope::active() { return scope_depth() > 0; }

void ensure_ode_thread() {
  ode_init();
  if (OdeThreadScope::active()) return;
  // Lives until the thread exits, then releases the thread's ODE data.
  thread_local OdeThreadScope scope;
}

OdeMessageSink set_ode_message_sink(OdeMessageSink sink) {
  Runtime& r = runtime();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::swap(r.sink, sink);
  return sink;
}

std::vector<OdeMessage> recent_ode_messages() {
  Runtime& r = runtime();
  std::lock_guard<std::mutex> lock(r.mutex);
  return {r.recent.begin(), r.recent.end()};
}

long ode_message_count() {
  Runtime& r = runtime();
  std::lock_guard<std::mutex> lock(r.mutex);
  return r.count;
}

size_t quarantine(std::shared_ptr<void> object) {
  // Never freed: destroying these objects (even at exit) is what aborts.
  static auto* kept = new std::vector<std::shared_ptr<void>>;
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  kept->push_back(std::move(object));
  return kept->size();
}

unsigned long ode_random_seed() { return dRandGetSeed(); }
void set_ode_random_seed(unsigned long seed) { dRandSetSeed(seed); }

std::string ode_configuration() {
  ode_init();
  const char* c = dGetConfiguration();
  return c ? c : "";
}

std::mutex& trimesh_collision_mutex() { return runtime().trimesh; }

}  // namespace grove::sim
