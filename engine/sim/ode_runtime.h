// ODE process runtime: one-time initialisation, per-thread data, message routing,
// the process-wide QuickStep random generator, and the trimesh collision guard.
//
// Threads (see DESIGN.md "Threads"):
//   - ode_init() calls dInitODE2 exactly once per process (function-local static, thread-safe).
//   - Every thread that touches ODE holds an OdeThreadScope for as long as it does
//     (dAllocateODEDataForThread on entry, dCleanupODEAllDataForThread on exit).
//     World calls ensure_ode_thread() on construction and on step, so a forgotten scope
//     degrades to a thread-lifetime one instead of a crash.
//   - QuickStep reorders constraints with ODE's ONE process-wide random generator
//     (dRandGetSeed/dRandSetSeed). Each World keeps its own generator state and swaps it in
//     around its own step, so worlds stepped one after another on one thread are each
//     reproducible and independent of one another ("deterministic mode"). Worlds stepped
//     concurrently on several threads race on that generator: results are valid physics but
//     not bit-reproducible ("parallel mode"). The race is harmless otherwise: the generator
//     is one 32-bit integer (aligned loads/stores, never torn on the supported targets) and
//     every value it can hold is a valid state, so the worst case is that a World's
//     constraint order comes from another World's sequence (non-reproducible), never
//     corrupt memory or non-finite numbers.
//   - Every World owns its stepping threading implementation (a self-threaded one, allocated
//     in World::Impl::build and freed after detaching in ~Impl). ODE's default implementation
//     is one process-wide object with an unlocked job list; sharing it made concurrent
//     dWorldQuickStep calls of different Worlds crash. Each world also has its own stepper
//     memory arenas (ODE allocates them per world, from a stateless malloc-based manager),
//     and collision of the primitive geoms (sphere, capsule, box, cylinder, plane) only
//     touches the space and geoms of the World being stepped, so different Worlds may be
//     stepped (and built, and destroyed) on different threads at the same time. One World
//     must still be used by one thread at a time.
//   - Debian's ODE keeps one global trimesh collision cache: collisions involving trimesh
//     geoms are serialised process-wide through trimesh_collision_mutex().
//
// ODE's error and debug handlers normally print and then abort()/exit(); here they record
// the message and throw OdeError instead, so ODE can never end the process. Messages
// (warnings) are recorded and forwarded to the installed sink (tests install one that fails).
// Containment of an OdeError thrown during a step (World::step): the exception is caught
// right outside ODE; the World's ODE objects, left half-updated by the unwound step (its job
// list still holds the aborted jobs, and ODE's own teardown asserts on that), are never
// destroyed: they go to quarantine() and the World is rebuilt from its ModelSpec at the last
// good state. So no exception ever leaves through an ODE destructor or callback.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace grove::sim {

struct OdeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct OdeMessage {
  enum class Kind { Error, Debug, Message };
  Kind kind = Kind::Message;
  int number = 0;
  std::string text;
};

using OdeMessageSink = std::function<void(const OdeMessage&)>;

// Initialises ODE once (idempotent, thread-safe) and installs the handlers.
void ode_init();

// RAII: ODE per-thread data for the current thread. Nestable: only the outermost
// scope on a thread allocates and releases.
class OdeThreadScope {
 public:
  OdeThreadScope();
  ~OdeThreadScope();
  OdeThreadScope(const OdeThreadScope&) = delete;
  OdeThreadScope& operator=(const OdeThreadScope&) = delete;
  // True when the calling thread currently holds a scope.
  static bool active();
};

// Makes sure the calling thread has ODE data: if no OdeThreadScope is active, one is
// created that lives until the thread exits. World calls this; workers should still
// hold an explicit OdeThreadScope.
void ensure_ode_thread();

// Installs a sink for every ODE message (error, debug, message); returns the previous one.
// An empty sink only records.
OdeMessageSink set_ode_message_sink(OdeMessageSink sink);
// The last (at most 64) recorded messages and the total count since start.
std::vector<OdeMessage> recent_ode_messages();
long ode_message_count();

// ODE's process-wide QuickStep random generator.
unsigned long ode_random_seed();
void set_ode_random_seed(unsigned long seed);

// Keeps `object` alive until the process ends without ever destroying it (not even at exit):
// for ODE objects that a fault left in a state ODE's own destructors abort on. Reachable, so
// leak checkers do not report it. Returns how many objects are in quarantine.
size_t quarantine(std::shared_ptr<void> object);

// ODE's build configuration string (dGetConfiguration), for benchmark reports.
std::string ode_configuration();

// Held around collision detection of worlds that contain trimesh geoms.
std::mutex& trimesh_collision_mutex();

}  // namespace grove::sim
